// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonHullActor
 * @brief   Outline actor that draws an inverted hull: its shaded actor's surface extruded on
 *          screen along averaged normals, front faces culled.
 *
 * The classic two-pass outline, done so that it leaves neither gaps nor cracks:
 * - The hull is extruded in the vertex shader, in screen space: each vertex moves by the
 *   outline width, in pixels, along its normal as projected on screen. A model scaled by a
 *   few percent instead grows with the model's size and leaves a gap between outline and
 *   object at concave parts (a teapot's spout); extruding along the normal does not.
 * - The normals are averaged over all triangles at a point of the topology surface: the ones
 *   it carries (vtkToonSurfaceFilter's port 1 has them, as point array "Normals") unless
 *   AutoOrientNormals is on, else computed here (vtkPolyDataNormals, splitting off, on the
 *   merged surface), so a hard edge or corner
 *   has one normal and the hull stays closed there: no crack where two faces meet, the
 *   problem three.js's OutlineEffect has with hard normals. They reach the shader as the
 *   vertex attribute toonHullNormalMC (vtkOpenGLPolyDataMapper::MapDataArrayToVertexAttribute),
 *   so the hull is drawn unlit.
 * - Front faces are culled, so only the extruded back faces show, around the object where
 *   nothing of the object is in front of them. A small depth offset (DepthOffset, a
 *   fraction of the distance from the eye) is a safety margin that keeps the object in
 *   front of its own hull where their depths tie or nearly do. (With Mesa's llvmpipe no
 *   scene was found where it matters, even for the inside of an open cylinder: the visible
 *   inner wall's hull is extruded toward farther surface and loses the depth test anyway.)
 *
 * The width, the thickness of the hull beyond the silhouette, comes from the distance
 * mapping (see vtkToonOutlineActor). It reaches the shader as a uniform set before each
 * draw, with the viewport size, through a per-actor vtkOpenGLRenderPass: moving the camera,
 * a new width, a new mapping or a new DepthOffset never rebuilds a shader
 * (GetShaderBuildCount()). Changing the property (the colour) does, as for any VTK actor.
 *
 * Ghost cells of the topology surface (vtkGhostType DUPLICATECELL, a piece of distributed
 * data) take part in the averaged normals, so that neighbouring pieces extrude their shared
 * points alike and the hull has no seam at a piece boundary; they are not drawn.
 *
 * Open surfaces (a cut-away, a terrain patch, a clipped isosurface) have no back faces
 * beyond their borders, where the hull alone would leave them unlined. Their border edges
 * (edges of one polygon in the topology surface's edge table) get a line of the same width
 * instead, so a hull-outlined open surface is outlined all round: GetBorderActor(), a
 * vtkToonSilhouetteActor drawn with the hull that follows the hull's shaded actor, topology
 * surface, width mapping, distance reference, colour and opacity, and whose extractor keeps
 * border edges only (BorderLinesOff() leaves them out). Its lines are centred on the borders, so
 * the ink reaches the hull's width across them, half over the surface and half beside it; they are
 * found once per surface, never per view, and a closed surface has none.
 *
 * Caveats: the winding of the surface decides what is culled, so the surface must be
 * consistently oriented with its normals pointing out (AutoOrientNormals can orient a
 * closed surface). At the ends of a straight hard edge
 * the averaged normal points diagonally, so the outline beside such an edge can be narrower
 * than the width (the extrusion is not square to the edge), while it is the full width at
 * the corner.
 */
#ifndef vtkToonHullActor_h
#define vtkToonHullActor_h

#include "ToonVTKRenderingToonModule.h" // For export macro
#include "vtkToonOutlineActor.h"

#include <memory> // For std::unique_ptr

class vtkPolyData;
class vtkToonSilhouetteActor;

class TOONVTKRENDERINGTOON_EXPORT vtkToonHullActor : public vtkToonOutlineActor
{
public:
  static vtkToonHullActor* New();
  vtkTypeMacro(vtkToonHullActor, vtkToonOutlineActor);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The range of DepthOffset.
  static constexpr double MinimumDepthOffset = 0.0;
  static constexpr double MaximumDepthOffset = 0.1;

  /// The name of the vertex attribute that carries the averaged normals.
  static const char* GetNormalAttributeName();

  ///@{
  /**
   * Orient the averaged normals to point out of the surface
   * (vtkPolyDataNormals::AutoOrientNormals), reordering triangles to match. Only meaningful
   * for closed manifold surfaces. Default off: the surface's own winding, made consistent,
   * decides.
   */
  void SetAutoOrientNormals(bool orient);
  bool GetAutoOrientNormals();
  vtkBooleanMacro(AutoOrientNormals, bool);
  ///@}

  ///@{
  /**
   * How far the hull is pushed back, as a fraction of each point's distance from the eye
   * along its line of sight (along the direction of projection for a parallel camera):
   * 0.001 pushes a point 10 units away by 0.01. Relative to the distance, it is the same
   * share of the view near and far and whatever the near plane, where a constant in
   * normalized depth would be a tiny distance near the camera and a large one far away
   * (under perspective, with a near plane n, normalized depth d at distance z is a distance
   * of about d * z * z / (2 * n)), so that a far object's hull would vanish behind scenery
   * just behind the object. Under a parallel projection, where the camera's distance does
   * not show in the picture, the push is DepthOffset times the view's half height
   * (ParallelScale) instead. Points do not move on screen. Default 0.001, enough for a
   * 24-bit depth buffer at VTK's default near-plane tolerance (0.001 of the far distance).
   * Clamped to [MinimumDepthOffset, MaximumDepthOffset].
   */
  vtkSetClampMacro(DepthOffset, double, MinimumDepthOffset, MaximumDepthOffset);
  vtkGetMacro(DepthOffset, double);
  ///@}

  /**
   * The surface the hull is drawn from: the topology surface with its averaged normals
   * (point array "Normals"), brought up to date. nullptr without usable input.
   */
  vtkPolyData* GetHullSurface();

  /**
   * How many times the mapper built shader source with the hull code, and the border lines'
   * mappers theirs: at the first draw and when the property or the data layout changes,
   * never for a camera move or a new width.
   */
  int GetShaderBuildCount() const;

  ///@{
  /**
   * Draw the border lines of an open surface with the hull (see the class notes). Default
   * on.
   */
  vtkSetMacro(BorderLines, bool);
  vtkGetMacro(BorderLines, bool);
  vtkBooleanMacro(BorderLines, bool);
  ///@}

  /**
   * The border lines drawn with the hull (see the class notes). It takes its settings from
   * the hull before each draw; read it (GetLines(), GetLastWidth()), do not configure it.
   */
  vtkToonSilhouetteActor* GetBorderActor();

  ///@{
  /**
   * Draw the hull, then its border lines, and release both.
   */
  int RenderOpaqueGeometry(vtkViewport* viewport) override;
  int RenderTranslucentPolygonalGeometry(vtkViewport* viewport) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;
  ///@}

protected:
  vtkToonHullActor();
  ~vtkToonHullActor() override;

  bool PrepareDraw(vtkRenderer* renderer, vtkCamera* camera, double width) override;

  /// Gives the border lines the hull's settings; false when there is nothing to outline.
  bool SynchronizeBorders();

  double DepthOffset = 0.001;
  bool BorderLines = true;

private:
  vtkToonHullActor(const vtkToonHullActor&) = delete;
  void operator=(const vtkToonHullActor&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
