// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonSilhouetteStrategy
 * @brief   Abstract render-side strategy of vtkToonSilhouetteActor: draws the silhouettes,
 *          creases and borders of a topology surface for a camera in a renderer.
 *
 * The seam between the silhouette actor and the way its lines are found and drawn. The actor
 * keeps what every kind shares (the topology surface, the shaded actor, the width from
 * distance, the outline property and its colour, the depth offset, the stroke length) and
 * hands each draw to its current strategy:
 * - vtkToonCPUSilhouetteStrategy (SetSilhouetteExtractorToCPU(), the default): an edge
 *   extractor per camera on the host, its lines split by kind and drawn by line mappers, one
 *   chain per renderer;
 * - vtkToonGPUSilhouetteStrategy (SetSilhouetteExtractorToGPU()): every edge uploaded once
 *   (vtkToonEdgeSegmentFilter), the lines chosen in a vertex shader, one mapper per window.
 * vtkToonSilhouetteActor::SetSilhouetteStrategy() plugs in any other subclass.
 *
 * The calls, in the order the actor makes them:
 * - AttachTo(actor): when the actor starts (or starts again) using the strategy. DetachFrom(actor): when
 *   it stops (another strategy set with SetSilhouetteStrategy() or SetSilhouetteExtractor(),
 *   or the actor deleted): every strategy, the built-in ones too, is attached while it is
 *   the current one. A strategy serves one actor.
 * - Prepare(): before each draw of the actor in a renderer, with that renderer's active camera,
 *   the actor's topology port (its producer not necessarily up to date), the line width in
 *   pixels and the renderer's tiled size (both sides above 0). Brings up to date whatever that
 *   draw needs and returns whether there is anything to draw; false skips the draw.
 * - Render(): the draw itself, in that renderer, after a Prepare() that returned true. Draw
 *   mappers with vtkToonSilhouetteActor::RenderMapper(), which draws them with the actor's
 *   property (the outline colour and opacity) and matrix; the CPU kind's line shader hook is
 *   on the actor only while that kind is current, and edits only its own mappers.
 * - ReleaseGraphicsResources(window): the window's OpenGL objects (nullptr: every window's).
 *
 * Counters and results: GetShaderBuildCount() (the shader sources the strategy's mappers built
 * so far, which the actor adds up), GetLines() and GetSilhouetteLines() (the host-side lines of
 * the last draw, or nullptr when the strategy keeps none, as on the GPU).
 *
 * SetLineDrawing() is what every built-in strategy's line mappers get before a draw (the depth
 * offset, the property's own line width held at 1); a strategy of one's own may use it too.
 */
#ifndef vtkToonSilhouetteStrategy_h
#define vtkToonSilhouetteStrategy_h

#include "ToonVTKRenderingToonModule.h" // For export macro
#include "vtkObject.h"

class vtkAlgorithmOutput;
class vtkCamera;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkProperty;
class vtkRenderer;
class vtkToonSilhouetteActor;
class vtkWindow;

class TOONVTKRENDERINGTOON_EXPORT vtkToonSilhouetteStrategy : public vtkObject
{
public:
  vtkTypeMacro(vtkToonSilhouetteStrategy, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The actor starts or stops drawing with this strategy (see the class description).
  /// Default: nothing.
  virtual void AttachTo(vtkToonSilhouetteActor* actor);
  virtual void DetachFrom(vtkToonSilhouetteActor* actor);
  ///@}

  /**
   * Gets the draw of `actor` in `renderer` ready: its lines for `camera` (the renderer's
   * active camera) on the surface of `topology`, `width` pixels wide in a viewport of `size`
   * pixels. Returns false when nothing is to be drawn.
   */
  virtual bool Prepare(vtkToonSilhouetteActor* actor,
    vtkRenderer* renderer,
    vtkCamera* camera,
    vtkAlgorithmOutput* topology,
    double width,
    const int size[2]) = 0;

  /// Draws what the last Prepare() for `renderer` made ready.
  virtual void Render(vtkToonSilhouetteActor* actor, vtkRenderer* renderer) = 0;

  /// Releases the OpenGL objects of `window` (nullptr: of every window).
  virtual void ReleaseGraphicsResources(vtkWindow* window) = 0;

  /// How many shader sources the strategy's mappers built. Default 0.
  virtual int GetShaderBuildCount();

  ///@{
  /**
   * The lines of the last draw as the host knows them (see vtkToonSilhouetteActor::GetLines()
   * and GetSilhouetteLines()); nullptr, the default, when the strategy keeps none.
   */
  virtual vtkPolyData* GetLines();
  virtual vtkPolyData* GetSilhouetteLines();
  ///@}

  /**
   * Before a draw of line mappers: sets their relative coincident-topology line offset so that
   * their fragments are pulled `lineOffset` units towards the camera whatever the process-wide
   * line offset is (only when it differs, so that no shader is rebuilt), and puts the
   * property's line width back to 1 (the lines' geometry shader takes the width as a uniform).
   */
  static void SetLineDrawing(vtkProperty* property, double lineOffset, vtkPolyDataMapper* mapper);

protected:
  vtkToonSilhouetteStrategy() = default;
  ~vtkToonSilhouetteStrategy() override = default;

private:
  vtkToonSilhouetteStrategy(const vtkToonSilhouetteStrategy&) = delete;
  void operator=(const vtkToonSilhouetteStrategy&) = delete;
};

#endif
