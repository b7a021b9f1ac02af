// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonSilhouetteActor.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCamera.h"
#include "vtkDataObject.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkToonCPUSilhouetteExtractor.h"
#include "vtkToonEdgeSegmentFilter.h"
#include "vtkToonGPUSilhouetteMapper.h"
#include "vtkToonSilhouetteLineSplitter.h"
#include "vtkToonSilhouettePass.h"
#include "vtkToonStrokeFilter.h"
#include "vtkTrivialProducer.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cctype>
#include <initializer_list>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkToonSilhouetteActor);

namespace
{
void ConfigureMappers(vtkPolyDataMapper* silhouetteMapper, vtkPolyDataMapper* edgeMapper)
{
  // What the shift reads, as vertex attributes of the silhouette lines.
  const std::pair<const char*, const char*> attributes[] = {
    { vtkToonSilhouettePass::GetOtherEndAttributeName(),
      vtkToonSilhouetteLineSplitter::GetOtherEndArrayName() },
    { vtkToonSilhouettePass::GetBeyondAttributeName(),
      vtkToonSilhouetteLineSplitter::GetBeyondArrayName() },
    { vtkToonSilhouettePass::GetOutwardAttributeName(),
      vtkToonSilhouetteLineSplitter::GetOutwardArrayName() },
  };
  for (const auto& attribute : attributes)
  {
    silhouetteMapper->MapDataArrayToVertexAttribute(
      attribute.first, attribute.second, vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
  }
  for (vtkPolyDataMapper* mapper : { silhouetteMapper, edgeMapper })
  {
    mapper->ScalarVisibilityOff();
  }
}

bool SameMatrix(vtkMatrix4x4* a, vtkMatrix4x4* b)
{
  return std::equal(a->GetData(), a->GetData() + 16, b->GetData());
}

// What both kinds' line mappers get before each draw: the depth offset, and the property's
// own width held at 1. The width reaches the lines' geometry shader as a uniform
// (vtkToonSilhouettePass, vtkToonGPUSilhouetteMapper), so the mappers add no wide-line code of
// their own; a width set on the property is put back once, at the cost of one rebuild.
void SetLineDrawing(
  vtkProperty* property, double lineOffset, std::initializer_list<vtkPolyDataMapper*> mappers)
{
  // Net offset: none from the slope, lineOffset units towards the camera, whatever the
  // process-wide line offset is.
  double globalFactor, globalUnits;
  vtkMapper::GetResolveCoincidentTopologyLineOffsetParameters(globalFactor, globalUnits);
  const double wantFactor = -globalFactor;
  const double wantUnits = -globalUnits - lineOffset;
  for (vtkPolyDataMapper* mapper : mappers)
  {
    double factor, units;
    mapper->GetRelativeCoincidentTopologyLineOffsetParameters(factor, units);
    if (factor != wantFactor || units != wantUnits)
    {
      mapper->SetRelativeCoincidentTopologyLineOffsetParameters(wantFactor, wantUnits);
    }
  }
  if (property->GetLineWidth() != 1.0f)
  {
    property->SetLineWidth(1.0f);
  }
}
}

struct vtkToonSilhouetteActor::Internals
{
  // The view-dependent chain of one renderer: its extraction (a shallow copy of the
  // extractor's output, taken when it ran for this renderer), its split and its two
  // mappers with their buffers, and what the extraction was made from. Another renderer
  // drawing in between touches none of it, so a renderer whose camera did not move runs
  // nothing again.
  struct View
  {
    vtkWeakPointer<vtkRenderer> Renderer;
    vtkNew<vtkPolyData> Lines;
    vtkNew<vtkTrivialProducer> LinesProducer;
    vtkNew<vtkToonSilhouetteLineSplitter> Splitter;
    // The silhouette lines, moved off the object by the pass.
    vtkSmartPointer<vtkPolyDataMapper> SilhouetteMapper;
    // Every other line, where the extractor put it.
    vtkSmartPointer<vtkPolyDataMapper> EdgeMapper;

