// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonSilhouetteActor
 * @brief   Outline actor that draws the silhouette, crease and border edges of its shaded actor
 *          as lines, as wide as its camera distance asks.
 *
 * How the lines are found and drawn is the actor's strategy (vtkToonSilhouetteStrategy): before
 * each draw the actor hands it the topology surface, the renderer, its active camera and the
 * line width, and the strategy draws. Two are built in, chosen with SetSilhouetteExtractor():
 * the CPU kind (vtkToonCPUSilhouetteStrategy, the default, described here) and the GPU kind
 * (vtkToonGPUSilhouetteStrategy); SetSilhouetteStrategy() plugs in any other.
 *
 * The CPU kind hands its edge extractor (GetEdgeExtractor(), by default a
 * vtkToonCPUSilhouetteExtractor) the topology surface, the active camera of the
 * renderer it is drawn in and the shaded actor, and draws the lines the extractor returns.
 * Only the extraction runs again when the camera moves; the topology stages do not. Each
 * renderer the actor is drawn in has its own view-dependent chain (its extraction's lines,
 * their split and the two line mappers with their buffers), kept while that renderer
 * lives: a renderer runs the extraction again only when its camera, the shaded actor's
 * matrix (by value), the topology surface or the extractor's settings changed since its
 * own last extraction, so two renderers with still cameras run nothing. Which
 * edges are drawn is the extractor's setting: silhouettes, creases (FeatureAngle 30
 * degrees) and borders are all on by default. Replacing the extractor (SetEdgeExtractor())
 * keeps everything else; the new extractor's own settings apply.
 *
 * Silhouette lines are drawn beside the object, border and crease lines on it. The lines
 * are split by kind (the extractor's EdgeKinds cell array) and drawn by two mappers:
 * - Silhouette lines are moved on screen, in the vertex shader, away from the object by
 *   half their thickness, so that their inner edge lies on the silhouette and their whole
 *   width shows. (Drawn on the silhouette, the inner half of a wide line lies over the
 *   surface beside it, which turns towards the viewer there and hides it; no fixed depth
 *   offset covers that.) Each segment moves square to itself, to the side away from the
 *   polygons on its edge, which is the outside whatever the winding of the surface, so a
 *   surface wound inside out is outlined the same way. Where the silhouette turns, segments
 *   are lengthened to meet (a mitre for turns up to a right angle). The lines reach a
 *   quarter of a pixel into the object, so that no background shows between line and
 *   object. The width and viewport reach the shader as uniforms set before each draw,
 *   through a per-actor vtkOpenGLRenderPass: moving the camera or a new width never
 *   rebuilds a shader (GetShaderBuildCount()). GetSilhouetteLines() gives the moved lines.
 * - Border, crease and non-manifold lines stay where the extractor put them: centred on
 *   their edges.
 *
 * Depth: the lines keep their edges' depth. Their fragments are pulled towards the camera
 * by CoincidentLineOffset units of VTK's coincident-topology offset (relative line offset
 * parameters of both line mappers; VTK applies a mapper's offsets only when the
 * process-wide vtkMapper::ResolveCoincidentTopology is PolygonOffset or the actor shows
 * edges, so the actor turns EdgeVisibility on in its own property, which does nothing else
 * for lines). The depth test is the usual one, so an edge behind the surface stays hidden
 * (a silhouette behind another object too, moved or not), while an edge on it shows whole,
 * without stippling.
 *
 * Line width: every line, silhouette, crease, border and non-manifold alike, is drawn as a
 * screen-space quad exactly as wide as the mapped width, whatever its direction on screen (a
 * geometry shader of the actor's own replaces OpenGL's wide lines, which are up to 1.4 times
 * thinner at 45 degrees, and VTK's). The quad's two long edges cover partial pixels (the
 * fragment's alpha is the share of the pixel the line covers across), so a width of 2.4
 * pixels shows as 2.4 and the width changes smoothly with distance rather than in whole
 * pixels. Lines other than silhouettes get square caps of half the width at their ends, so
 * that borders and creases meet at corners without a notch. The width reaches the shaders
 * as a uniform: a new width never rebuilds a shader. The property's own line width is kept
 * at 1 (the actor sets it back), and RenderLinesAsTubes has no effect on these unlit lines.
 *
 * Caveats: a line pixel that is only partly covered is blended with what was drawn before
 * it and writes depth, so an object drawn later behind a line's soft edge does not show
 * through that edge (the edge keeps the blend with what was there before). At a cusp, where
 * the silhouette turns by more than a right angle, segments are not lengthened (a mitre
 * there would be a spike), so a small notch can show on the outer edge. Silhouette segments are drawn on points of their own,
 * so with an outline opacity below 1 the overlaps at joints are a little darker.
 * vtkToonHullActor draws a band in one piece instead.
 */
#ifndef vtkToonSilhouetteActor_h
#define vtkToonSilhouetteActor_h

#include "ToonVTKRenderingToonModule.h" // For export macro
#include "vtkToonOutlineActor.h"

#include <memory> // For std::unique_ptr

class vtkPolyData;
class vtkToonEdgeExtractor;
class vtkToonGPUSilhouetteMapper;
class vtkToonSilhouetteStrategy;

class TOONVTKRENDERINGTOON_EXPORT vtkToonSilhouetteActor : public vtkToonOutlineActor
{
public:
  static vtkToonSilhouetteActor* New();
  vtkTypeMacro(vtkToonSilhouetteActor, vtkToonOutlineActor);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The range of CoincidentLineOffset.
  static constexpr double MinimumLineOffset = 0.0;
  static constexpr double MaximumLineOffset = 1000.0;

  ///@{
  /**
   * The stage that extracts the edges: the CPU kind's (vtkToonCPUSilhouetteStrategy), whose
   * Silhouettes, Creases, Borders and FeatureAngle the GPU kind reads too. Default: a
   * vtkToonCPUSilhouetteExtractor. nullptr is refused with an error.
   */
  vtkToonEdgeExtractor* GetEdgeExtractor();
  void SetEdgeExtractor(vtkToonEdgeExtractor* extractor);
  ///@}

  /// Where silhouettes are found (SetSilhouetteExtractor()).
  enum SilhouetteExtractors
  {
    CPUExtractor = 0,
    GPUExtractor = 1
  };

  ///@{
  /**
   * Where the lines are chosen. CPUExtractor (the default): on the host, by the edge extractor,
   * for each camera of each renderer, as described above. GPUExtractor: in the vertex shader of
   * a vtkToonGPUSilhouetteMapper, which gets every edge of the topology surface once
   * (vtkToonEdgeSegmentFilter) and decides at each draw which are silhouettes, creases and
   * borders, with the edge extractor's Silhouettes, Creases, Borders and FeatureAngle (a
   * subclass's other settings do not apply), so that a camera move costs the host no work and
   * one upload serves every renderer of a window (each further window gets a mapper and an
   * upload of its own). The GPU kind draws the same lines, with the
   * same width, shift, depth offset and colour, but GetLines() and GetSilhouetteLines() stay
   * empty, since the host never knows which edges were drawn. Clamped to [CPUExtractor,
   * GPUExtractor]. Setting it makes that kind's built-in strategy the current one, in place
   * of one set with SetSilhouetteStrategy().
   */
  void SetSilhouetteExtractor(int extractor);
  vtkGetMacro(SilhouetteExtractor, int);
  void SetSilhouetteExtractorToCPU() { this->SetSilhouetteExtractor(CPUExtractor); }
  void SetSilhouetteExtractorToGPU() { this->SetSilhouetteExtractor(GPUExtractor); }
  ///@}

  /// "cpu", "gpu"; nullptr for any other value.
  static const char* GetSilhouetteExtractorAsString(int extractor);

  /// The extractor named by "cpu" or "gpu", in any letter case; -1 for any other string,
  /// nullptr included.
  static int GetSilhouetteExtractorFromString(const char* name);

  /// The GPU kind's mapper of the first window it is drawn in, for its counters (uploads,
  /// shader builds); it is the actor's own, do not reconnect it.
  vtkToonGPUSilhouetteMapper* GetGPUSilhouetteMapper();

  ///@{
  /**
   * The strategy that draws the lines (see vtkToonSilhouetteStrategy for what it is asked).
   * Default: the CPU kind's built-in vtkToonCPUSilhouetteStrategy; SetSilhouetteExtractor()
   * picks a built-in one. Setting another plugs it in: it gets AttachTo() now and DetachFrom()
   * when it is replaced or the actor is deleted; the extractor, GetSilhouetteExtractor() and
   * the built-in strategies are kept. nullptr is refused with an error.
   */
  void SetSilhouetteStrategy(vtkToonSilhouetteStrategy* strategy);
  vtkToonSilhouetteStrategy* GetSilhouetteStrategy();
  ///@}

  /**
   * For strategies: draws this actor (its property and matrix) with `mapper` in `renderer`, as
   * vtkActor::Render() does.
   */
  void RenderMapper(vtkRenderer* renderer, vtkMapper* mapper);

  ///@{
  /**
   * How far line fragments are pulled towards the camera, in VTK coincident-topology units
   * (16 units of a 24-bit depth buffer each). Default 20. Clamped to
   * [MinimumLineOffset, MaximumLineOffset].
   */
  vtkSetClampMacro(CoincidentLineOffset, double, MinimumLineOffset, MaximumLineOffset);
  vtkGetMacro(CoincidentLineOffset, double);
  ///@}

  ///@{
  /**
   * Strokes (connected groups of lines, of any kind) shorter than this on screen, in pixels,
   * are not drawn; see vtkToonStrokeFilter, which measures them with the renderer's camera and
   * viewport. Default 0: every line is drawn. With a length above 0 the lines of a renderer
   * are extracted again when its camera, the shaded actor's matrix or the viewport's size
   * changed, also with silhouettes off. Clamped to [vtkToonStrokeFilter::MinimumStrokeLength,
   * vtkToonStrokeFilter::MaximumStrokeLength].
   */
  void SetMinimumStrokeLength(double pixels);
  vtkGetMacro(MinimumStrokeLength, double);
  ///@}

  /**
   * The lines of the last draw (in the renderer drawn last), as the extractor made them, less
   * the strokes shorter than MinimumStrokeLength (see vtkToonEdgeExtractor for the cell array
   * that tells each line's kind): the current strategy's GetLines(). Empty before the first
   * draw, and with the GPU extractor or a strategy that keeps none.
   */
  vtkPolyData* GetLines();

  /**
   * The silhouette lines of the last draw, the ones moved off the object: on points of
   * their own, with the normals and outward vectors the shift reads as point arrays. Empty
   * before the first draw, when no line is a silhouette, and with the GPU extractor.
   */
  vtkPolyData* GetSilhouetteLines();

  /**
   * How many times the silhouette lines' mappers (one per renderer) built shader source with
   * the shift, and the other lines' mappers with the quads: at the first draw of each in each
   * renderer and when the property changes (the colour), never for a camera move or a new
   * width. The GPU kind's mappers' builds are counted too, and those of a strategy set with
   * SetSilhouetteStrategy() while it is the current one.
   */
  int GetShaderBuildCount() const;

  ///@{
  /**
   * Render() with the actor's own mapper (the CPU kind's first silhouette mapper) hands the
   * draw to the current strategy; ReleaseGraphicsResources() releases every strategy's.
   */
  void Render(vtkRenderer* renderer, vtkMapper* mapper) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;
  ///@}

protected:
  vtkToonSilhouetteActor();
  ~vtkToonSilhouetteActor() override;

  bool PrepareDraw(vtkRenderer* renderer, vtkCamera* camera, double width) override;

  double CoincidentLineOffset = 20.0;
  double MinimumStrokeLength = 0.0;
  int SilhouetteExtractor = CPUExtractor;

private:
  vtkToonSilhouetteActor(const vtkToonSilhouetteActor&) = delete;
  void operator=(const vtkToonSilhouetteActor&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
