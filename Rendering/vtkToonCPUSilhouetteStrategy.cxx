// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonCPUSilhouetteStrategy.h"

#include "vtkAlgorithm.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCamera.h"
#include "vtkDataObject.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkToonCPUSilhouetteExtractor.h"
#include "vtkToonSilhouetteActor.h"
#include "vtkToonSilhouetteLineSplitter.h"
#include "vtkToonSilhouettePass.h"
#include "vtkToonStrokeFilter.h"
#include "vtkWeakPointer.h"
#include "vtkWindow.h"

#include <algorithm>
#include <initializer_list>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkToonCPUSilhouetteStrategy);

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
    // Their input is data the strategy fills and marks modified itself (the view's split), so
    // a draw skips the pipeline update of it.
    mapper->StaticOn();
    // The silhouette shift reads the other end, the point beyond and the outward vector in
    // model coordinates, as the points are: VTK's shift and scale of the points alone (for
    // lines under about 0.03 or over about 30 units across) would put them in two frames.
    // It also saves a range computation of the points at every upload, which is every camera
    // change. The GPU kind's mapper does the same.
    if (auto* openGL = vtkOpenGLPolyDataMapper::SafeDownCast(mapper))
    {
      openGL->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
    }
  }
}

bool SameMatrix(vtkMatrix4x4* a, vtkMatrix4x4* b)
{
  return std::equal(a->GetData(), a->GetData() + 16, b->GetData());
}
}

struct vtkToonCPUSilhouetteStrategy::Internals
{
  // The view-dependent chain of one renderer: its extraction (a shallow copy of the
  // extractor's output, taken when it ran for this renderer), its split and its two
  // mappers with their buffers, and what the extraction was made from. Another renderer
  // drawing in between touches none of it, so a renderer whose camera did not move runs
  // nothing again. The split runs with the extraction, outside the pipeline (Split()): its
  // outputs are the mappers' input data, so a draw's pipeline update is the trivial one a
  // plain actor's mapper makes (a pipeline update of the splitter and of its two inputs cost
  // more than the split of a small actor's lines).
  struct View
  {
    vtkWeakPointer<vtkRenderer> Renderer;
    vtkNew<vtkPolyData> Lines;
    vtkNew<vtkToonSilhouetteLineSplitter> Splitter;
    vtkNew<vtkPolyData> Silhouettes;
    vtkNew<vtkPolyData> Others;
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
  // The default extractor's lines for the view being extracted (Extract()).
  vtkNew<vtkPolyData> Extraction;
  // The actor's own mapper and its partner, used by the first renderer's view.
  vtkNew<vtkPolyDataMapper> SilhouetteMapper;
  vtkNew<vtkPolyDataMapper> EdgeMapper;
  vtkNew<vtkToonSilhouettePass> Pass;
  // Drops the short strokes of the extractor's lines (MinimumStrokeLength above 0).
  vtkNew<vtkToonStrokeFilter> Strokes;
  std::vector<std::unique_ptr<View>> Views;
  // The view of the last draw, for GetLines() and Render().
  View* Current = nullptr;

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
                          if (view->SilhouetteMapper != this->SilhouetteMapper.Get())
                          {
                            this->Pass->LineMappers.erase(view->SilhouetteMapper);
                            this->Pass->LineMappers.erase(view->EdgeMapper);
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
      this->Pass->LineMappers.insert(view.SilhouetteMapper);
      this->Pass->LineMappers.insert(view.EdgeMapper);
    }
    else
    {
      view.SilhouetteMapper = this->SilhouetteMapper.Get();
      view.EdgeMapper = this->EdgeMapper.Get();
    }
    view.SilhouetteMapper->SetInputData(view.Silhouettes);
    view.EdgeMapper->SetInputData(view.Others);
    return view;
  }
};

//------------------------------------------------------------------------------
vtkToonCPUSilhouetteStrategy::vtkToonCPUSilhouetteStrategy()
  : Internal(new Internals)
{
  Internals& internal = *this->Internal;
  internal.Extractor = vtkSmartPointer<vtkToonCPUSilhouetteExtractor>::New();
  ConfigureMappers(internal.SilhouetteMapper, internal.EdgeMapper);
  internal.Pass->Mapper = internal.SilhouetteMapper;
  internal.Pass->LineMappers = { internal.SilhouetteMapper.Get(), internal.EdgeMapper.Get() };
}

//------------------------------------------------------------------------------
vtkToonCPUSilhouetteStrategy::~vtkToonCPUSilhouetteStrategy() = default;

//------------------------------------------------------------------------------
vtkToonEdgeExtractor* vtkToonCPUSilhouetteStrategy::GetEdgeExtractor()
{
  return this->Internal->Extractor;
}

//------------------------------------------------------------------------------
void vtkToonCPUSilhouetteStrategy::SetEdgeExtractor(vtkToonEdgeExtractor* extractor)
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
vtkPolyDataMapper* vtkToonCPUSilhouetteStrategy::GetSilhouetteMapper()
{
  return this->Internal->SilhouetteMapper;
}

//------------------------------------------------------------------------------
void vtkToonCPUSilhouetteStrategy::AttachTo(vtkToonSilhouetteActor* actor)
{
  this->Internal->Pass->InstallOn(actor);
}

//------------------------------------------------------------------------------
void vtkToonCPUSilhouetteStrategy::DetachFrom(vtkToonSilhouetteActor* actor)
{
  this->Internal->Pass->RemoveFrom(actor);
}

