// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonHullActor.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCamera.h"
#include "vtkDataObject.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkRemoveGhosts.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkToonEdgeExtractor.h"
#include "vtkToonHullPass.h"
#include "vtkToonSilhouetteActor.h"

#include <algorithm>
#include <string>

vtkStandardNewMacro(vtkToonHullActor);

namespace
{
// The point array vtkPolyDataNormals writes.
constexpr const char* NormalsArrayName = "Normals";
}

struct vtkToonHullActor::Internals
{
  vtkNew<vtkPolyDataNormals> Normals;
  // Ghost cells help the normals and are dropped after them.
  vtkNew<vtkRemoveGhosts> RemoveGhosts;
  vtkNew<vtkPolyDataMapper> HullMapper;
  vtkNew<vtkToonHullPass> Pass;
  // The border lines of an open surface: a silhouette actor of the same shaded actor,
  // topology, mapping, reference and colour whose extractor keeps border edges only.
  vtkNew<vtkToonSilhouetteActor> Borders;

  // The hull's input: the topology surface itself where it carries averaged normals already
  // (vtkToonSurfaceFilter's port 1 does) and they need no orienting, else its own normals.
  vtkAlgorithmOutput* HullPort(vtkAlgorithmOutput* topology)
  {
    this->Normals->SetInputConnection(topology);
    if (!this->Normals->GetAutoOrientNormals())
    {
      vtkAlgorithm* producer = topology->GetProducer();
      producer->Update(topology->GetIndex());
      auto* surface =
        vtkPolyData::SafeDownCast(producer->GetOutputDataObject(topology->GetIndex()));
      vtkDataArray* normals = surface ? surface->GetPointData()->GetNormals() : nullptr;
      if (normals && normals->GetName() && std::string(normals->GetName()) == NormalsArrayName &&
        normals->GetNumberOfComponents() == 3)
      {
        return topology;
      }
    }
    return this->Normals->GetOutputPort();
  }

  void Connect(vtkAlgorithmOutput* port)
  {
    if (this->HullMapper->GetInputConnection(0, 0) != port)
    {
      this->HullMapper->SetInputConnection(port);
    }
  }
};

//------------------------------------------------------------------------------
const char* vtkToonHullActor::GetNormalAttributeName()
{
  return "toonHullNormalMC";
}

