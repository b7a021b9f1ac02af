// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ToonRenderScene.h"

#include "ToonRenderColorMaps.h"
#include "ToonRenderError.h"
#include "ToonRenderLayout.h"
#include "ToonRenderOptionValues.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkLight.h"
#include "vtkLookupTable.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkToonDistanceMapping.h"
#include "vtkToonDistanceReference.h"
#include "vtkToonOutline.h"
#include "vtkToonCPUSilhouetteExtractor.h"
#include "vtkToonOutlineActor.h"
#include "vtkToonScreenOutlinePass.h"
#include "vtkToonSilhouetteActor.h"
#include "vtkToonSurfaceFilter.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <limits>

namespace toonrender
{
namespace
{
// The material: a little ambient light so that the darkest band is not black, a hard
// specular spot (the painter quantizes it into one level).
constexpr double Ambient = 0.15;
constexpr double Diffuse = 0.85;
constexpr double Specular = 0.3;
constexpr double SpecularPower = 40.0;
// The light, in camera coordinates (the camera at +z looking at the origin): from the upper
// left and in front, so that the terminator, where the bands are, faces the camera.
constexpr double LightPosition[3] = { -1.0, 1.0, 0.8 };

std::string ArrayNames(vtkFieldData* data)
{
  std::string list;
  for (int i = 0; i < data->GetNumberOfArrays(); ++i)
  {
    if (const char* name = data->GetArrayName(i))
    {
      list += (list.empty() ? "" : ", ") + std::string(name);
    }
  }
  return list.empty() ? "none" : list;
}
}

/// One actor and what belongs to it.
struct Scene::Item
{
  Input Source;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkSmartPointer<vtkToonOutlineActor> Outline;
  /// The array it is coloured by, "point:NAME" or "cell:NAME"; empty for the solid colour.
  std::string ColorArray;
};

//------------------------------------------------------------------------------
Scene::Scene(const Options& options)
  : Opts(options)
  , Renderer(vtkSmartPointer<vtkRenderer>::New())
  , Painter(vtkSmartPointer<vtkDistanceBinnedToonPainter>::New())
  , WidthMapping(vtkSmartPointer<vtkToonDistanceMapping>::New())
{
}

//------------------------------------------------------------------------------
Scene::~Scene()
{
  this->Painter->DetachAll();
}

//------------------------------------------------------------------------------
vtkRenderer* Scene::GetRenderer() const
{
  return this->Renderer;
}

//------------------------------------------------------------------------------
vtkToonDistanceMapping* Scene::GetBandMapping() const
{
  return this->Painter->GetBandMapping();
}

//------------------------------------------------------------------------------
vtkToonDistanceMapping* Scene::GetWidthMapping() const
{
  return this->WidthMapping;
}

//------------------------------------------------------------------------------
void Scene::Build(const std::vector<Input>& inputs)
{
  for (const auto& input : inputs)
  {
    this->AddActor(input);
  }
  this->SceneSize = 0.0;
  for (const auto& item : this->Items)
  {
    this->SceneSize =
      std::max(this->SceneSize, item->Source.Surface->GetShadingSurface()->GetLength());
  }
  if (!(this->SceneSize > 0.0))
  {
    this->SceneSize = 1.0;
  }
  // Distances in scene sizes: the mappings' K, near and far are given in this unit.
  vtkToonDistanceReference* reference = this->Painter->GetDistanceReference();
  if (this->Opts.WorldUnits)
  {
    reference->SetUnitToWorld();
  }
  else
  {
    reference->SetUnitToSceneSize();
    reference->SetSceneSize(this->SceneSize);
  }
  this->DistanceUnit = reference->GetUnitLength(nullptr);

  Vector3 background = ParseColor("--background", this->Opts.Background);
  this->Renderer->SetBackground(background.data());
  if (!this->Opts.ColorBy.empty())
  {
    this->ColorByArray();
  }
  Layout layout(this->Opts, this->Renderer, this->SceneSize);
  for (auto& item : this->Items)
  {
    layout.Add(item->Actor, item->Source.Surface->GetShadingSurface());
  }
  layout.Apply();
  this->SetUpLight();
  if (!this->Opts.Plain)
  {
    this->SetUpBands();
    this->SetUpOutlines();
  }
}

//------------------------------------------------------------------------------
void Scene::AddActor(const Input& input)
{
  auto item = std::make_unique<Item>();
  item->Source = input;
  item->Mapper->SetInputConnection(
    input.Surface->GetOutputPort(vtkToonSurfaceFilter::ShadingSurfacePort));
  item->Mapper->ScalarVisibilityOff();
  item->Actor->SetMapper(item->Mapper);
  // VTK's default Gouraud interpolation: VTK's OpenGL2 mapper lights every fragment with the
  // interpolated normal, so Phong gives the same picture (TestToonCoarseShellShading). Straight
  // band boundaries on coarse meshes come from the surface filter's angle-weighted normals.
  vtkProperty* property = item->Actor->GetProperty();
  Vector3 color = ParseColor("--color", this->Opts.Color);
  property->SetColor(color.data());
  property->SetAmbient(Ambient);
  property->SetDiffuse(Diffuse);
  property->SetSpecular(Specular);
  property->SetSpecularPower(SpecularPower);
  this->Renderer->AddActor(item->Actor);
  this->Items.push_back(std::move(item));
}

//------------------------------------------------------------------------------
void Scene::ColorByArray()
{
  const std::string& name = this->Opts.ColorBy;
  const std::string& where = this->Opts.ColorByAssociation;
  double range[2] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest() };
  for (auto& item : this->Items)
  {
    vtkPolyData* surface = item->Source.Surface->GetShadingSurface();
    vtkDataArray* array = nullptr;
    bool cells = false;
    if (where != "cell")
    {
      array = surface->GetPointData()->GetArray(name.c_str());
    }
    if (!array && where != "point")
    {
      array = surface->GetCellData()->GetArray(name.c_str());
      cells = array != nullptr;
    }
    if (!array)
    {
      const std::string kind = where.empty() ? "point or cell" : where;
      throw Error("--color-by " + Quote(name) + ": " + Quote(item->Source.Name) + " has no " +
        kind + " array of that name (point arrays: " + ArrayNames(surface->GetPointData()) +
        "; cell arrays: " + ArrayNames(surface->GetCellData()) + ")");
    }
    vtkPolyDataMapper* mapper = item->Mapper;
    mapper->ScalarVisibilityOn();
    if (cells)
    {
      mapper->SetScalarModeToUseCellFieldData();
    }
    else
    {
      mapper->SetScalarModeToUsePointFieldData();
    }
    mapper->SelectColorArray(name.c_str());
    item->ColorArray = (cells ? "cell:" : "point:") + name;
    const int components = array->GetNumberOfComponents();
    if (vtkUnsignedCharArray::SafeDownCast(array) && (components == 3 || components == 4))
    {
      mapper->SetColorModeToDirectScalars(); // colours, as PLY and OFF files store them
      continue;
    }
    mapper->SetColorModeToMapScalars();
    double r[2];
    array->GetRange(r, components == 1 ? 0 : -1);
    range[0] = std::min(range[0], r[0]);
    range[1] = std::max(range[1], r[1]);
  }
  if (range[0] > range[1])
  {
    return; // every input shows its own colours
  }
  if (range[1] - range[0] <= 0.0)
  {
    range[0] -= 0.5;
    range[1] += 0.5;
  }
  auto table = MakeColorMap(this->Opts.ColorMap, range[0], range[1]);
  for (auto& item : this->Items)
  {
    item->Mapper->SetLookupTable(table);
    item->Mapper->UseLookupTableScalarRangeOn();
  }
}

