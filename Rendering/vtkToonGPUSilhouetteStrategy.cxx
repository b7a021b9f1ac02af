// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonGPUSilhouetteStrategy.h"

#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkToonEdgeExtractor.h"
#include "vtkToonEdgeSegmentFilter.h"
#include "vtkToonGPUSilhouetteMapper.h"
#include "vtkToonSilhouetteActor.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkToonGPUSilhouetteStrategy);

struct vtkToonGPUSilhouetteStrategy::Internals
{
  // Every edge of the topology surface once, chosen in the vertex shader, one mapper (with
  // its buffers) for every renderer of a window: the first window's is the strategy's own,
  // other windows (other OpenGL contexts) get one each.
  vtkNew<vtkToonEdgeSegmentFilter> Segments;
  vtkNew<vtkToonGPUSilhouetteMapper> Mapper;
  struct WindowView
  {
    vtkWeakPointer<vtkRenderWindow> Window;
    vtkSmartPointer<vtkToonGPUSilhouetteMapper> Mapper;
  };
  std::vector<WindowView> Windows;
  // The mapper of the last Prepare(), for Render().
  vtkToonGPUSilhouetteMapper* Current = nullptr;

  vtkToonGPUSilhouetteMapper* MapperFor(vtkRenderWindow* window)
  {
    // Windows that were deleted: VTK released their graphics resources already.
    this->Windows.erase(std::remove_if(this->Windows.begin(),
                          this->Windows.end(),
                          [](const WindowView& view) { return !view.Window; }),
      this->Windows.end());
    for (const WindowView& view : this->Windows)
    {
      if (view.Window == window)
      {
        return view.Mapper;
      }
    }
    const bool ownInUse = std::any_of(this->Windows.begin(),
      this->Windows.end(),
      [this](const WindowView& view) { return view.Mapper == this->Mapper.Get(); });
    WindowView view;
    view.Window = window;
    view.Mapper = this->Mapper.Get();
    if (ownInUse)
    {
      view.Mapper = vtkSmartPointer<vtkToonGPUSilhouetteMapper>::New();
      view.Mapper->SetInputConnection(this->Segments->GetOutputPort());
    }
    this->Windows.push_back(view);
    return view.Mapper;
  }
};

//------------------------------------------------------------------------------
vtkToonGPUSilhouetteStrategy::vtkToonGPUSilhouetteStrategy()
  : Internal(new Internals)
{
  this->Internal->Mapper->SetInputConnection(this->Internal->Segments->GetOutputPort());
}

//------------------------------------------------------------------------------
vtkToonGPUSilhouetteStrategy::~vtkToonGPUSilhouetteStrategy() = default;

//------------------------------------------------------------------------------
vtkToonGPUSilhouetteMapper* vtkToonGPUSilhouetteStrategy::GetMapper()
{
  return this->Internal->Mapper;
}

//------------------------------------------------------------------------------
int vtkToonGPUSilhouetteStrategy::GetShaderBuildCount()
{
  int builds = 0;
  for (const auto& view : this->Internal->Windows)
  {
    builds += view.Mapper->GetShaderBuildCount();
  }
  return builds;
}

//------------------------------------------------------------------------------
bool vtkToonGPUSilhouetteStrategy::Prepare(vtkToonSilhouetteActor* actor,
  vtkRenderer* renderer,
  vtkCamera*,
  vtkAlgorithmOutput* topology,
  double width,
  const int size[2])
{
  Internals& internal = *this->Internal;
  // Nothing here runs a pipeline or touches the edges: the mapper's own update finds the
  // segments current unless the topology surface changed.
  internal.Segments->SetInputConnection(topology);
  vtkToonEdgeExtractor* extractor = actor->GetEdgeExtractor();
  vtkToonGPUSilhouetteMapper* mapper = internal.MapperFor(renderer->GetRenderWindow());
  internal.Current = mapper;
  mapper->SetEdgeKinds(
    extractor->GetSilhouettes(), extractor->GetCreases(), extractor->GetBorders());
  mapper->SetFeatureAngle(extractor->GetFeatureAngle());
  mapper->SetLineWidthAndViewport(static_cast<float>(width), size);
  SetLineDrawing(actor->GetProperty(), actor->GetCoincidentLineOffset(), mapper);
  return true;
}

//------------------------------------------------------------------------------
void vtkToonGPUSilhouetteStrategy::Render(vtkToonSilhouetteActor* actor, vtkRenderer* renderer)
{
  if (!this->Internal->Current)
  {
    return;
  }
  // This window's buffers exist in its own context only. VTK's OSMesa window (9.1, without
  // scripts/patches/vtk-9.1-osmesa-push-context.patch) leaves another window's context
  // current after releasing that window's resources in the middle of this frame; drawing
  // these buffers there crashes inside Mesa.
  vtkRenderWindow* window = renderer->GetRenderWindow();
  if (window && !window->IsCurrent())
  {
    window->MakeCurrent();
  }
  actor->RenderMapper(renderer, this->Internal->Current);
}

//------------------------------------------------------------------------------
void vtkToonGPUSilhouetteStrategy::ReleaseGraphicsResources(vtkWindow* window)
{
  for (const auto& view : this->Internal->Windows)
  {
    if (!view.Window || !window || view.Window == window)
    {
      view.Mapper->ReleaseGraphicsResources(window);
    }
  }
}

//------------------------------------------------------------------------------
void vtkToonGPUSilhouetteStrategy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Windows: " << this->Internal->Windows.size() << "\n";
}