//------------------------------------------------------------------------------
int vtkToonCPUSilhouetteStrategy::GetShaderBuildCount()
{
  return this->Internal->Pass->GetShaderBuildCount();
}

//------------------------------------------------------------------------------
vtkPolyData* vtkToonCPUSilhouetteStrategy::GetLines()
{
  Internals& internal = *this->Internal;
  return internal.Current ? internal.Current->Lines.Get() : nullptr;
}

//------------------------------------------------------------------------------
vtkPolyData* vtkToonCPUSilhouetteStrategy::GetSilhouetteLines()
{
  Internals& internal = *this->Internal;
  return internal.Current ? internal.Current->Silhouettes.Get() : nullptr;
}

//------------------------------------------------------------------------------
void vtkToonCPUSilhouetteStrategy::Render(vtkToonSilhouetteActor* actor, vtkRenderer* renderer)
{
  Internals::View* view = this->Internal->Current;
  if (!view || view->Renderer != renderer)
  {
    actor->RenderMapper(renderer, this->Internal->SilhouetteMapper);
    return;
  }
  // This renderer's own mappers, their lines split in Prepare(): the other lines are drawn
  // only when there are some (a closed smooth surface has none), which saves the empty
  // draw's pipeline update and state changes.
  actor->RenderMapper(renderer, view->SilhouetteMapper);
  if (view->Others->GetNumberOfCells() > 0)
  {
    actor->RenderMapper(renderer, view->EdgeMapper);
  }
}

//------------------------------------------------------------------------------
void vtkToonCPUSilhouetteStrategy::ReleaseGraphicsResources(vtkWindow* window)
{
  Internals& internal = *this->Internal;
  internal.SilhouetteMapper->ReleaseGraphicsResources(window);
  internal.EdgeMapper->ReleaseGraphicsResources(window);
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
bool vtkToonCPUSilhouetteStrategy::Prepare(vtkToonSilhouetteActor* actor,
  vtkRenderer* renderer,
  vtkCamera* camera,
  vtkAlgorithmOutput* topology,
  double width,
  const int size[2])
{
  Internals& internal = *this->Internal;
  // The topology surface, brought up to date: part of what this view's lines depend on.
  vtkAlgorithm* topologyProducer = topology->GetProducer();
  topologyProducer->Update(topology->GetIndex());
  vtkDataObject* surface = topologyProducer->GetOutputDataObject(topology->GetIndex());
  if (!surface)
  {
    return false;
  }
  vtkActor* shaded = actor->GetShadedActor();
  vtkToonEdgeExtractor* extractor = internal.Extractor;
  extractor->SetInputConnection(topology);

  // Extract again for this renderer only when something its lines depend on changed since
  // its last extraction; other renderers' draws in between do not count.
  Internals::View& view = internal.ViewFor(renderer);
  const double strokeLength = actor->GetMinimumStrokeLength();
  const bool strokes = strokeLength > 0.0;
  bool stale = !view.Extracted || view.Extractor != extractor ||
    view.SettingsTime != extractor->GetSettingsMTime() || view.Surface != surface ||
    view.SurfaceTime != surface->GetMTime() || view.MinimumStrokeLength != strokeLength;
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
    // The default extractor runs without the pipeline, on the surface brought up to date
    // above; any other through its update.
    vtkPolyData* lines = internal.Extraction;
    auto* direct = vtkToonCPUSilhouetteExtractor::SafeDownCast(extractor);
    if (!direct || !direct->Extract(vtkPolyData::SafeDownCast(surface), lines))
    {
      extractor->Update();
      lines = extractor->GetOutput();
    }
    if (strokes)
    {
      vtkToonStrokeFilter* filter = internal.Strokes;
      filter->SetInputData(lines);
      filter->SetCamera(camera);
      filter->SetProp3D(shaded);
      filter->SetViewportSize(size[0], size[1]);
      filter->SetMinimumLength(strokeLength);
      filter->Modified();
      filter->Update();
      lines = filter->GetOutput();
    }
    view.Lines->ShallowCopy(lines);
    view.Lines->Modified();
    view.Splitter->Split(
      view.Lines, vtkPolyData::SafeDownCast(surface), view.Silhouettes, view.Others);
    view.Extracted = true;
    view.Extractor = extractor;
    view.SettingsTime = extractor->GetSettingsMTime();
    view.Surface = surface;
    view.SurfaceTime = surface->GetMTime();
    view.Camera = camera;
    view.CameraTime = camera->GetMTime();
    view.Shaded = shaded;
    view.Matrix->DeepCopy(shaded->GetMatrix());
    view.MinimumStrokeLength = strokeLength;
    view.Size[0] = size[0];
    view.Size[1] = size[1];
  }
  internal.Current = &view;
  internal.Pass->Mapper = view.SilhouetteMapper;
  internal.Pass->Width = static_cast<float>(width);
  internal.Pass->Viewport[0] = static_cast<float>(size[0]);
  internal.Pass->Viewport[1] = static_cast<float>(size[1]);

  for (vtkPolyDataMapper* mapper : { view.SilhouetteMapper.Get(), view.EdgeMapper.Get() })
  {
    SetLineDrawing(actor->GetProperty(), actor->GetCoincidentLineOffset(), mapper);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkToonCPUSilhouetteStrategy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "EdgeExtractor: " << this->Internal->Extractor->GetClassName() << "\n";
  os << indent << "Renderers: " << this->Internal->Views.size() << "\n";
}