//------------------------------------------------------------------------------
void Scene::SetUpLight()
{
  vtkNew<vtkLight> light;
  light->SetLightTypeToCameraLight();
  light->SetPosition(LightPosition[0], LightPosition[1], LightPosition[2]);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  this->Renderer->RemoveAllLights();
  this->Renderer->AutomaticLightCreationOff();
  this->Renderer->AddLight(light);
}

//------------------------------------------------------------------------------
void Scene::SetUpBands()
{
  const Options& o = this->Opts;
  vtkToonDistanceMapping* bands = this->Painter->GetBandMapping();
  vtkToonDistanceMapping* width = this->WidthMapping;
  for (vtkToonDistanceMapping* mapping : { bands, width })
  {
    if (o.BandMapping == "linear")
    {
      mapping->SetModeToLinear();
    }
    else if (o.BandMapping == "log")
    {
      mapping->SetModeToLogarithmic();
    }
    else
    {
      mapping->SetModeToInverseDistance();
    }
    mapping->SetNearDistance(o.Near);
    mapping->SetFarDistance(o.Far);
  }
  bands->SetK(o.K);
  this->Painter->SetSmoothTransitions(o.SmoothTransitions);
  if (o.Bands > 0)
  {
    bands->SetRange(o.Bands, o.Bands);
  }
  else
  {
    bands->SetRange(o.MinBands, o.MaxBands);
  }
  width->SetK(o.WidthK);
  width->SetRange(o.MinWidth, o.MaxWidth);
  for (auto& item : this->Items)
  {
    this->Painter->Attach(item->Actor);
  }
}