    bool Extracted = false;
    vtkToonEdgeExtractor* Extractor = nullptr; // compared only, never dereferenced
    vtkMTimeType SettingsTime = 0;
    vtkDataObject* Surface = nullptr; // compared only
    vtkMTimeType SurfaceTime = 0;
    vtkCamera* Camera = nullptr; // compared only
    vtkMTimeType CameraTime = 0;
    vtkActor* Shaded = nullptr; // compared only
    vtkNew<vtkMatrix4x4> Matrix;
    double MinimumStrokeLength = 0.0;
    int Size[2] = { 0, 0 };
  };

  vtkSmartPointer<vtkToonEdgeExtractor> Extractor;
  // The actor's own mapper and its partner, used by the first renderer's view.
  vtkNew<vtkPolyDataMapper> SilhouetteMapper;
  vtkNew<vtkPolyDataMapper> EdgeMapper;
  vtkNew<vtkToonSilhouettePass> Pass;
  // Drops the short strokes of the extractor's lines (MinimumStrokeLength above 0).
  vtkNew<vtkToonStrokeFilter> Strokes;
  std::vector<std::unique_ptr<View>> Views;
  // The view of the last draw, for GetLines() and Render().
  View* Current = nullptr;
  // What GetLines() and GetSilhouetteLines() give before the first draw.
  vtkNew<vtkPolyData> Empty;
  // The GPU kind: every edge of the topology surface once, chosen in the vertex shader, one
  // mapper (with its buffers) for every renderer of a window: the first window's is the
  // actor's own, other windows (other OpenGL contexts) get one each.
  vtkNew<vtkToonEdgeSegmentFilter> Segments;
  vtkNew<vtkToonGPUSilhouetteMapper> GPUMapper;
  struct GPUView
  {
    vtkWeakPointer<vtkRenderWindow> Window;
    vtkSmartPointer<vtkToonGPUSilhouetteMapper> Mapper;
  };
  std::vector<GPUView> GPUViews;
  // The GPU mapper of the last draw, for Render().
  vtkToonGPUSilhouetteMapper* CurrentGPUMapper = nullptr;

  vtkToonGPUSilhouetteMapper* GPUMapperFor(vtkRenderWindow* window)
  {
    // Windows that were deleted: VTK released their graphics resources already.
    this->GPUViews.erase(std::remove_if(this->GPUViews.begin(),
                           this->GPUViews.end(),
                           [](const GPUView& view) { return !view.Window; }),
      this->GPUViews.end());
    for (const GPUView& view : this->GPUViews)
    {
      if (view.Window == window)
      {
        return view.Mapper;
      }
    }
    const bool ownInUse = std::any_of(this->GPUViews.begin(),
      this->GPUViews.end(),
      [this](const GPUView& view) { return view.Mapper == this->GPUMapper.Get(); });
    GPUView view;
    view.Window = window;
    view.Mapper = this->GPUMapper.Get();
    if (ownInUse)
    {
      view.Mapper = vtkSmartPointer<vtkToonGPUSilhouetteMapper>::New();
      view.Mapper->SetInputConnection(this->Segments->GetOutputPort());
    }
    this->GPUViews.push_back(view);
    return view.Mapper;
  }

