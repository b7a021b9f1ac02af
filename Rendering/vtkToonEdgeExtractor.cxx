// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonEdgeExtractor.h"

#include "vtkAlgorithm.h"
#include "vtkCamera.h"
#include "vtkInformation.h"
#include "vtkMatrix4x4.h"
#include "vtkPolyData.h"
#include "vtkProp3D.h"

#include <algorithm>

namespace
{
constexpr const char* EdgeKindNames[] = { "Silhouette", "Crease", "Border", "NonManifold" };
}

//------------------------------------------------------------------------------
const char* vtkToonEdgeExtractor::GetEdgeKindArrayName()
{
  return "ToonEdgeKind";
}

//------------------------------------------------------------------------------
const char* vtkToonEdgeExtractor::GetOutwardArrayName()
{
  return "ToonOutward";
}

//------------------------------------------------------------------------------
const char* vtkToonEdgeExtractor::GetEdgeKindAsString(int kind)
{
  return kind >= SilhouetteEdge && kind <= NonManifoldEdge ? EdgeKindNames[kind] : nullptr;
}

//------------------------------------------------------------------------------
void vtkToonEdgeExtractor::SetCamera(vtkCamera* camera)
{
  if (this->Camera != camera)
  {
    this->Camera = camera;
    this->ViewTime.Modified();
  }
}

//------------------------------------------------------------------------------
vtkCamera* vtkToonEdgeExtractor::GetCamera()
{
  return this->Camera;
}

//------------------------------------------------------------------------------
void vtkToonEdgeExtractor::SetProp3D(vtkProp3D* prop)
{
  if (this->Prop3D != prop)
  {
    this->Prop3D = prop;
    this->ViewTime.Modified();
    this->SeenMatrix->Identity();
    this->MatrixTime.Modified();
  }
}

//------------------------------------------------------------------------------
vtkProp3D* vtkToonEdgeExtractor::GetProp3D()
{
  return this->Prop3D;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkToonEdgeExtractor::GetSettingsMTime()
{
  return this->Superclass::GetMTime();
}

//------------------------------------------------------------------------------
vtkMTimeType vtkToonEdgeExtractor::GetMTime()
{
  vtkMTimeType time = std::max(this->GetSettingsMTime(), this->ViewTime.GetMTime());
  if (!this->Silhouettes)
  {
    return time;
  }
  if (vtkCamera* camera = this->Camera)
  {
    time = std::max(time, camera->GetMTime());
  }
  if (vtkProp3D* prop = this->Prop3D)
  {
    // The matrix by value: VTK recomputes a prop's matrix, and bumps its time, whenever the
    // prop's MTime is newer, and an actor's MTime follows its property (a new colour).
    vtkMatrix4x4* matrix = prop->GetMatrix();
    if (!std::equal(matrix->GetData(), matrix->GetData() + 16, this->SeenMatrix->GetData()))
    {
      this->SeenMatrix->DeepCopy(matrix);
      this->MatrixTime.Modified();
    }
    time = std::max(time, this->MatrixTime.GetMTime());
  }
  return time;
}

//------------------------------------------------------------------------------
int vtkToonEdgeExtractor::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
void vtkToonEdgeExtractor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Camera: " << static_cast<vtkCamera*>(this->Camera) << "\n";
  os << indent << "Prop3D: " << static_cast<vtkProp3D*>(this->Prop3D) << "\n";
  os << indent << "Silhouettes: " << this->Silhouettes << "\n";
  os << indent << "Creases: " << this->Creases << "\n";
  os << indent << "Borders: " << this->Borders << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
}
