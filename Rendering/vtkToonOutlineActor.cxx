// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonOutlineActor.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCamera.h"
#include "vtkDataArraySelection.h"
#include "vtkMapper.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPassSelectedArrays.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCleanPolyData.h"
#include "vtkToonRemoveDuplicateFaces.h"
#include "vtkTriangleFilter.h"
#include "vtkTrivialProducer.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
// The default width mapping: K / d pixels, clamped to [DefaultMinimumWidth,
// DefaultMaximumWidth].
constexpr double DefaultWidthK = 12.0;
constexpr double DefaultMinimumWidth = 1.0;
constexpr double DefaultMaximumWidth = 4.0;

bool SameMatrix(vtkMatrix4x4* a, vtkMatrix4x4* b)
{
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      if (a->GetElement(i, j) != b->GetElement(i, j))
      {
        return false;
      }
    }
  }
  return true;
}
}

struct vtkToonOutlineActor::Internals
{
  struct DrawRecord
  {
    vtkWeakPointer<vtkRenderer> Renderer;
    double Distance = -1.0;
    double Width = -1.0;
  };

  vtkWeakPointer<vtkActor> Shaded;
  vtkSmartPointer<vtkToonDistanceMapping> Mapping;
  vtkSmartPointer<vtkToonDistanceReference> Reference;
  // The shaded actor's matrix, this actor's user matrix.
  vtkNew<vtkMatrix4x4> Followed;

  // Topology stages: drop arrays, triangulate, merge coincident points (skipped for a
  // topology input, which is merged already), remove coincident copies of a face.
  vtkNew<vtkPassSelectedArrays> DropArrays;
  vtkNew<vtkTriangleFilter> Triangulate;
  vtkNew<vtkStaticCleanPolyData> Merge;
  vtkNew<vtkToonRemoveDuplicateFaces> Unique;
  vtkSmartPointer<vtkAlgorithmOutput> TopologyInput;
  vtkSmartPointer<vtkTrivialProducer> TopologyProducer;
  bool WarnedNotPolyData = false;

  std::vector<DrawRecord> Draws;
  vtkWeakPointer<vtkRenderer> LastRenderer;

  const DrawRecord* Find(vtkRenderer* renderer) const
  {
    if (!renderer)
    {
      renderer = this->LastRenderer;
    }
    for (const auto& draw : this->Draws)
    {
      if (renderer && draw.Renderer == renderer)
      {
        return &draw;
      }
    }
    return nullptr;
  }

  void Record(vtkRenderer* renderer, double distance, double width)
  {
    this->Draws.erase(std::remove_if(this->Draws.begin(),
                        this->Draws.end(),
                        [](const DrawRecord& draw) { return !draw.Renderer; }),
      this->Draws.end());
    this->LastRenderer = renderer;
    for (auto& draw : this->Draws)
    {
      if (draw.Renderer == renderer)
      {
        draw.Distance = distance;
        draw.Width = width;
        return;
      }
    }
    DrawRecord draw;
    draw.Renderer = renderer;
    draw.Distance = distance;
    draw.Width = width;
    this->Draws.push_back(draw);
  }
};

//------------------------------------------------------------------------------
vtkToonOutlineActor::vtkToonOutlineActor()
  : Internal(new Internals)
{
  Internals& internal = *this->Internal;
  internal.Mapping = vtkSmartPointer<vtkToonDistanceMapping>::New();
  internal.Mapping->SetModeToInverseDistance();
  internal.Mapping->SetK(DefaultWidthK);
  internal.Mapping->SetRange(DefaultMinimumWidth, DefaultMaximumWidth);
  internal.Reference = vtkSmartPointer<vtkToonDistanceReference>::New();

  for (int association = 0; association < vtkDataObject::NUMBER_OF_ASSOCIATIONS; ++association)
  {
    if (vtkDataArraySelection* selection = internal.DropArrays->GetArraySelection(association))
    {
      selection->SetUnknownArraySetting(0);
      selection->RemoveAllArrays();
    }
  }
  internal.Triangulate->SetInputConnection(internal.DropArrays->GetOutputPort());
  internal.Triangulate->PassVertsOff();
  internal.Triangulate->PassLinesOff();
  internal.Merge->SetInputConnection(internal.Triangulate->GetOutputPort());
  internal.Merge->ToleranceIsAbsoluteOff();
  internal.Merge->SetTolerance(0.0);
  internal.Merge->ConvertLinesToPointsOff();
  internal.Merge->ConvertPolysToLinesOff();
  internal.Merge->ConvertStripsToPolysOff();

  this->SetUserMatrix(internal.Followed);
  this->PickableOff();
}

