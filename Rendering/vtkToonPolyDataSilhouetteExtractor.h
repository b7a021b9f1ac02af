// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonPolyDataSilhouetteExtractor
 * @brief   The default edge extractor: silhouettes from vtkPolyDataSilhouette, creases and
 *          borders from an edge table built once per surface.
 *
 * Follows the vtkToonEdgeExtractor contract. The work is split by what it depends on:
 * - The view-independent part (creases, borders, non-manifold edges) comes from an edge
 *   table that is built only when the input or FeatureAngle changes, never when the camera
 *   moves (GetEdgeTableBuildCount() counts the builds).
 * - The silhouettes come from VTK's vtkPolyDataSilhouette, with its own crease and border
 *   options off (its crease test also reports every border edge, and its border test every
 *   edge next to a degenerate polygon). One vtkPolyDataSilhouette serves every camera:
 *   between runs it keeps only what depends on the input (the edge-to-face-normals map,
 *   rebuilt when the input's MTime is newer than its own), and it redoes the per-view edge
 *   test at every run (its test for a changed view direction compares with a vector it
 *   never stores, and SetCamera() marks it modified anyway). So a camera switch costs one
 *   per-view test, as a camera move does, and the connectivity exists once, whatever the
 *   number of cameras. vtkToonSilhouetteActor keeps each renderer's lines itself, so a
 *   still camera runs nothing.
 *
 * Polygons are counted as given: an edge of three or more polygons is non-manifold, so a
 * face and its coincident copy would make their edges non-manifold. The outline actors'
 * topology stage (vtkToonOutlineActor) and vtkToonSurfaceFilter remove such copies before
 * this stage; an extractor used on its own needs input without them.
 *
 * Degenerate polygons have no normal: they are never on a silhouette or a crease, and they
 * count as neighbours, so that their edges are not borders either.
 */
#ifndef vtkToonPolyDataSilhouetteExtractor_h
#define vtkToonPolyDataSilhouetteExtractor_h

#include "ToonVTKRenderingToonModule.h" // For export macro
#include "vtkToonEdgeExtractor.h"

#include <memory> // For std::unique_ptr

class TOONVTKRENDERINGTOON_EXPORT vtkToonPolyDataSilhouetteExtractor : public vtkToonEdgeExtractor
{
public:
  static vtkToonPolyDataSilhouetteExtractor* New();
  vtkTypeMacro(vtkToonPolyDataSilhouetteExtractor, vtkToonEdgeExtractor);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * How many times the view-independent edge table was built: once per new input surface
   * or FeatureAngle, never per camera move.
   */
  vtkGetMacro(EdgeTableBuildCount, int);

protected:
  vtkToonPolyDataSilhouetteExtractor();
  ~vtkToonPolyDataSilhouetteExtractor() override;

  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkToonPolyDataSilhouetteExtractor(const vtkToonPolyDataSilhouetteExtractor&) = delete;
  void operator=(const vtkToonPolyDataSilhouetteExtractor&) = delete;

  void BuildEdgeTable(vtkPolyData* input);

  int EdgeTableBuildCount = 0;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
