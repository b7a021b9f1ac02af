// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonCPUSilhouetteExtractor
 * @brief   The default edge extractor: vtkPolyDataSilhouette's silhouette edges, found in
 *          parallel on flat edge arrays, with the view-independent edges computed once.
 *
 * Follows the vtkToonEdgeExtractor contract, and gives the same lines as
 * vtkToonPolyDataSilhouetteExtractor (the same set of edges, each of the same kind) for the
 * same input, view and settings: the silhouettes are vtkPolyDataSilhouette's, bit for bit (its
 * edge rule, its polygon normals, its view vector in the input's coordinates), without its
 * std::map or its per-view allocation.
 *
 * The work is split by what it depends on:
 * - Per input surface (GetEdgeTableBuildCount() counts these): the edge table, read from the
 *   input's field data where it carries one (vtkToonTopologySurfaceFilter's, as every outline
 *   topology surface does) and built once otherwise (the table's own linear-time build);
 *   every polygon's normal, read from the float or double coordinates directly. In parallel
 *   (vtkSMPTools).
 * - Per input surface and FeatureAngle: the crease, border and non-manifold edges, kept (one
 *   parallel pass over the edge table).
 * - Per view: one parallel pass over the edge table, two dot products for each edge of two
 *   polygons, and the output's cell arrays: the silhouettes, then the kept edges that are not
 *   silhouettes.
 *
 * Edge rules (as vtkToonEdgeExtractor states, with these details): a silhouette edge has a
 * "left" and a "right" polygon (the table's, vtkPolyDataSilhouette's rule), both with a
 * normal (vtkPolygon::ComputeNormal not zero), on opposite sides of the viewer as seen from
 * the edge's midpoint (perspective) or along the view direction (parallel projection). A
 * crease has exactly two distinct polygons, neither degenerate (area below 1e-10 of its
 * longest side squared), whose normals differ by more than FeatureAngle. The ghost-cell rule
 * is vtkToonEdgeExtractor's, read from the edge table (vtkToonTopologySurfaceFilter's
 * GhostEdge bit): an edge whose polygons are all ghosts gives no line of any kind, and an edge
 * between a real and a ghost polygon is classified as any other edge of two polygons.
 *
 * Besides the kind array the output carries the cell array GetEdgeIdArrayName()
 * (vtkIdTypeArray): each line's edge in the input's edge table, which
 * vtkToonSilhouetteActor's line split reads instead of building an adjacency of its own.
 *
 * Smooth silhouettes (SmoothSilhouettesOn(), off by default): the silhouette is drawn where
 * the interpolated vertex normal turns from the viewer, not along mesh edges (Hertzmann and
 * Zorin, "Illustrating smooth surfaces", SIGGRAPH 2000). Per view, every point gets
 * g = n . (eye - p) (perspective) or g = -n . d (parallel projection, d its direction), and
 * every polygon whose points' signs of g differ gives one segment per pair of sign changes
 * around it (one for a triangle), from the zero of g on one of its edges to the zero on the
 * other, each found by linear interpolation along the edge. Both polygons on an edge use the
 * same point for its zero, so on a closed surface the segments join into closed curves
 * (every point used by exactly two segments), and the curve on a finely tessellated sphere is
 * a circle. The normals n are the input's point normals (the topology surface's averaged
 * normals, which vtkToonSurfaceFilter puts there), or, without them, the sum of each point's
 * polygon normals, computed once per input surface. Ghost polygons give no segment. Each
 * point is then lifted towards the eye along its view ray (SmoothSilhouetteLift), which keeps
 * its place on screen and keeps the triangles beside the curve from hiding the line.
 * In this mode the output has points of its own: the zeros, then the points of the crease,
 * border and non-manifold lines (which stay mesh edges, as without the option). Smooth
 * silhouette lines have edge id -1 and carry, in the cell array
 * vtkToonEdgeExtractor::GetOutwardArrayName(), the direction away from the object on screen:
 * the interpolated normal at their middle, turned round where the polygon's back-facing
 * points are nearer to the eye than its front-facing ones (there the surface curves towards
 * the normal), so the side is right whatever the surface's winding.
 */
#ifndef vtkToonCPUSilhouetteExtractor_h
#define vtkToonCPUSilhouetteExtractor_h

#include "ToonVTKRenderingToonModule.h" // For export macro
#include "vtkToonEdgeExtractor.h"

#include <memory> // For std::unique_ptr

class TOONVTKRENDERINGTOON_EXPORT vtkToonCPUSilhouetteExtractor : public vtkToonEdgeExtractor
{
public:
  static vtkToonCPUSilhouetteExtractor* New();
  vtkTypeMacro(vtkToonCPUSilhouetteExtractor, vtkToonEdgeExtractor);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// "ToonEdgeId": the output's cell array of edge-table indices.
  static const char* GetEdgeIdArrayName();

  /**
   * How many times the per-surface arrays (edge table, polygon normals) were
   * made: once per new input surface, never per camera move.
   */
  vtkGetMacro(EdgeTableBuildCount, int);

  ///@{
  /**
   * Whether silhouettes are the zero crossings of the interpolated n . v inside the polygons
   * (see the class description) instead of mesh edges between a front and a back polygon.
   * Default off. Creases, borders and non-manifold edges are the same either way.
   */
  vtkSetMacro(SmoothSilhouettes, bool);
  vtkGetMacro(SmoothSilhouettes, bool);
  vtkBooleanMacro(SmoothSilhouettes, bool);
  ///@}

  /// The range of SmoothSilhouetteLift, in edge lengths.
  static constexpr double MinimumLift = 0.0;
  static constexpr double MaximumLift = 10.0;

  ///@{
  /**
   * How far each smooth silhouette point is moved towards the eye along its view ray, in
   * lengths of the edge it lies on. Default 1. The move leaves the point where it is on
   * screen; it keeps the triangles beside the curve, which can stand in front of it by up to
   * about their size where the mesh's own silhouette reaches past the curve, from hiding part
   * of the line. 0 gives the points on the surface. Clamped to [MinimumLift, MaximumLift].
   */
  vtkSetClampMacro(SmoothSilhouetteLift, double, MinimumLift, MaximumLift);
  vtkGetMacro(SmoothSilhouetteLift, double);
  ///@}

  /**
   * The extraction without the pipeline: the lines of `input` for the current camera, prop
   * and settings into `output`, the same as an update makes them, between a StartEvent and an
   * EndEvent as an update fires them. The extractor's own output is left as it is. Returns
   * false, with an error, when either is missing. vtkToonCPUSilhouetteStrategy calls it for
   * every camera change, where a pipeline update of a small surface's extractor cost more than
   * its edge tests.
   */
  bool Extract(vtkPolyData* input, vtkPolyData* output);

protected:
  vtkToonCPUSilhouetteExtractor();
  ~vtkToonCPUSilhouetteExtractor() override;

  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkToonCPUSilhouetteExtractor(const vtkToonCPUSilhouetteExtractor&) = delete;
  void operator=(const vtkToonCPUSilhouetteExtractor&) = delete;

  // The extraction of RequestData() and Extract().
  bool Execute(vtkPolyData* input, vtkPolyData* output);

  int EdgeTableBuildCount = 0;
  bool SmoothSilhouettes = false;
  double SmoothSilhouetteLift = 1.0;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
