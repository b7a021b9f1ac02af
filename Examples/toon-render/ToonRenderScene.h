/**
 * toonrender::Scene: the renderer toon-render draws: one actor per input with its mapper,
 * colours, place, band count (vtkDistanceBinnedToonPainter) and outline, one light, and the
 * camera.
 *
 * Several inputs are scaled, each about its centre, to the size of the largest (unless
 * KeepSizes), and laid out along the view direction: the first stays where its data is,
 * each later one is moved (by its actor's position, the data is not touched) so that the
 * centre of its bounds lies DepthStep scene sizes further from the camera than the one
 * before, and to its right on the picture: SideStep 1 puts them side by side, just touching
 * (by their extents across the view, seen from the camera at their nearest depth). Without an
 * explicit camera, the row is laid out for the nearest eye from which it fits the view,
 * centred; then the
 * camera moves (keeping its direction) to the nearest place from which every point of every
 * actor is in view (FrameScene). The scene size is the
 * largest input's bounding-box diagonal; the band mapping's K, near and far distances and the line
 * width's K are given in scene sizes (unless WorldUnits) and turned into world units here, so the
 * same options give the same picture for a model in millimetres and one in kilometres.
 *
 * All actors share one painter and so one band mapping: the band count differs between them
 * only through their distances. The line width has its own mapping, with the same mode and
 * near and far distances as the bands.
 */
#ifndef ToonRenderScene_h
#define ToonRenderScene_h

#include "ToonRenderLoader.h"
#include "ToonRenderOptions.h"

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <memory>
#include <string>
#include <vector>

class vtkActor;
class vtkDistanceBinnedToonPainter;
class vtkRenderer;
class vtkToonDistanceMapping;

namespace toonrender
{
/// What one actor showed in the last render.
struct ActorState
{
  std::string Name;
  std::string File; // empty for a built-in model
  std::string DataType;
  std::string ColorArray; // "point:NAME", "cell:NAME", or empty for the solid colour
  vtkIdType Points = 0;   // as read
  vtkIdType Triangles = 0;
  double Scale = 1.0; // the actor's scale (several inputs are sized alike)              // of the
                      // shading surface
  double Distance = 0.0;                // camera to the centre of the actor's bounds, world units
  double Bands = -1.0;                  // -1 with --plain
  double LineWidth = -1.0;              // pixels; -1 without an outline
  double ScreenBox[4] = { 0, 0, 0, 0 }; // x0, y0, x1, y1 in pixels, y up from the bottom
};

class Scene
{
public:
  explicit Scene(const Options& options);
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  /**
   * Makes the actors for the inputs, near to far, and places them and the camera. Throws
   * toonrender::Error when --color-by names an array an input does not have, or the camera
   * options contradict each other.
   */
  void Build(const std::vector<Input>& inputs);

  vtkRenderer* GetRenderer() const;

  /// The scene size in world units, and the unit distances are given in (scene size, or 1).
  double GetSceneSize() const { return this->SceneSize; }
  double GetDistanceUnit() const { return this->DistanceUnit; }

  /// The band mapping (in world units) and the line width mapping.
  vtkToonDistanceMapping* GetBandMapping() const;
  vtkToonDistanceMapping* GetWidthMapping() const;

  /// Each actor's state in the last render; call after rendering.
  std::vector<ActorState> GetActorStates() const;

private:
  struct Item;
  void AddActor(const Input& input);
  void ColorByArray();
  void PlaceCamera();
  void LayOut();
  void MeasureExtents(const double right[3], const double up[3], const double forward[3]);
  std::vector<double> LayoutAngles(double firstDepth, double& left, double& right) const;
  void FrameScene();
  void SetUpLight();
  void SetUpBands();
  void SetUpOutlines();

  const Options& Opts;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkDistanceBinnedToonPainter> Painter;
  vtkSmartPointer<vtkToonDistanceMapping> WidthMapping;
  std::vector<std::unique_ptr<Item>> Items;
  double SceneSize = 1.0;
  double DistanceUnit = 1.0;
};
}

#endif
