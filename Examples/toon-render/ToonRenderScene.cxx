#include "ToonRenderScene.h"

#include "ToonRenderColorMaps.h"
#include "ToonRenderError.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkLight.h"
#include "vtkLookupTable.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkToonDistanceMapping.h"
#include "vtkToonOutline.h"
#include "vtkToonOutlineActor.h"
#include "vtkToonSurfaceFilter.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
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
// Layout of several inputs: the farthest eye it looks for, in scene sizes, and the largest
// angle from the view direction an input is put at.
constexpr double MaximumEyeDistance = 1000.0;
constexpr double MaximumLayoutAngle = 1.2; // radians, about 70 degrees
// Framing: the share of the picture left free on each side, and how many points of each
// actor the framing looks at (a sample, for large surfaces).
constexpr double FrameMargin = 0.06;
constexpr vtkIdType FramePointsPerActor = 20000;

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
  /// Half the extent of the surface across the view, up the view and along it.
  double HalfExtent[3] = { 0.0, 0.0, 0.0 };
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
  this->DistanceUnit = this->Opts.WorldUnits ? 1.0 : this->SceneSize;

  Options::Vector background = ParseColor("--background", this->Opts.Background);
  this->Renderer->SetBackground(background.data());
  if (!this->Opts.ColorBy.empty())
  {
    this->ColorByArray();
  }
  this->PlaceCamera();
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
  vtkProperty* property = item->Actor->GetProperty();
  Options::Vector color = ParseColor("--color", this->Opts.Color);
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
void Scene::PlaceCamera()
{
  const Options& o = this->Opts;
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  if (o.HasPosition)
  {
    camera->SetPosition(o.Position.data());
    camera->SetFocalPoint(o.FocalPoint.data());
    if (camera->GetDistance() <= 0.0 ||
      vtkMath::Distance2BetweenPoints(o.Position.data(), o.FocalPoint.data()) == 0.0)
    {
      throw Error("--position and --focal-point are the same point", Error::Usage);
    }
  }
  else
  {
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetPosition(0.0, 0.0, 1.0);
  }
  double up[3] = { o.ViewUp[0], o.ViewUp[1], o.ViewUp[2] };
  double direction[3];
  camera->GetDirectionOfProjection(direction);
  double side[3];
  vtkMath::Cross(direction, up, side);
  if (vtkMath::Norm(up) == 0.0 || vtkMath::Norm(side) < 1e-6 * vtkMath::Norm(up))
  {
    throw Error("--view-up " + std::to_string(up[0]) + "," + std::to_string(up[1]) + "," +
        std::to_string(up[2]) + " is zero or along the view direction",
      Error::Usage);
  }
  camera->SetViewUp(up);
  camera->OrthogonalizeViewUp();
  camera->Azimuth(o.Azimuth);
  camera->Elevation(o.Elevation);
  camera->OrthogonalizeViewUp();

  this->LayOut();
  camera->Zoom(o.Zoom);
  this->Renderer->ResetCameraClippingRange();
}

//------------------------------------------------------------------------------
std::vector<double> Scene::LayoutAngles(double firstDepth, double& left, double& right) const
{
  // Input i lies DepthStep scene sizes deeper than input i - 1, and to its right by SideStep
  // times the sum of their apparent half-widths, seen from the eye at their nearest depth.
  std::vector<double> angles;
  double lastHalf = 0.0;
  for (std::size_t i = 0; i < this->Items.size(); ++i)
  {
    const Item& item = *this->Items[i];
    const double depth =
      firstDepth + static_cast<double>(i) * this->Opts.DepthStep * this->SceneSize;
    const double half =
      std::atan(item.HalfExtent[0] / std::max(depth - item.HalfExtent[2], 1e-6 * depth));
    angles.push_back(i == 0 ? 0.0 : angles.back() + this->Opts.SideStep * (lastHalf + half));
    left = i == 0 ? -half : std::min(left, angles.back() - half);
    right = i == 0 ? half : std::max(right, angles.back() + half);
    lastHalf = half;
  }
  return angles;
}

