// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonStrokeFilter
 * @brief   Groups line segments into strokes and drops the strokes shorter on screen than a
 *          length in pixels.
 *
 * The stroke stage of vtkToonSilhouetteActor (SetMinimumStrokeLength()), run on its edge
 * extractor's lines before they are drawn; usable on its own on any lines.
 *
 * Input: a vtkPolyData of line cells (two-point lines as a vtkToonEdgeExtractor makes them;
 * a polyline counts as its segments), joined where they share a point id. Vertex, polygon
 * and strip cells are ignored and not passed on.
 *
 * A stroke is a connected group of segments: two segments that share a point are in the same
 * stroke, whatever their kind. A silhouette curve with its small side branches is one stroke;
 * the dashes that a mesh-edge silhouette leaves on the bumps of a scanned surface are strokes
 * of their own. A stroke's length is the sum of its segments' lengths on screen, in pixels:
 * each point is placed with the prop's matrix (GetProp3D(), none: the identity), the camera's
 * projection (GetCamera()) for the aspect of SetViewportSize(), and the viewport size. A
 * segment with an end on or behind the camera's plane counts as infinitely long, so the strokes
 * that reach behind the viewer are kept. (Blender's Freestyle selects lines by their length in
 * the same way.)
 *
 * Output: the input's points, and the line cells of the strokes at least MinimumLength pixels
 * long, in the input's order, with their cell data, plus the cell array GetStrokeIdArrayName()
 * (vtkIdTypeArray): each line's stroke, numbered from 0 in the order of the input's lines,
 * over the strokes kept. Without a camera, without a viewport size, or with MinimumLength 0,
 * every stroke is kept (and numbered). Empty input gives an empty output.
 *
 * The camera and the prop are not reference counted. Replacing one calls Modified(); moving
 * the camera or the prop does not, so a caller that moves them calls Modified() before
 * Update() (vtkToonSilhouetteActor runs the filter only when its lines are stale).
 */
#ifndef vtkToonStrokeFilter_h
#define vtkToonStrokeFilter_h

#include "ToonVTKRenderingToonModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"
#include "vtkWeakPointer.h" // For vtkWeakPointer

class vtkCamera;
class vtkProp3D;

class TOONVTKRENDERINGTOON_EXPORT vtkToonStrokeFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkToonStrokeFilter* New();
  vtkTypeMacro(vtkToonStrokeFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The range of MinimumLength, in pixels.
  static constexpr double MinimumStrokeLength = 0.0;
  static constexpr double MaximumStrokeLength = 1.0e5;

  /**
   * A minimum length that leaves few, clean strokes on scanned and noisy meshes at common
   * picture sizes, while a whole object's outline more than a few pixels across stays:
   * toon-render's default (--min-stroke), and what the noisy-sphere test measures.
   */
  static constexpr double CleanStrokeLength = 8.0;

  /// "ToonStrokeId": the output's cell array of stroke numbers.
  static const char* GetStrokeIdArrayName();

  ///@{
  /**
   * Strokes shorter than this on screen, in pixels, are dropped. Default 0: none. Clamped to
   * [MinimumStrokeLength, MaximumStrokeLength].
   */
  vtkSetClampMacro(MinimumLength, double, MinimumStrokeLength, MaximumStrokeLength);
  vtkGetMacro(MinimumLength, double);
  ///@}

  ///@{
  /// The camera whose projection measures the strokes. Default none. Not reference counted.
  void SetCamera(vtkCamera* camera);
  vtkCamera* GetCamera();
  ///@}

  ///@{
  /// The prop whose matrix places the lines in the world. Default none. Not reference counted.
  void SetProp3D(vtkProp3D* prop);
  vtkProp3D* GetProp3D();
  ///@}

  ///@{
  /// The viewport's size in pixels. Default 0 x 0: no measuring, every stroke kept.
  vtkSetVector2Macro(ViewportSize, int);
  vtkGetVector2Macro(ViewportSize, int);
  ///@}

  ///@{
  /// The strokes of the last run: all that the input held, and those dropped.
  vtkGetMacro(NumberOfStrokes, vtkIdType);
  vtkGetMacro(NumberOfDroppedStrokes, vtkIdType);
  ///@}

protected:
  vtkToonStrokeFilter() = default;
  ~vtkToonStrokeFilter() override = default;

  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  double MinimumLength = 0.0;
  vtkWeakPointer<vtkCamera> Camera;
  vtkWeakPointer<vtkProp3D> Prop3D;
  int ViewportSize[2] = { 0, 0 };
  vtkIdType NumberOfStrokes = 0;
  vtkIdType NumberOfDroppedStrokes = 0;

private:
  vtkToonStrokeFilter(const vtkToonStrokeFilter&) = delete;
  void operator=(const vtkToonStrokeFilter&) = delete;
};

#endif
