// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * toonrender::Scene: the renderer toon-render draws: one actor per input with its mapper,
 * colours, band count (vtkDistanceBinnedToonPainter) and outline (vtkToonOutline), one
 * light, and the camera and the places of the actors (toonrender::Layout).
 *
 * The scene size is the largest input's bounding-box diagonal. The band mapping's K, near
 * and far distances and the line width's K are given in scene sizes (unless --world-units):
 * the painter's vtkToonDistanceReference, shared by every outline, measures distances in that
 * unit, so the same options give the same picture for a model in millimetres and one in
 * kilometres.
 *
 * All actors share one painter and so one band mapping: the band count differs between them
 * only through their distances. The line width has its own mapping, shared by all outlines,
 * with the same mode and near and far distances as the bands. --outline screen is one
 * vtkToonScreenOutlinePass on the renderer instead of an outline actor per input, with that
 * mapping and the painter's distance reference.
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
class vtkToonScreenOutlinePass;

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
  double LineWidth = -1.0;              // pixels (screen: at Distance); -1 without an outline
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
  void SetUpLight();
  void SetUpBands();
  void SetUpOutlines();

  const Options& Opts;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkDistanceBinnedToonPainter> Painter;
  vtkSmartPointer<vtkToonDistanceMapping> WidthMapping;
  vtkSmartPointer<vtkToonScreenOutlinePass> ScreenOutline; // --outline screen
  std::vector<std::unique_ptr<Item>> Items;
  double SceneSize = 1.0;
  double DistanceUnit = 1.0;
};
}

#endif