//------------------------------------------------------------------------------
vtkToonOutlineActor::~vtkToonOutlineActor() = default;

//------------------------------------------------------------------------------
void vtkToonOutlineActor::InitializeOutlineProperty()
{
  vtkProperty* property = this->GetProperty();
  property->LightingOff();
  property->SetAmbient(1.0);
  property->SetDiffuse(0.0);
  property->SetSpecular(0.0);
  property->SetColor(0.0, 0.0, 0.0);
}

//------------------------------------------------------------------------------
void vtkToonOutlineActor::SetShadedActor(vtkActor* actor)
{
  if (this->Internal->Shaded != actor)
  {
    this->Internal->Shaded = actor;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkActor* vtkToonOutlineActor::GetShadedActor()
{
  return this->Internal->Shaded;
}

//------------------------------------------------------------------------------
void vtkToonOutlineActor::SetTopologyInputConnection(vtkAlgorithmOutput* port)
{
  Internals& internal = *this->Internal;
  if (internal.TopologyInput != port)
  {
    internal.TopologyInput = port;
    internal.TopologyProducer = nullptr;
    internal.WarnedNotPolyData = false;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkToonOutlineActor::SetTopologyInputData(vtkPolyData* surface)
{
  Internals& internal = *this->Internal;
  if (!surface)
  {
    this->SetTopologyInputConnection(nullptr);
    return;
  }
  if (internal.TopologyProducer && internal.TopologyProducer->GetOutputDataObject(0) == surface)
  {
    return;
  }
  auto producer = vtkSmartPointer<vtkTrivialProducer>::New();
  producer->SetOutput(surface);
  this->SetTopologyInputConnection(producer->GetOutputPort());
  internal.TopologyProducer = producer;
}

//------------------------------------------------------------------------------
vtkAlgorithmOutput* vtkToonOutlineActor::GetTopologyPort()
{
  Internals& internal = *this->Internal;
  vtkAlgorithmOutput* merged = internal.TopologyInput ? internal.Triangulate->GetOutputPort()
                                                      : internal.Merge->GetOutputPort();
  if (internal.Unique->GetNumberOfInputConnections(0) == 0 ||
    internal.Unique->GetInputConnection(0, 0) != merged)
  {
    internal.Unique->SetInputConnection(merged);
  }
  return internal.Unique->GetOutputPort();
}

//------------------------------------------------------------------------------
bool vtkToonOutlineActor::Synchronize()
{
  Internals& internal = *this->Internal;
  vtkActor* shaded = internal.Shaded;
  if (!shaded)
  {
    return false;
  }
  vtkAlgorithmOutput* source = internal.TopologyInput;
  if (!source)
  {
    vtkMapper* mapper = shaded->GetMapper();
    if (!mapper || mapper->GetNumberOfInputConnections(0) < 1)
    {
      return false;
    }
    source = mapper->GetInputConnection(0, 0);
  }
  if (!source || !source->GetProducer())
  {
    return false;
  }
  vtkDataObject* data = source->GetProducer()->GetOutputDataObject(source->GetIndex());
  if (!vtkPolyData::SafeDownCast(data))
  {
    if (!internal.WarnedNotPolyData)
    {
      vtkWarningMacro("The outline's input is a "
        << (data ? data->GetClassName() : "null data object")
        << ", not a vtkPolyData; nothing is drawn. Give it a topology surface "
           "(SetTopologyInputConnection, e.g. vtkToonSurfaceFilter's port 1).");
      internal.WarnedNotPolyData = true;
    }
    return false;
  }
  internal.WarnedNotPolyData = false;
  internal.DropArrays->SetInputConnection(source);

  vtkMatrix4x4* matrix = shaded->GetMatrix();
  if (!SameMatrix(matrix, internal.Followed))
  {
    internal.Followed->DeepCopy(matrix);
  }
  return true;
}

//------------------------------------------------------------------------------
vtkPolyData* vtkToonOutlineActor::GetTopologySurface()
{
  if (!this->Synchronize())
  {
    return nullptr;
  }
  vtkAlgorithm* producer = this->GetTopologyPort()->GetProducer();
  producer->Update();
  return vtkPolyData::SafeDownCast(producer->GetOutputDataObject(0));
}

//------------------------------------------------------------------------------
vtkToonDistanceMapping* vtkToonOutlineActor::GetWidthMapping()
{
  return this->Internal->Mapping;
}

//------------------------------------------------------------------------------
void vtkToonOutlineActor::SetWidthMapping(vtkToonDistanceMapping* mapping)
{
  if (!mapping)
  {
    vtkErrorMacro("SetWidthMapping: an outline needs a mapping; nullptr refused.");
    return;
  }
  if (mapping != this->Internal->Mapping)
  {
    this->Internal->Mapping = mapping;
    this->Modified();
  }
}

namespace
{
double ClampWidth(vtkObject* self, const char* what, double width)
{
  constexpr double lo = vtkToonOutlineActor::LowestWidth;
  constexpr double hi = vtkToonOutlineActor::HighestWidth;
  if (!(width >= lo && width <= hi))
  {
    const double clamped = std::isnan(width) ? lo : std::min(hi, std::max(lo, width));
    vtkWarningWithObjectMacro(self,
      << what << " " << width << " is outside [" << lo << ", " << hi << "] pixels; clamped to "
      << clamped << ".");
    return clamped;
  }
  return width;
}
}

//------------------------------------------------------------------------------
vtkToonDistanceReference* vtkToonOutlineActor::GetDistanceReference()
{
  return this->Internal->Reference;
}

//------------------------------------------------------------------------------
void vtkToonOutlineActor::SetDistanceReference(vtkToonDistanceReference* reference)
{
  if (!reference)
  {
    vtkErrorMacro("SetDistanceReference: an outline needs a reference; nullptr refused.");
    return;
  }
  if (reference != this->Internal->Reference)
  {
    this->Internal->Reference = reference;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkToonOutlineActor::SetMinimumWidth(double width)
{
  this->Internal->Mapping->SetMinimum(ClampWidth(this, "MinimumWidth", width));
}

//------------------------------------------------------------------------------
void vtkToonOutlineActor::SetMaximumWidth(double width)
{
  this->Internal->Mapping->SetMaximum(ClampWidth(this, "MaximumWidth", width));
}

//------------------------------------------------------------------------------
void vtkToonOutlineActor::SetOutlineColor(double r, double g, double b)
{
  this->GetProperty()->SetColor(r, g, b);
}

//------------------------------------------------------------------------------
void vtkToonOutlineActor::GetOutlineColor(double rgb[3])
{
  this->GetProperty()->GetAmbientColor(rgb);
}

//------------------------------------------------------------------------------
double vtkToonOutlineActor::ComputeWidth(double distance) const
{
  const double width = this->Internal->Mapping->Evaluate(distance);
  if (!std::isfinite(width))
  {
    return LowestWidth;
  }
  return std::min<double>(HighestWidth, std::max<double>(LowestWidth, width));
}

//------------------------------------------------------------------------------
double vtkToonOutlineActor::GetLastWidth(vtkRenderer* renderer) const
{
  const Internals::DrawRecord* draw = this->Internal->Find(renderer);
  return draw ? draw->Width : -1.0;
}

//------------------------------------------------------------------------------
double vtkToonOutlineActor::GetLastDistance(vtkRenderer* renderer) const
{
  const Internals::DrawRecord* draw = this->Internal->Find(renderer);
  return draw ? draw->Distance : -1.0;
}

//------------------------------------------------------------------------------
bool vtkToonOutlineActor::BeginDraw(vtkViewport* viewport)
{
  vtkRenderer* renderer = vtkRenderer::SafeDownCast(viewport);
  vtkActor* shaded = this->Internal->Shaded;
  // IsActiveCameraCreated: asking for the active camera would create one.
  if (!renderer || !shaded || !shaded->GetVisibility() || !renderer->IsActiveCameraCreated() ||
    !this->Synchronize())
  {
    return false;
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  const double distance = this->Internal->Reference->ComputeDistance(shaded, camera);
  const double width = this->ComputeWidth(distance);
  this->Internal->Record(renderer, std::isfinite(distance) ? distance : -1.0, width);
  return this->PrepareDraw(renderer, camera, width);
}

//------------------------------------------------------------------------------
int vtkToonOutlineActor::RenderOpaqueGeometry(vtkViewport* viewport)
{
  // vtkActor draws in this pass only when the outline is opaque.
  if (!this->GetIsOpaque() || !this->BeginDraw(viewport))
  {
    return 0;
  }
  return this->Superclass::RenderOpaqueGeometry(viewport);
}

//------------------------------------------------------------------------------
int vtkToonOutlineActor::RenderTranslucentPolygonalGeometry(vtkViewport* viewport)
{
  if (this->GetIsOpaque() || !this->BeginDraw(viewport))
  {
    return 0;
  }
  return this->Superclass::RenderTranslucentPolygonalGeometry(viewport);
}

//------------------------------------------------------------------------------
double* vtkToonOutlineActor::GetBounds()
{
  vtkMath::UninitializeBounds(this->Bounds);
  vtkActor* shaded = this->Internal->Shaded;
  if (!shaded || !shaded->GetVisibility())
  {
    return this->Bounds;
  }
  vtkPolyData* surface = this->GetTopologySurface();
  if (!surface || surface->GetNumberOfPoints() == 0)
  {
    return this->Bounds;
  }
  double local[6];
  surface->GetBounds(local);
  if (!vtkMath::AreBoundsInitialized(local))
  {
    return this->Bounds;
  }
  vtkMatrix4x4* matrix = this->GetMatrix();
  double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  double hi[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (int corner = 0; corner < 8; ++corner)
  {
    const double in[4] = {
      local[corner & 1 ? 1 : 0], local[corner & 2 ? 3 : 2], local[corner & 4 ? 5 : 4], 1.0
    };
    double out[4];
    matrix->MultiplyPoint(in, out);
    const double w = out[3] != 0.0 ? out[3] : 1.0;
    for (int i = 0; i < 3; ++i)
    {
      lo[i] = std::min(lo[i], out[i] / w);
      hi[i] = std::max(hi[i], out[i] / w);
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    this->Bounds[2 * i] = lo[i];
    this->Bounds[2 * i + 1] = hi[i];
  }
  return this->Bounds;
}

//------------------------------------------------------------------------------
void vtkToonOutlineActor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const Internals& internal = *this->Internal;
  os << indent << "ShadedActor: " << static_cast<vtkActor*>(internal.Shaded) << "\n";
  os << indent << "TopologyInput: " << static_cast<vtkAlgorithmOutput*>(internal.TopologyInput)
     << "\n";
  os << indent << "WidthMapping:\n";
  internal.Mapping->PrintSelf(os, indent.GetNextIndent());
  os << indent << "DistanceReference:\n";
  internal.Reference->PrintSelf(os, indent.GetNextIndent());
  os << indent << "LastWidth: " << this->GetLastWidth() << "\n";
}
