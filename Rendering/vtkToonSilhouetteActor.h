/**
 * @class   vtkToonSilhouetteActor
 * @brief   Outline actor that draws the silhouette, crease and border edges of its shaded actor
 *          as lines, as wide as its camera distance asks.
 *
 * Before each draw it hands its edge extractor (GetEdgeExtractor(), by default a
 * vtkToonPolyDataSilhouetteExtractor) the topology surface, the active camera of the
 * renderer it is drawn in and the shaded actor, and draws the lines the extractor returns.
 * Only the extraction runs again when the camera moves; the topology stages do not. Which
 * edges are drawn is the extractor's setting: silhouettes, creases (FeatureAngle 30
 * degrees) and borders are all on by default. Replacing the extractor (SetEdgeExtractor())
 * keeps everything else; the new extractor's own settings apply.
 *
 * Lines lie on the surface. Their fragments are pulled towards the camera by
 * CoincidentLineOffset units of VTK's coincident-topology offset (relative line offset
 * parameters of the line mapper; VTK applies a mapper's offsets only when the process-wide
 * vtkMapper::ResolveCoincidentTopology is PolygonOffset or the actor shows edges, so the
 * actor turns EdgeVisibility on in its own property, which does nothing else for lines).
 * The depth test is the usual one, so an edge behind the surface stays hidden while an edge
 * on it shows whole, without stippling.
 *
 * Line width: set on the property before each draw. Widths above one pixel are drawn by
 * OpenGL where the context allows (Mesa's llvmpipe, whose core profile accepts widths up to
 * 255) and by VTK's wide-line geometry shader otherwise. A new width does not rebuild a
 * shader unless it crosses one of those limits (one pixel, the hardware's widest line).
 *
 * Caveat: the inner half of a wide silhouette line lies over the surface next to the
 * silhouette, which turns towards the viewer there and so is nearer than the line and hides
 * it. Silhouettes show about their outer half; borders and creases on faces seen from the
 * front show their whole width. vtkToonHullActor draws silhouettes at full width outside
 * the object.
 */
#ifndef vtkToonSilhouetteActor_h
#define vtkToonSilhouetteActor_h

#include "ToonVTKRenderingToonModule.h" // For export macro
#include "vtkToonOutlineActor.h"

#include <memory> // For std::unique_ptr

class vtkPolyData;
class vtkToonEdgeExtractor;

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
   * The stage that extracts the edges. Default: a vtkToonPolyDataSilhouetteExtractor.
   * nullptr is refused with an error.
   */
  vtkToonEdgeExtractor* GetEdgeExtractor();
  void SetEdgeExtractor(vtkToonEdgeExtractor* extractor);
  ///@}

  ///@{
  /**
   * How far line fragments are pulled towards the camera, in VTK coincident-topology units
   * (16 units of a 24-bit depth buffer each). Default 20. Clamped to
   * [MinimumLineOffset, MaximumLineOffset].
   */
  vtkSetClampMacro(CoincidentLineOffset, double, MinimumLineOffset, MaximumLineOffset);
  vtkGetMacro(CoincidentLineOffset, double);
  ///@}

  /**
   * The lines of the last draw, as the extractor made them (see vtkToonEdgeExtractor for
   * the cell array that tells each line's kind). Empty before the first draw.
   */
  vtkPolyData* GetLines();

protected:
  vtkToonSilhouetteActor();
  ~vtkToonSilhouetteActor() override;

  bool PrepareDraw(vtkRenderer* renderer, vtkCamera* camera, double width) override;
  vtkProperty* MakeProperty() override;

  double CoincidentLineOffset = 20.0;

private:
  vtkToonSilhouetteActor(const vtkToonSilhouetteActor&) = delete;
  void operator=(const vtkToonSilhouetteActor&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
