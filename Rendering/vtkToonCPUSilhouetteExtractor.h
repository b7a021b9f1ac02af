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
 *   topology surface does) and built once otherwise; every polygon's normal; every edge's
 *   midpoint and its two polygons, for the edges that can be silhouettes. In parallel
 *   (vtkSMPTools).
 * - Per input surface and FeatureAngle: the crease, border and non-manifold edges, kept.
 * - Per view: one parallel pass over the candidate edges, two dot products each, and the
 *   output's cell arrays: the silhouettes, then the kept edges that are not silhouettes.
 *
 * Edge rules (as vtkToonEdgeExtractor states, with these details): a silhouette edge has a
 * "left" and a "right" polygon (the table's, vtkPolyDataSilhouette's rule), both with a
 * normal (vtkPolygon::ComputeNormal not zero), on opposite sides of the viewer as seen from
 * the edge's midpoint (perspective) or along the view direction (parallel projection). A
 * crease has exactly two distinct polygons, neither degenerate (area below 1e-10 of its
 * longest side squared), whose normals differ by more than FeatureAngle.
 *
 * Besides the kind array the output carries the cell array GetEdgeIdArrayName()
 * (vtkIdTypeArray): each line's edge in the input's edge table, which
 * vtkToonSilhouetteActor's line split reads instead of building an adjacency of its own.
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
   * How many times the per-surface arrays (edge table, polygon normals, candidate edges) were
   * made: once per new input surface, never per camera move.
   */
  vtkGetMacro(EdgeTableBuildCount, int);

protected:
  vtkToonCPUSilhouetteExtractor();
  ~vtkToonCPUSilhouetteExtractor() override;

  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkToonCPUSilhouetteExtractor(const vtkToonCPUSilhouetteExtractor&) = delete;
  void operator=(const vtkToonCPUSilhouetteExtractor&) = delete;

  int EdgeTableBuildCount = 0;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
