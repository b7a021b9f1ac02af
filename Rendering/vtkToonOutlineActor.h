// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonOutlineActor
 * @brief   Abstract actor that draws an ink outline of another actor, its width in pixels set by
 *          camera distance.
 *
 * The two outline kinds, vtkToonSilhouetteActor (lines on silhouette, crease and border
 * edges) and vtkToonHullActor (an inverted hull), share what this class does:
 *
 * - It follows a shaded actor (SetShadedActor()): the outline is computed on that actor's
 *   surface, placed with that actor's matrix, and drawn only while that actor is visible.
 *   Nothing else needs wiring: before every draw the outline reads the active camera of the
 *   renderer it is drawn in, so one outline added to two renderers follows each camera.
 * - It works on a topology surface, whose coincident points are merged: the shaded actor's
 *   mapper input with its data arrays dropped, triangulated (strips and polygons become
 *   triangles) and merged on coordinates alone (vtkStaticCleanPolyData, tolerance 0), so a
 *   surface whose normals were split at sharp edges shows no false borders there. A
 *   topology surface computed elsewhere, such as port 1 of vtkToonSurfaceFilter, can be
 *   given instead (SetTopologyInputConnection()); it is only triangulated. Either way,
 *   coincident copies of a face (same points, any winding) are then removed
 *   (vtkToonRemoveDuplicateFaces, a shallow copy when there are none), so that an edge is
 *   non-manifold only where three or more distinct faces meet. These stages run when the
 *   surface changes, never when the camera moves.
 * - Its width in pixels is GetWidthMapping()->Evaluate(distance), the distance measured
 *   from the camera to the shaded actor as GetDistanceReference() says: the same
 *   vtkToonDistanceReference and vtkToonDistanceMapping classes the painter uses for band
 *   counts (share the painter's reference to measure both alike), so near outlines are
 *   thick and far ones thin. The default mapping is 12 / d pixels clamped to [1, 4]. The
 *   width of the last draw in each renderer is kept (GetLastWidth()).
 * - It is drawn unlit in one colour (SetOutlineColor(), black by default) and is not
 *   pickable.
 *
 * The outline's own transform (position, orientation, scale, user matrix) is managed by
 * the outline itself; set the shaded actor's instead. Its mapper is its own; do not replace
 * it. A shaded actor whose mapper input is not vtkPolyData (a composite data set) needs a
 * topology input.
 */
#ifndef vtkToonOutlineActor_h
#define vtkToonOutlineActor_h

#include "ToonVTKRenderingToonModule.h" // For export macro
#include "vtkOpenGLActor.h"
#include "vtkToonDistanceMapping.h"   // For the width mapping
#include "vtkToonDistanceReference.h" // For the reference

#include <memory> // For std::unique_ptr

class vtkAlgorithmOutput;
class vtkCamera;
class vtkPolyData;
class vtkRenderer;

class TOONVTKRENDERINGTOON_EXPORT vtkToonOutlineActor : public vtkOpenGLActor
{
public:
  vtkTypeMacro(vtkToonOutlineActor, vtkOpenGLActor);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The widths, in pixels, that SetMinimumWidth() and SetMaximumWidth() accept.
  enum WidthLimits
  {
    LowestWidth = 1,
    HighestWidth = 64
  };

  ///@{
  /**
   * The actor whose outline is drawn. Default none: nothing is drawn. Not reference
   * counted; an actor that is deleted is forgotten and the outline draws nothing.
   */
  void SetShadedActor(vtkActor* actor);
  vtkActor* GetShadedActor();
  ///@}

  ///@{
  /**
   * A topology surface to use instead of the shaded actor's mapper input: a vtkPolyData in
   * the shaded actor's coordinates whose coincident points are already merged, such as
   * vtkToonSurfaceFilter's TopologySurfacePort. nullptr (the default) goes back to the shaded
   * actor's input.
   */
  void SetTopologyInputConnection(vtkAlgorithmOutput* port);
  void SetTopologyInputData(vtkPolyData* surface);
  ///@}

  /**
   * The topology surface the outline is computed on, brought up to date. nullptr when there
   * is no shaded actor or no usable input.
   */
  vtkPolyData* GetTopologySurface();

  ///@{
  /**
   * The distance-to-width mapping, in pixels. Default: K / d with K = 12, clamped to
   * [1, 4]. It may be shared with other outlines or with a painter. nullptr is refused with
   * an error.
   */
  vtkToonDistanceMapping* GetWidthMapping();
  void SetWidthMapping(vtkToonDistanceMapping* mapping);
  ///@}

  ///@{
  /**
   * Shorthands for GetWidthMapping()->SetMinimum()/SetMaximum(). Values outside
   * [LowestWidth, HighestWidth] are clamped, with a warning.
   */
  void SetMinimumWidth(double width);
  void SetMaximumWidth(double width);
  ///@}

  ///@{
  /**
   * Where the shaded actor's distance is measured to, and in which unit. Default: the
   * centre of its bounds, in world units. Share the painter's
   * (painter->GetDistanceReference()) so bands and widths follow one distance. nullptr is
   * refused with an error.
   */
  vtkToonDistanceReference* GetDistanceReference();
  void SetDistanceReference(vtkToonDistanceReference* reference);
  ///@}

  ///@{
  /**
   * The outline's colour, RGB in [0, 1]. Default black. It is the colour of every outline
   * pixel: the outline is drawn unlit.
   */
  void SetOutlineColor(double r, double g, double b);
  void SetOutlineColor(const double rgb[3]) { this->SetOutlineColor(rgb[0], rgb[1], rgb[2]); }
  void GetOutlineColor(double rgb[3]);
  ///@}

  /**
   * The width in pixels this outline uses at this camera distance.
   */
  double ComputeWidth(double distance) const;

  ///@{
  /**
   * The width in pixels and the camera distance of the last draw in the given renderer
   * (nullptr: the renderer it was last drawn in). -1 before the first draw there.
   */
  double GetLastWidth(vtkRenderer* renderer = nullptr) const;
  double GetLastDistance(vtkRenderer* renderer = nullptr) const;
  ///@}

  ///@{
  /**
   * Draw the outline for this renderer's camera, in the opaque pass or, when the outline's
   * opacity is below 1, in the translucent one. Nothing is drawn, and 0 returned, without
   * a shaded actor, while it is hidden, before the renderer has a camera, or without input.
   */
  int RenderOpaqueGeometry(vtkViewport* viewport) override;
  int RenderTranslucentPolygonalGeometry(vtkViewport* viewport) override;
  ///@}

  /**
   * The shaded actor's world bounds as the topology surface gives them; uninitialized when
   * nothing would be drawn. Does not run the view-dependent stages.
   */
  double* GetBounds() VTK_SIZEHINT(6) override;

protected:
  vtkToonOutlineActor();
  ~vtkToonOutlineActor() override;

  /**
   * Called before each draw, once the topology surface and the matrix are current, with the
   * renderer's camera and the width for it. Returns false to skip the draw.
   */
  virtual bool PrepareDraw(vtkRenderer* renderer, vtkCamera* camera, double width) = 0;

  /**
   * Everything before a draw: the checks, Synchronize(), the width for this renderer's
   * camera, its record, PrepareDraw(). Returns false when nothing is to be drawn.
   */
  bool BeginDraw(vtkViewport* viewport);

  /**
   * The output port of the topology surface, for the subclass's own stages. It changes
   * when a topology input is set or cleared; connect to it in PrepareDraw().
   */
  vtkAlgorithmOutput* GetTopologyPort();

  /**
   * Connects the topology stages to the current input and copies the shaded actor's
   * matrix. Returns false when there is nothing to outline.
   */
  bool Synchronize();

  /**
   * Makes the property an outline's: unlit (ambient 1, diffuse and specular 0), black.
   * Subclasses call it from their constructor, where GetProperty() already makes their
   * own property type.
   */
  void InitializeOutlineProperty();

private:
  vtkToonOutlineActor(const vtkToonOutlineActor&) = delete;
  void operator=(const vtkToonOutlineActor&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
