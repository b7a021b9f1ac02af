// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonRenderView
 * @brief   ParaView's "Toon Render View": a Render View that can ink a screen-space outline
 *          (vtkToonScreenOutlinePass) over everything it shows.
 *
 * Everything a Render View does is kept (the proxy is based on RenderView). On top, the
 * view owns a vtkToonScreenOutlinePass, installed as ParaView's image-processing pass
 * (vtkPVSynchronizedRenderer::SetImageProcessingPass(), as ParaView's Eye Dome Lighting
 * view installs its pass) whenever the outline is wanted:
 *
 * - ScreenOutline on (default off), or
 * - a visible vtkToonSurfaceRepresentation in this view whose OutlineKind is
 *   vtkToonOutline::Screen.
 *
 * The pass is screen-space: it inks the contours, depth jumps and creases of everything
 * visible in the view's 3D renderer, every representation (Surface, Toon Surface,
 * Wireframe, ...) alike, not only the representation that asked for it. Text, scalar bars
 * and other 2D annotations (drawn by the view's non-composited renderer) and the
 * orientation axes are not inked.
 *
 * Where it runs: on one process (the GUI, pvpython, pvbatch on one rank) the pass wraps the
 * view's camera pass. Under IceT compositing (pvbatch or pvserver on several ranks) it
 * wraps the IceT composite pass, which pastes the composited colour and depth into the
 * pass's framebuffer (SetUseDepthBuffer(true)): the lines are found in the composited
 * picture, so the cuts between the ranks' pieces get no line, and every rank ends with the
 * same picture as one rank.
 *
 * The outline's settings are the view's (the Toon Surface's outline width and colour are
 * for its silhouette and hull kinds): ScreenOutlineColor (black), the width mapping
 * (ScreenOutlineWidthMode K/d, linear or log; ScreenOutlineWidthK 5, ScreenOutlineNear 1.5,
 * ScreenOutlineFar 4.5; clamped to [ScreenOutlineMinimumWidth 1, ScreenOutlineMaximumWidth
 * 4] pixels), ScreenOutlineFeatureAngle (30 degrees) and ScreenOutlineDepthThreshold
 * (0.02). Each line pixel's width comes from its own camera distance, in scene sizes (the
 * diagonal of the bounds of all visible data, reduced over all ranks) unless
 * ScreenOutlineWorldUnits is on; the defaults match Toon Surface's outline defaults.
 *
 * Caveats: one image-processing pass per view, so Tone Mapping (which is one too) has no
 * effect while the outline is on; while ParaView makes a selection it takes the pass out
 * itself (vtkPVRenderView::PrepareSelect) and the view leaves it out until the selection is
 * done. A screenshot larger than the view is rendered in tiles, and each tile is inked on
 * its own: a line within its width of a tile's edge is cut there.
 */
#ifndef vtkToonRenderView_h
#define vtkToonRenderView_h

#include "ToonVTKParaViewToonModule.h" // For export macro
#include "vtkNew.h"                    // For vtkNew
#include "vtkPVRenderView.h"

class vtkToonScreenOutlinePass;

class TOONVTKPARAVIEWTOON_EXPORT vtkToonRenderView : public vtkPVRenderView
{
public:
  static vtkToonRenderView* New();
  vtkTypeMacro(vtkToonRenderView, vtkPVRenderView);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Ink the screen outline whatever the representations ask (default off). Off, the outline
   * is still drawn while a visible Toon Surface in this view has Outline Kind Screen.
   */
  void SetScreenOutline(int on);
  int GetScreenOutline() const { return this->ScreenOutline ? 1 : 0; }
  ///@}

  /**
   * 1 when the pass inks the view's pictures now (from the last render's decision), else 0.
   */
  int GetScreenOutlineActive() const { return this->ScreenOutlineActive ? 1 : 0; }

  ///@{
  /**
   * The lines' colour, RGB in [0, 1] (default black).
   */
  void SetScreenOutlineColor(double r, double g, double b);
  ///@}

  ///@{
  /**
   * The width mapping, in pixels: mode vtkToonDistanceMapping::InverseDistance (0, K / d,
   * the default), Linear (1) or Logarithmic (2), other values refused with a warning; K
   * (default 5), and the distances where linear and log give the maximum (near, 1.5) and
   * the minimum (far, 4.5), all positive (else refused with a warning); the width's range
   * (defaults 1 and 4 pixels, each clamped to [1, 64] with a warning). Distances are each
   * line pixel's camera distance, in scene sizes unless ScreenOutlineWorldUnits.
   */
  void SetScreenOutlineWidthMode(int mode);
  void SetScreenOutlineWidthK(double k);
  void SetScreenOutlineNear(double d);
  void SetScreenOutlineFar(double d);
  void SetScreenOutlineMinimumWidth(double width);
  void SetScreenOutlineMaximumWidth(double width);
  ///@}

  ///@{
  /**
   * Creases are drawn where the surface's normals differ by more than the feature angle
   * (default 30 degrees, clamped to [0, 180]; 180 draws none); depth jumps where a
   * neighbour lies off a pixel's tangent plane by more than the depth threshold times the
   * camera distance (default 0.02, clamped to [0, 1]). See vtkToonScreenOutlinePass.
   */
  void SetScreenOutlineFeatureAngle(double degrees);
  void SetScreenOutlineDepthThreshold(double threshold);
  ///@}

  ///@{
  /**
   * Distances (K, near, far) in world units instead of scene sizes (default off).
   */
  void SetScreenOutlineWorldUnits(int worldUnits);
  ///@}

  ///@{
  /**
   * Where the pass runs (default on: on the composited picture, as ParaView's
   * image-processing pass). Off, for checking only: it runs on each rank's own picture
   * before IceT composites them (as the view's render pass), which inks every cut between
   * the ranks' pieces as a contour. No difference on one process.
   */
  void SetScreenOutlineAfterCompositing(int after);
  ///@}

  /**
   * The pass, for tests and C++ callers; its settings are overwritten from this view's
   * before every render.
   */
  vtkToonScreenOutlinePass* GetScreenOutlinePass();

protected:
  vtkToonRenderView();
  ~vtkToonRenderView() override;

  /**
   * Decides whether the pass is wanted (ScreenOutline, or a visible Toon Surface asking for
   * Screen), installs or removes it, sets its scene size, then renders as a Render View.
   */
  void Render(bool interactive, bool skip_rendering) override;

private:
  vtkToonRenderView(const vtkToonRenderView&) = delete;
  void operator=(const vtkToonRenderView&) = delete;

  bool IsScreenOutlineWanted();
  void UpdateScreenOutline();
  // MinimumWidth and MaximumWidth into the pass's mapping and MaximumWidth.
  void UpdateWidths();

  vtkNew<vtkToonScreenOutlinePass> Pass;
  bool ScreenOutline = false;
  bool AfterCompositing = true;
  bool ScreenOutlineActive = false;
  bool WorldUnits = false;
  double MinimumWidth = 1.0;
  double MaximumWidth = 4.0;
};

#endif