//------------------------------------------------------------------------------
void Scene::SetUpOutlines()
{
  const int kind = vtkToonOutline::GetKindFromString(this->Opts.Outline.c_str());
  Vector3 color = ParseColor("--outline-color", this->Opts.OutlineColor);
  if (kind == vtkToonOutline::Screen)
  {
    // One pass for the whole picture; every pixel's width from its own camera distance,
    // through the same mapping and distance unit as the outline actors'.
    this->ScreenOutline = vtkToonOutline::AddScreenOutline(this->Renderer);
    this->ScreenOutline->SetWidthMapping(this->WidthMapping);
    this->ScreenOutline->SetDistanceReference(this->Painter->GetDistanceReference());
    // --min-width and --max-width (the mapping's range) decide the widths, as for the actors.
    this->ScreenOutline->SetMaximumWidth(vtkToonScreenOutlinePass::HighestWidth);
    this->ScreenOutline->SetOutlineColor(color.data());
    return;
  }
  for (auto& item : this->Items)
  {
    item->Outline = vtkToonOutline::AddOutline(this->Renderer, item->Actor, kind);
    if (item->Outline)
    {
      // The surface filter's topology surface: merged points, averaged normals, so no false
      // borders where the shading surface split its normals.
      item->Outline->SetTopologyInputConnection(
        item->Source.Surface->GetOutputPort(vtkToonSurfaceFilter::TopologySurfacePort));
      item->Outline->SetWidthMapping(this->WidthMapping);
      item->Outline->SetDistanceReference(this->Painter->GetDistanceReference());
      item->Outline->SetOutlineColor(color.data());
    }
    if (auto* silhouette = vtkToonSilhouetteActor::SafeDownCast(item->Outline))
    {
      silhouette->SetMinimumStrokeLength(this->Opts.MinStroke);
      if (auto* cpu = vtkToonCPUSilhouetteExtractor::SafeDownCast(silhouette->GetEdgeExtractor()))
      {
        cpu->SetSmoothSilhouettes(this->Opts.SmoothSilhouettes);
      }
      silhouette->SetSilhouetteExtractor(vtkToonSilhouetteActor::GetSilhouetteExtractorFromString(
        this->Opts.SilhouetteExtractor.c_str()));
    }
  }
}

//------------------------------------------------------------------------------
std::vector<ActorState> Scene::GetActorStates() const
{
  std::vector<ActorState> states;
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  for (const auto& item : this->Items)
  {
    ActorState state;
    state.Name = item->Source.Name;
    state.File = item->Source.File;
    state.DataType = item->Source.DataType;
    state.ColorArray = item->ColorArray;
    state.Points = item->Source.Points;
    state.Triangles = item->Source.Surface->GetShadingSurface()->GetNumberOfPolys();
    state.Scale = item->Actor->GetScale()[0];
    // The painter's numbers, in world units for the report.
    if (this->Painter->IsAttached(item->Actor))
    {
      state.Distance =
        this->Painter->GetDistance(item->Actor, this->Renderer) * this->DistanceUnit;
      state.Bands = this->Painter->GetBandCount(item->Actor, this->Renderer);
    }
    else
    {
      state.Distance =
        this->Painter->GetDistanceReference()->ComputeDistance(item->Actor, camera) *
        this->DistanceUnit;
    }
    if (item->Outline)
    {
      state.LineWidth = item->Outline->GetLastWidth(this->Renderer);
    }
    else if (this->ScreenOutline)
    {
      // The screen outline's width at the actor's distance (its lines vary per pixel).
      state.LineWidth = this->ScreenOutline->ComputeWidth(state.Distance / this->DistanceUnit);
    }
    // The screen rectangle of the actor's bounds.
    double bounds[6];
    item->Actor->GetBounds(bounds);
    double lo[2] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::max() };
    double hi[2] = { std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest() };
    for (int corner = 0; corner < 8; ++corner)
    {
      this->Renderer->SetWorldPoint(
        bounds[corner & 1 ? 1 : 0], bounds[corner & 2 ? 3 : 2], bounds[corner & 4 ? 5 : 4], 1.0);
      this->Renderer->WorldToDisplay();
      const double* d = this->Renderer->GetDisplayPoint();
      for (int c = 0; c < 2; ++c)
      {
        lo[c] = std::min(lo[c], d[c]);
        hi[c] = std::max(hi[c], d[c]);
      }
    }
    state.ScreenBox[0] = lo[0];
    state.ScreenBox[1] = lo[1];
    state.ScreenBox[2] = hi[0];
    state.ScreenBox[3] = hi[1];
    states.push_back(state);
  }
  return states;
}
}
