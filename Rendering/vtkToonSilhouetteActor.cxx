// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonSilhouetteActor.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkToonCPUSilhouetteStrategy.h"
#include "vtkToonEdgeExtractor.h"
#include "vtkToonGPUSilhouetteMapper.h"
#include "vtkToonGPUSilhouetteStrategy.h"
#include "vtkToonStrokeFilter.h"

#include <algorithm>
#include <cctype>
#include <initializer_list>
#include <string>

vtkStandardNewMacro(vtkToonSilhouetteActor);

struct vtkToonSilhouetteActor::Internals
{
  // The built-in strategies, attached for the actor's whole life; the CPU kind's first
  // silhouette mapper is the actor's own mapper.
  vtkNew<vtkToonCPUSilhouetteStrategy> CPU;
  vtkNew<vtkToonGPUSilhouetteStrategy> GPU;
  // The strategy that draws: one of the built-in ones, or one set from outside.
  vtkSmartPointer<vtkToonSilhouetteStrategy> Current;
  // What GetLines() and GetSilhouetteLines() give when the strategy keeps no lines.
  vtkNew<vtkPolyData> Empty;

  bool IsBuiltIn(vtkToonSilhouetteStrategy* strategy) const
  {
    return strategy == this->CPU.Get() || strategy == this->GPU.Get();
  }
};

//------------------------------------------------------------------------------
vtkToonSilhouetteActor::vtkToonSilhouetteActor()
  : Internal(new Internals)
{
  Internals& internal = *this->Internal;
  this->SetMapper(internal.CPU->GetSilhouetteMapper());
  internal.CPU->AttachTo(this);
  internal.Current = internal.CPU.Get();

  this->InitializeOutlineProperty();
  // Makes VTK apply the line mappers' coincident-topology offset (see the class notes).
  this->GetProperty()->SetRepresentationToSurface();
  this->GetProperty()->EdgeVisibilityOn();
}

//------------------------------------------------------------------------------
vtkToonSilhouetteActor::~vtkToonSilhouetteActor()
{
  this->Internal->Current->DetachFrom(this);
}

//------------------------------------------------------------------------------
vtkToonEdgeExtractor* vtkToonSilhouetteActor::GetEdgeExtractor()
{
  return this->Internal->CPU->GetEdgeExtractor();
}

//------------------------------------------------------------------------------
void vtkToonSilhouetteActor::SetEdgeExtractor(vtkToonEdgeExtractor* extractor)
{
  if (!extractor)
  {
    vtkErrorMacro("SetEdgeExtractor: a silhouette actor needs an extractor; nullptr refused.");
    return;
  }
  if (extractor != this->GetEdgeExtractor())
  {
    this->Internal->CPU->SetEdgeExtractor(extractor);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkToonSilhouetteActor::SetSilhouetteExtractor(int extractor)
{
  extractor = std::min(std::max(extractor, static_cast<int>(CPUExtractor)),
    static_cast<int>(GPUExtractor));
  Internals& internal = *this->Internal;
  vtkToonSilhouetteStrategy* strategy = extractor == GPUExtractor
    ? static_cast<vtkToonSilhouetteStrategy*>(internal.GPU.Get())
    : static_cast<vtkToonSilhouetteStrategy*>(internal.CPU.Get());
  if (this->SilhouetteExtractor != extractor || internal.Current != strategy)
  {
    this->SilhouetteExtractor = extractor;
    this->SetSilhouetteStrategy(strategy);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkToonSilhouetteActor::SetSilhouetteStrategy(vtkToonSilhouetteStrategy* strategy)
{
  if (!strategy)
  {
    vtkErrorMacro("SetSilhouetteStrategy: a silhouette actor needs a strategy; nullptr refused.");
    return;
  }
  Internals& internal = *this->Internal;
  if (strategy == internal.Current)
  {
    return;
  }
  // A strategy is attached while it is current: the CPU kind's line shader pass then leaves
  // the actor's keys while another kind draws (VTK copies an actor's pass list at every
  // draw).
  internal.Current->DetachFrom(this);
  strategy->AttachTo(this);
  internal.Current = strategy;
  this->Modified();
}

//------------------------------------------------------------------------------
vtkToonSilhouetteStrategy* vtkToonSilhouetteActor::GetSilhouetteStrategy()
{
  return this->Internal->Current;
}

//------------------------------------------------------------------------------
void vtkToonSilhouetteActor::RenderMapper(vtkRenderer* renderer, vtkMapper* mapper)
{
  this->Superclass::Render(renderer, mapper);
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
  return this->Internal->GPU->GetMapper();
}

//------------------------------------------------------------------------------
vtkPolyData* vtkToonSilhouetteActor::GetLines()
{
  vtkPolyData* lines = this->Internal->Current->GetLines();
  return lines ? lines : this->Internal->Empty.Get();
}

//------------------------------------------------------------------------------
vtkPolyData* vtkToonSilhouetteActor::GetSilhouetteLines()
{
  vtkPolyData* lines = this->Internal->Current->GetSilhouetteLines();
  return lines ? lines : this->Internal->Empty.Get();
}

//------------------------------------------------------------------------------
int vtkToonSilhouetteActor::GetShaderBuildCount() const
{
  const Internals& internal = *this->Internal;
  int builds = internal.CPU->GetShaderBuildCount() + internal.GPU->GetShaderBuildCount();
  if (!internal.IsBuiltIn(internal.Current))
  {
    builds += internal.Current->GetShaderBuildCount();
  }
  return builds;
}

//------------------------------------------------------------------------------
void vtkToonSilhouetteActor::Render(vtkRenderer* renderer, vtkMapper* mapper)
{
  if (mapper != this->GetMapper())
  {
    this->Superclass::Render(renderer, mapper);
    return;
  }
  this->Internal->Current->Render(this, renderer);
}

//------------------------------------------------------------------------------
void vtkToonSilhouetteActor::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Superclass::ReleaseGraphicsResources(window);
  Internals& internal = *this->Internal;
  internal.CPU->ReleaseGraphicsResources(window);
  internal.GPU->ReleaseGraphicsResources(window);
  if (!internal.IsBuiltIn(internal.Current))
  {
    internal.Current->ReleaseGraphicsResources(window);
  }
}

//------------------------------------------------------------------------------
bool vtkToonSilhouetteActor::PrepareDraw(vtkRenderer* renderer, vtkCamera* camera, double width)
{
  int size[2], origin[2];
  renderer->GetTiledSizeAndOrigin(&size[0], &size[1], &origin[0], &origin[1]);
  if (size[0] <= 0 || size[1] <= 0)
  {
    return false;
  }
  return this->Internal->Current->Prepare(
    this, renderer, camera, this->GetTopologyPort(), width, size);
}

//------------------------------------------------------------------------------
void vtkToonSilhouetteActor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "EdgeExtractor: " << this->GetEdgeExtractor()->GetClassName() << "\n";
  os << indent << "SilhouetteStrategy: " << this->Internal->Current->GetClassName() << "\n";
  os << indent
     << "SilhouetteExtractor: " << GetSilhouetteExtractorAsString(this->SilhouetteExtractor)
     << "\n";
  os << indent << "CoincidentLineOffset: " << this->CoincidentLineOffset << "\n";
  os << indent << "MinimumStrokeLength: " << this->MinimumStrokeLength << "\n";
  os << indent << "ShaderBuildCount: " << this->GetShaderBuildCount() << "\n";
}
