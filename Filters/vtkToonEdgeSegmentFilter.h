// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonEdgeSegmentFilter
 * @brief   Turns a topology surface into one line segment per edge, each with what decides its
 *          outline kind for any view: its two polygons' normals, its outward side and flags.
 *
 * The view-independent product of the outline: everything about an edge that does not depend
 * on the camera, computed once per surface, so that a shader (vtkToonGPUSilhouetteMapper) can
 * tell for every view which edges are silhouettes, and which are creases, borders or
 * non-manifold edges for any feature angle, without any work on the host.
 *
 * Input: a vtkPolyData whose polygons share their points (a topology surface,
 * vtkToonTopologySurfaceFilter's output). Its edge table is read from its field data where it
 * carries a current one and built otherwise (vtkToonTopologySurfaceFilter::AddEdgeTable(), on
 * a shallow copy). Only polygons are read.
 *
 * Output: a vtkPolyData of line cells, one per edge that can ever be drawn (a silhouette
 * candidate, a border, a non-manifold edge or a crease candidate), in edge-table order, each on
 * two points of its own (float, in the input's coordinates; the smaller point id first), with
 * these point arrays (vtkFloatArray), equal at both points of a segment except the first:
 * - GetOtherEndArrayName() (3 components): the segment's other end.
 * - GetNormalAArrayName(), GetNormalBArrayName() (3 components): the unit normals
 *   (vtkPolygon::ComputeNormal) of the edge table's two polygons, "left" and "right"; zero
 *   where the table has none.
 * - GetOutwardArrayName() (3 components): for each of those polygons, the unit vector square
 *   to the edge from the polygon's centre towards the edge, summed (as
 *   vtkToonSilhouetteLineSplitter computes it): at a silhouette it points away from the object
 *   on screen.
 * - GetFlagsArrayName() (1 component): a sum of EdgeFlags.
 * The rules are vtkToonCPUSilhouetteExtractor's: a silhouette candidate has a left and a right
 * polygon of opposite windings, both with a normal; a crease candidate has exactly two
 * polygons, neither degenerate (area below 1e-10 of its longest side squared), and is a crease
 * where dot(NormalA, NormalB) < cos(feature angle); a border has one polygon; a non-manifold
 * edge three or more.
 *
 * Ghost cells follow vtkToonEdgeExtractor's ghost-cell rule: an edge whose polygons are all
 * ghosts (the edge table's GhostEdge bit, vtkToonTopologySurfaceFilter) gives no segment; an
 * edge between a real and a ghost polygon is an edge of two polygons like any other.
 *
 * Empty input, or input without polygons, gives an empty output, with no error. The output
 * holds 32 floats per edge (about 200 bytes per triangle of a closed surface), which is what a
 * GPU extraction uploads.
 */
#ifndef vtkToonEdgeSegmentFilter_h
#define vtkToonEdgeSegmentFilter_h

#include "ToonVTKFiltersToonModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class vtkPoints;

class TOONVTKFILTERSTOON_EXPORT vtkToonEdgeSegmentFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkToonEdgeSegmentFilter* New();
  vtkTypeMacro(vtkToonEdgeSegmentFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The bits of the flags array.
  enum EdgeFlags
  {
    SilhouetteCandidate = 1,
    Border = 2,
    NonManifold = 4,
    CreaseCandidate = 8
  };

  ///@{
  /// The output's point arrays: "ToonEdgeOtherEnd", "ToonEdgeNormalA", "ToonEdgeNormalB",
  /// "ToonEdgeOutward", "ToonEdgeFlags".
  static const char* GetOtherEndArrayName();
  static const char* GetNormalAArrayName();
  static const char* GetNormalBArrayName();
  static const char* GetOutwardArrayName();
  static const char* GetFlagsArrayName();

  /**
   * The rule every edge stage shares (this filter, vtkToonCPUSilhouetteExtractor,
   * vtkToonPolyDataSilhouetteExtractor) for a polygon too thin to have a normal: puts its
   * Newell area vector in `area` and returns false when that vector is not longer than 1e-10
   * times the polygon's longest edge squared, or is not finite (fewer than three points give
   * a zero vector).
   */
  static bool ComputeUsableArea(
    vtkPoints* points, vtkIdType npts, const vtkIdType* pts, double area[3]);
  ///@}

  /// How many times this filter made its output: once per new input surface.
  vtkGetMacro(BuildCount, int);

protected:
  vtkToonEdgeSegmentFilter() = default;
  ~vtkToonEdgeSegmentFilter() override = default;

  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkToonEdgeSegmentFilter(const vtkToonEdgeSegmentFilter&) = delete;
  void operator=(const vtkToonEdgeSegmentFilter&) = delete;

  int BuildCount = 0;
};

#endif