//------------------------------------------------------------------------------
void Scene::MeasureExtents(const double right[3], const double up[3], const double forward[3])
{
  const double* axes[3] = { right, up, forward };
  for (auto& item : this->Items)
  {
    vtkPolyData* surface = item->Source.Surface->GetShadingSurface();
    const double* center = surface->GetCenter();
    vtkPoints* points = surface->GetPoints();
    const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
    const vtkIdType stride = std::max<vtkIdType>(1, n / FramePointsPerActor);
    for (int a = 0; a < 3; ++a)
    {
      item->HalfExtent[a] = 0.0;
    }
    const double scale = item->Actor->GetScale()[0];
    for (vtkIdType i = 0; i < n; i += stride)
    {
      double p[3];
      points->GetPoint(i, p);
      vtkMath::Subtract(p, center, p);
      vtkMath::MultiplyScalar(p, scale);
      for (int a = 0; a < 3; ++a)
      {
        item->HalfExtent[a] = std::max(item->HalfExtent[a], std::abs(vtkMath::Dot(p, axes[a])));
      }
    }
  }
}

//------------------------------------------------------------------------------
void Scene::LayOut()
{
  const Options& o = this->Opts;
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  if (this->Items.size() == 1)
  {
    if (!o.HasPosition)
    {
      this->FrameScene();
    }
    return;
  }
  double forward[3], up[3], right[3];
  camera->GetDirectionOfProjection(forward);
  camera->GetViewUp(up);
  vtkMath::Cross(forward, up, right);
  vtkMath::Normalize(right);
  vtkMath::Cross(right, forward, up);
  // Unless told to keep them, every input is scaled about its centre to the size of the
  // largest, so that near and far show the same object size at different depths.
  for (auto& item : this->Items)
  {
    vtkPolyData* surface = item->Source.Surface->GetShadingSurface();
    const double size = surface->GetLength();
    item->Actor->SetOrigin(surface->GetCenter());
    item->Actor->SetScale(o.KeepSizes || !(size > 0.0) ? 1.0 : this->SceneSize / size);
  }
  const double* firstCenter = this->Items.front()->Actor->GetCenter();
  this->MeasureExtents(right, up, forward);

  // Where the eye is, seen from it the first input's depth, angle to the right and height.
  double eye[3];
  double firstDepth, firstAngle, height;
  double left = 0.0, rightmost = 0.0;
  std::vector<double> angles;
  if (o.HasPosition)
  {
    camera->GetPosition(eye);
    double toFirst[3];
    vtkMath::Subtract(firstCenter, eye, toFirst);
    firstDepth = std::max(vtkMath::Dot(toFirst, forward), 1e-3 * this->SceneSize);
    firstAngle = std::atan(vtkMath::Dot(toFirst, right) / firstDepth);
    height = vtkMath::Dot(toFirst, up) / firstDepth;
    angles = this->LayoutAngles(firstDepth, left, rightmost);
  }
  else
  {
    // The nearest eye from which the row of inputs fits the view: the row's angular width
    // shrinks as the eye moves back, so bisect on the first input's depth.
    const double halfY = vtkMath::RadiansFromDegrees(camera->GetViewAngle() / 2.0);
    const double halfX = std::atan(std::tan(halfY) * static_cast<double>(o.Width) / o.Height);
    const auto fits = [&](double depth)
    {
      double l = 0.0, r = 0.0;
      this->LayoutAngles(depth, l, r);
      const double* half = this->Items.front()->HalfExtent;
      return r - l <= 2.0 * halfX * (1.0 - FrameMargin) &&
        std::atan(half[1] / std::max(depth - half[2], 1e-6 * depth)) <= halfY * (1.0 - FrameMargin);
    };
    double nearDepth = 0.5 * this->SceneSize;
    double farDepth = MaximumEyeDistance * this->SceneSize;
    for (int step = 0; step < 60; ++step)
    {
      const double middle = (nearDepth + farDepth) / 2.0;
      (fits(middle) ? farDepth : nearDepth) = middle;
    }
    firstDepth = farDepth;
    angles = this->LayoutAngles(firstDepth, left, rightmost);
    firstAngle = -(left + rightmost) / 2.0; // centres the row on the picture
    height = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      eye[c] = firstCenter[c] - firstDepth * (forward[c] + std::tan(firstAngle) * right[c]);
    }
  }

  for (std::size_t i = 1; i < this->Items.size(); ++i)
  {
    vtkActor* actor = this->Items[i]->Actor;
    const double depth = firstDepth + static_cast<double>(i) * o.DepthStep * this->SceneSize;
    const double across = std::tan(std::min(firstAngle + angles[i], MaximumLayoutAngle));
    const double* center = actor->GetCenter();
    double offset[3];
    for (int c = 0; c < 3; ++c)
    {
      offset[c] = eye[c] + depth * (forward[c] + height * up[c] + across * right[c]) - center[c];
    }
    actor->SetPosition(offset);
  }
  if (!o.HasPosition)
  {
    // Start the framing from the eye the row was laid out for.
    camera->SetPosition(eye);
    camera->SetFocalPoint(eye[0] + forward[0] * firstDepth,
      eye[1] + forward[1] * firstDepth,
      eye[2] + forward[2] * firstDepth);
    this->FrameScene();
  }
}