//------------------------------------------------------------------------------
vtkToonHullActor::vtkToonHullActor()
  : Internal(new Internals)
{
  Internals& internal = *this->Internal;
  internal.Normals->SplittingOff();
  internal.Normals->ComputePointNormalsOn();
  internal.Normals->ComputeCellNormalsOff();
  internal.Normals->ConsistencyOn();
  internal.Normals->AutoOrientNormalsOff();
  internal.RemoveGhosts->SetInputConnection(internal.Normals->GetOutputPort());
  internal.HullMapper->SetInputConnection(internal.RemoveGhosts->GetOutputPort());
  internal.HullMapper->ScalarVisibilityOff();
  internal.HullMapper->MapDataArrayToVertexAttribute(
    GetNormalAttributeName(), NormalsArrayName, vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
  this->SetMapper(internal.HullMapper);

  this->InitializeOutlineProperty();
  this->GetProperty()->BackfaceCullingOff();
  this->GetProperty()->FrontfaceCullingOn();

  internal.Pass->InstallOn(this);

  vtkToonEdgeExtractor* borders = internal.Borders->GetEdgeExtractor();
  borders->SilhouettesOff();
  borders->CreasesOff();
  borders->BordersOn();
}

//------------------------------------------------------------------------------
vtkToonHullActor::~vtkToonHullActor()
{
  this->Internal->Pass->RemoveFrom(this);
}

//------------------------------------------------------------------------------
void vtkToonHullActor::SetAutoOrientNormals(bool orient)
{
  if (this->Internal->Normals->GetAutoOrientNormals() != (orient ? 1 : 0))
  {
    this->Internal->Normals->SetAutoOrientNormals(orient ? 1 : 0);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
bool vtkToonHullActor::GetAutoOrientNormals()
{
  return this->Internal->Normals->GetAutoOrientNormals() != 0;
}

//------------------------------------------------------------------------------
vtkPolyData* vtkToonHullActor::GetHullSurface()
{
  if (!this->Synchronize())
  {
    return nullptr;
  }
  vtkAlgorithmOutput* port = this->Internal->HullPort(this->GetTopologyPort());
  port->GetProducer()->Update(port->GetIndex());
  return vtkPolyData::SafeDownCast(port->GetProducer()->GetOutputDataObject(port->GetIndex()));
}

//------------------------------------------------------------------------------
int vtkToonHullActor::GetShaderBuildCount() const
{
  return this->Internal->Pass->GetShaderBuildCount() +
    this->Internal->Borders->GetShaderBuildCount();
}

//------------------------------------------------------------------------------
vtkToonSilhouetteActor* vtkToonHullActor::GetBorderActor()
{
  return this->Internal->Borders;
}

//------------------------------------------------------------------------------
bool vtkToonHullActor::SynchronizeBorders()
{
  vtkToonSilhouetteActor* borders = this->Internal->Borders;
  if (!this->Synchronize())
  {
    return false;
  }
  // Every setter below compares first, so an unchanged hull changes nothing.
  borders->SetShadedActor(this->GetShadedActor());
  borders->SetWidthMapping(this->GetWidthMapping());
  borders->SetDistanceReference(this->GetDistanceReference());
  // The hull's own topology surface, with its edge table: used as it is.
  borders->SetTopologyInputConnection(this->GetTopologyPort());
  vtkProperty* own = this->GetProperty();
  vtkProperty* lines = borders->GetProperty();
  double colour[3], lineColour[3];
  own->GetAmbientColor(colour);
  lines->GetAmbientColor(lineColour);
  if (!std::equal(colour, colour + 3, lineColour))
  {
    borders->SetOutlineColor(colour);
  }
  if (lines->GetOpacity() != own->GetOpacity())
  {
    lines->SetOpacity(own->GetOpacity());
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkToonHullActor::RenderOpaqueGeometry(vtkViewport* viewport)
{
  const int drawn = this->Superclass::RenderOpaqueGeometry(viewport);
  return this->BorderLines && this->SynchronizeBorders()
    ? drawn + this->Internal->Borders->RenderOpaqueGeometry(viewport)
    : drawn;
}

//------------------------------------------------------------------------------
int vtkToonHullActor::RenderTranslucentPolygonalGeometry(vtkViewport* viewport)
{
  const int drawn = this->Superclass::RenderTranslucentPolygonalGeometry(viewport);
  return this->BorderLines && this->SynchronizeBorders()
    ? drawn + this->Internal->Borders->RenderTranslucentPolygonalGeometry(viewport)
    : drawn;
}

//------------------------------------------------------------------------------
void vtkToonHullActor::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Superclass::ReleaseGraphicsResources(window);
  this->Internal->Borders->ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
bool vtkToonHullActor::PrepareDraw(vtkRenderer* renderer, vtkCamera* camera, double width)
{
  Internals& internal = *this->Internal;
  internal.Connect(internal.HullPort(this->GetTopologyPort()));
  int size[2], origin[2];
  renderer->GetTiledSizeAndOrigin(&size[0], &size[1], &origin[0], &origin[1]);
  if (size[0] <= 0 || size[1] <= 0)
  {
    return false;
  }
  internal.Pass->Thickness = static_cast<float>(width);
  internal.Pass->Viewport[0] = static_cast<float>(size[0]);
  internal.Pass->Viewport[1] = static_cast<float>(size[1]);
  // Under perspective each hull vertex moves away from the eye to (1 + k) times its
  // distance, which changes only its clip z (see glsl/vtkToonHullDec.glsl), by an amount
  // read from the projection. Under a parallel projection the camera's distance does not
  // show in the picture, so the push is k times the view's half height (ParallelScale):
  // eye z moves by -delta, clip z by -P22 * delta.
  const double k = this->DepthOffset;
  vtkMatrix4x4* projection =
    camera->GetProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1.0, 1.0);
  if (camera->GetParallelProjection())
  {
    const double delta = k * camera->GetParallelScale();
    internal.Pass->DepthShift = static_cast<float>(-projection->GetElement(2, 2) * delta);
  }
  else
  {
    internal.Pass->DepthShift = static_cast<float>(-k / (1.0 + k) * projection->GetElement(2, 3));
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkToonHullActor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AutoOrientNormals: " << this->Internal->Normals->GetAutoOrientNormals() << "\n";
  os << indent << "DepthOffset: " << this->DepthOffset << "\n";
  os << indent << "BorderLines: " << this->BorderLines << "\n";
  os << indent << "ShaderBuildCount: " << this->GetShaderBuildCount() << "\n";
}