  View& ViewFor(vtkRenderer* renderer)
  {
    // Renderers that were deleted: VTK released their graphics resources already.
    this->Views.erase(std::remove_if(this->Views.begin(),
                        this->Views.end(),
                        [this](const std::unique_ptr<View>& view)
                        {
                          if (view->Renderer)
                          {
                            return false;
                          }
                          if (this->Current == view.get())
                          {
                            this->Current = nullptr;
                          }
                          return true;
                        }),
      this->Views.end());
    for (auto& view : this->Views)
    {
      if (view->Renderer == renderer)
      {
        return *view;
      }
    }
    const bool ownInUse = std::any_of(this->Views.begin(),
      this->Views.end(),
      [this](const std::unique_ptr<View>& view)
      { return view->SilhouetteMapper == this->SilhouetteMapper.Get(); });
    this->Views.emplace_back(new View);
    View& view = *this->Views.back();
    view.Renderer = renderer;
    if (ownInUse)
    {
      view.SilhouetteMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
      view.EdgeMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
      ConfigureMappers(view.SilhouetteMapper, view.EdgeMapper);
    }
    else
    {
      view.SilhouetteMapper = this->SilhouetteMapper.Get();
      view.EdgeMapper = this->EdgeMapper.Get();
    }
    view.LinesProducer->SetOutput(view.Lines);
    view.Splitter->SetInputConnection(
      vtkToonSilhouetteLineSplitter::LinesPort, view.LinesProducer->GetOutputPort());
    view.SilhouetteMapper->SetInputConnection(
      view.Splitter->GetOutputPort(vtkToonSilhouetteLineSplitter::SilhouettePort));
    view.EdgeMapper->SetInputConnection(
      view.Splitter->GetOutputPort(vtkToonSilhouetteLineSplitter::OtherPort));
    return view;
  }
};

//------------------------------------------------------------------------------
vtkToonSilhouetteActor::vtkToonSilhouetteActor()
  : Internal(new Internals)
{
  Internals& internal = *this->Internal;
  internal.Extractor = vtkSmartPointer<vtkToonCPUSilhouetteExtractor>::New();
  ConfigureMappers(internal.SilhouetteMapper, internal.EdgeMapper);
  this->SetMapper(internal.SilhouetteMapper);
  internal.Pass->Mapper = internal.SilhouetteMapper;
  internal.Pass->InstallOn(this);
  internal.GPUMapper->SetInputConnection(internal.Segments->GetOutputPort());

  this->InitializeOutlineProperty();
  // Makes VTK apply the line mappers' coincident-topology offset (see the class notes).
  this->GetProperty()->SetRepresentationToSurface();
  this->GetProperty()->EdgeVisibilityOn();
}

//------------------------------------------------------------------------------
vtkToonSilhouetteActor::~vtkToonSilhouetteActor()
{
  this->Internal->Pass->RemoveFrom(this);
}

//------------------------------------------------------------------------------
vtkToonEdgeExtractor* vtkToonSilhouetteActor::GetEdgeExtractor()
{
  return this->Internal->Extractor;
}

//------------------------------------------------------------------------------
void vtkToonSilhouetteActor::SetEdgeExtractor(vtkToonEdgeExtractor* extractor)
{
  if (!extractor)
  {
    vtkErrorMacro("SetEdgeExtractor: a silhouette actor needs an extractor; nullptr refused.");
    return;
  }
  if (extractor != this->Internal->Extractor)
  {
    this->Internal->Extractor = extractor;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkToonSilhouetteActor::SetMinimumStrokeLength(double pixels)
{
  pixels = std::min(std::max(pixels, vtkToonStrokeFilter::MinimumStrokeLength),
    vtkToonStrokeFilter::MaximumStrokeLength);
  if (this->MinimumStrokeLength != pixels)
  {
    this->MinimumStrokeLength = pixels;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
const char* vtkToonSilhouetteActor::GetSilhouetteExtractorAsString(int extractor)
{
  switch (extractor)
  {
    case CPUExtractor:
      return "cpu";
    case GPUExtractor:
      return "gpu";
    default:
      return nullptr;
  }
}

//------------------------------------------------------------------------------
int vtkToonSilhouetteActor::GetSilhouetteExtractorFromString(const char* name)
{
  std::string lower(name ? name : "");
  for (char& c : lower)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  for (int extractor : { CPUExtractor, GPUExtractor })
  {
    if (lower == GetSilhouetteExtractorAsString(extractor))
    {
      return extractor;
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
vtkToonGPUSilhouetteMapper* vtkToonSilhouetteActor::GetGPUSilhouetteMapper()
{
  return this->Internal->GPUMapper;
}

//------------------------------------------------------------------------------
vtkPolyData* vtkToonSilhouetteActor::GetLines()
{
  Internals& internal = *this->Internal;
  return internal.Current ? internal.Current->Lines.Get() : internal.Empty.Get();
}

//------------------------------------------------------------------------------
vtkPolyData* vtkToonSilhouetteActor::GetSilhouetteLines()
{
  Internals& internal = *this->Internal;
  return internal.Current
    ? internal.Current->Splitter->GetOutput(vtkToonSilhouetteLineSplitter::SilhouettePort)
    : internal.Empty.Get();
}

//------------------------------------------------------------------------------
int vtkToonSilhouetteActor::GetShaderBuildCount() const
{
  int builds = this->Internal->Pass->GetShaderBuildCount();
  for (const auto& view : this->Internal->GPUViews)
  {
    builds += view.Mapper->GetShaderBuildCount();
  }
  return builds;
}

//------------------------------------------------------------------------------
void vtkToonSilhouetteActor::Render(vtkRenderer* renderer, vtkMapper* mapper)
{
  if (this->SilhouetteExtractor == GPUExtractor && mapper == this->GetMapper() &&
    this->Internal->CurrentGPUMapper)
  {
    // This window's buffers exist in its own context only. VTK's OSMesa window (9.1, without
    // scripts/patches/vtk-9.1-osmesa-push-context.patch) leaves another window's context
    // current after releasing that window's resources in the middle of this frame; drawing
    // these buffers there crashes inside Mesa.
    vtkRenderWindow* window = renderer->GetRenderWindow();
    if (window && !window->IsCurrent())
    {
      window->MakeCurrent();
    }
    this->Superclass::Render(renderer, this->Internal->CurrentGPUMapper);
    return;
  }
  Internals::View* view = this->Internal->Current;
  if (mapper != this->GetMapper() || !view || view->Renderer != renderer)
  {
    this->Superclass::Render(renderer, mapper);
    return;
  }
  // This renderer's own mappers, in place of the actor's. Drawing the silhouettes brought the
  // split up to date: the other lines are drawn only when there are some (a closed smooth
  // surface has none), which saves the empty draw's pipeline update and state changes.
  this->Superclass::Render(renderer, view->SilhouetteMapper);
  if (view->Splitter->GetOutput(vtkToonSilhouetteLineSplitter::OtherPort)->GetNumberOfCells() > 0)
  {
    this->Superclass::Render(renderer, view->EdgeMapper);
  }
}

//------------------------------------------------------------------------------
void vtkToonSilhouetteActor::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Superclass::ReleaseGraphicsResources(window);
  Internals& internal = *this->Internal;
  internal.EdgeMapper->ReleaseGraphicsResources(window);
  for (const auto& view : internal.GPUViews)
  {
    if (!view.Window || !window || view.Window == window)
    {
      view.Mapper->ReleaseGraphicsResources(window);
    }
  }
  // Only the views drawn in that window (or whose renderer is gone): removing one renderer
  // must not make the others upload and build everything again.
  for (auto& view : internal.Views)
  {
    vtkRenderer* renderer = view->Renderer;
    if (!renderer || !window || renderer->GetRenderWindow() == window)
    {
      view->SilhouetteMapper->ReleaseGraphicsResources(window);
      view->EdgeMapper->ReleaseGraphicsResources(window);
    }
  }
}

//------------------------------------------------------------------------------
bool vtkToonSilhouetteActor::PrepareDraw(vtkRenderer* renderer, vtkCamera* camera, double width)
{
  Internals& internal = *this->Internal;
  int size[2], origin[2];
  renderer->GetTiledSizeAndOrigin(&size[0], &size[1], &origin[0], &origin[1]);
  if (size[0] <= 0 || size[1] <= 0)
  {
    return false;
  }
  if (this->SilhouetteExtractor == GPUExtractor)
  {
    return this->PrepareGPUDraw(renderer, width, size);
  }
  internal.Pass->InstallOn(this); // does nothing when the keys hold it
  // The topology surface, brought up to date: part of what this view's lines depend on.
  vtkAlgorithmOutput* topology = this->GetTopologyPort();
  vtkAlgorithm* topologyProducer = topology->GetProducer();
  topologyProducer->Update(topology->GetIndex());
  vtkDataObject* surface = topologyProducer->GetOutputDataObject(topology->GetIndex());
  if (!surface)
  {
    return false;
  }
  vtkActor* shaded = this->GetShadedActor();
  vtkToonEdgeExtractor* extractor = internal.Extractor;
  extractor->SetInputConnection(topology);

  // Extract again for this renderer only when something its lines depend on changed since
  // its last extraction; other renderers' draws in between do not count.
  Internals::View& view = internal.ViewFor(renderer);
  const bool strokes = this->MinimumStrokeLength > 0.0;
  bool stale = !view.Extracted || view.Extractor != extractor ||
    view.SettingsTime != extractor->GetSettingsMTime() || view.Surface != surface ||
    view.SurfaceTime != surface->GetMTime() ||
    view.MinimumStrokeLength != this->MinimumStrokeLength;
  if (strokes)
  {
    stale = stale || view.Size[0] != size[0] || view.Size[1] != size[1];
  }
  if (extractor->GetSilhouettes() || strokes)
  {
    stale = stale || view.Camera != camera || view.CameraTime != camera->GetMTime() ||
      view.Shaded != shaded || !SameMatrix(shaded->GetMatrix(), view.Matrix);
  }
  if (stale)
  {
    extractor->SetCamera(camera);
    extractor->SetProp3D(shaded);
    extractor->Update();
    vtkPolyData* lines = extractor->GetOutput();
    if (strokes)
    {
      vtkToonStrokeFilter* filter = internal.Strokes;
      filter->SetInputData(lines);
      filter->SetCamera(camera);
      filter->SetProp3D(shaded);
      filter->SetViewportSize(size);
      filter->SetMinimumLength(this->MinimumStrokeLength);
      filter->Modified();
      filter->Update();
      lines = filter->GetOutput();
    }
    view.Lines->ShallowCopy(lines);
    view.Lines->Modified();
    view.Extracted = true;
    view.Extractor = extractor;
    view.SettingsTime = extractor->GetSettingsMTime();
    view.Surface = surface;
    view.SurfaceTime = surface->GetMTime();
    view.Camera = camera;
    view.CameraTime = camera->GetMTime();
    view.Shaded = shaded;
    view.Matrix->DeepCopy(shaded->GetMatrix());
    view.MinimumStrokeLength = this->MinimumStrokeLength;
    view.Size[0] = size[0];
    view.Size[1] = size[1];
  }
  view.Splitter->SetInputConnection(vtkToonSilhouetteLineSplitter::SurfacePort, topology);
  internal.Current = &view;
  internal.Pass->Mapper = view.SilhouetteMapper;
  internal.Pass->Width = static_cast<float>(width);
  internal.Pass->Viewport[0] = static_cast<float>(size[0]);
  internal.Pass->Viewport[1] = static_cast<float>(size[1]);

  SetLineDrawing(this->GetProperty(),
    this->CoincidentLineOffset,
    { view.SilhouetteMapper.Get(), view.EdgeMapper.Get() });
  return true;
}

//------------------------------------------------------------------------------
bool vtkToonSilhouetteActor::PrepareGPUDraw(vtkRenderer* renderer, double width, const int size[2])
{
  Internals& internal = *this->Internal;
  // Nothing here runs a pipeline or touches the edges: the mapper's own update finds the
  // segments current unless the topology surface changed.
  internal.Current = nullptr;
  // The GPU mapper makes its line shaders and sets their uniforms itself: the CPU kind's
  // pass would only set two of them again and have VTK copy the actor's pass list at every
  // draw. It goes back on for a CPU draw (PrepareDraw).
  internal.Pass->RemoveFrom(this);
  internal.Segments->SetInputConnection(this->GetTopologyPort());
  vtkToonEdgeExtractor* extractor = internal.Extractor;
  vtkToonGPUSilhouetteMapper* mapper = internal.GPUMapperFor(renderer->GetRenderWindow());
  internal.CurrentGPUMapper = mapper;
  mapper->SetEdgeKinds(
    extractor->GetSilhouettes(), extractor->GetCreases(), extractor->GetBorders());
  mapper->SetFeatureAngle(extractor->GetFeatureAngle());
  mapper->SetLineWidthAndViewport(static_cast<float>(width), size);
  SetLineDrawing(this->GetProperty(), this->CoincidentLineOffset, { mapper });
  return true;
}

//------------------------------------------------------------------------------
void vtkToonSilhouetteActor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "EdgeExtractor: " << this->Internal->Extractor->GetClassName() << "\n";
  os << indent
     << "SilhouetteExtractor: " << GetSilhouetteExtractorAsString(this->SilhouetteExtractor)
     << "\n";
  os << indent << "CoincidentLineOffset: " << this->CoincidentLineOffset << "\n";
  os << indent << "MinimumStrokeLength: " << this->MinimumStrokeLength << "\n";
  os << indent << "ShaderBuildCount: " << this->GetShaderBuildCount() << "\n";
}