//------------------------------------------------------------------------------
void Scene::FrameScene()
{
  // Moves the camera, keeping its direction, to the nearest place from which every point of
  // every actor lies inside the view with a margin. For each side of the view frustum, the
  // plane through the outermost point with that side's slope fixes one line the camera must
  // lie on; two opposite sides fix the camera's offset across the view and its depth.
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  double forward[3], up[3], right[3];
  camera->GetDirectionOfProjection(forward);
  camera->GetViewUp(up);
  vtkMath::Cross(forward, up, right);
  vtkMath::Normalize(right);
  vtkMath::Cross(right, forward, up);
  const double aspect = static_cast<double>(this->Opts.Width) / this->Opts.Height;
  const double slopeY =
    std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle() / 2.0)) * (1.0 - FrameMargin);
  const double slopes[2] = { slopeY * aspect, slopeY };
  const double* axes[2] = { right, up };
  double lowest[2] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::max() };
  double highest[2] = { std::numeric_limits<double>::lowest(),
    std::numeric_limits<double>::lowest() };
  double nearest = std::numeric_limits<double>::max();
  double farthest = std::numeric_limits<double>::lowest();
  for (const auto& item : this->Items)
  {
    vtkPoints* points = item->Source.Surface->GetShadingSurface()->GetPoints();
    vtkMatrix4x4* matrix = item->Actor->GetMatrix(); // its position and scale
    const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
    const vtkIdType stride = std::max<vtkIdType>(1, n / FramePointsPerActor);
    for (vtkIdType i = 0; i < n; i += stride)
    {
      double q[4] = { 0.0, 0.0, 0.0, 1.0 };
      points->GetPoint(i, q);
      double p[4];
      matrix->MultiplyPoint(q, p);
      const double depth = vtkMath::Dot(p, forward);
      nearest = std::min(nearest, depth);
      farthest = std::max(farthest, depth);
      for (int a = 0; a < 2; ++a)
      {
        const double across = vtkMath::Dot(p, axes[a]);
        highest[a] = std::max(highest[a], across - slopes[a] * depth);
        lowest[a] = std::min(lowest[a], across + slopes[a] * depth);
      }
    }
  }
  if (nearest > farthest)
  {
    this->Renderer->ResetCamera();
    return;
  }
  double offset[2];
  double depth = std::numeric_limits<double>::max();
  for (int a = 0; a < 2; ++a)
  {
    offset[a] = (highest[a] + lowest[a]) / 2.0;
    depth = std::min(depth, (lowest[a] - highest[a]) / (2.0 * slopes[a]));
  }
  const double focalDepth = (nearest + farthest) / 2.0;
  double position[3], focal[3];
  for (int c = 0; c < 3; ++c)
  {
    const double across = offset[0] * right[c] + offset[1] * up[c];
    position[c] = across + depth * forward[c];
    focal[c] = across + focalDepth * forward[c];
  }
  camera->SetPosition(position);
  camera->SetFocalPoint(focal);
  camera->SetViewUp(up);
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
    mapping->SetNearDistance(o.Near * this->DistanceUnit);
    mapping->SetFarDistance(o.Far * this->DistanceUnit);
  }
  bands->SetK(o.K * this->DistanceUnit);
  if (o.Bands > 0)
  {
    bands->SetRange(o.Bands, o.Bands);
  }
  else
  {
    bands->SetRange(o.MinBands, o.MaxBands);
  }
  width->SetK(o.WidthK * this->DistanceUnit);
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
  Options::Vector color = ParseColor("--outline-color", this->Opts.OutlineColor);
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
      item->Outline->SetOutlineColor(color.data());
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
    state.Distance = vtkToonDistanceMapping::ComputeDistance(
      item->Actor, camera, vtkToonDistanceMapping::BoundsCenter);
    if (this->Painter->IsAttached(item->Actor))
    {
      state.Bands = this->Painter->GetLastBandCount(item->Actor, this->Renderer);
    }
    if (item->Outline)
    {
      state.LineWidth = item->Outline->GetLastWidth(this->Renderer);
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
