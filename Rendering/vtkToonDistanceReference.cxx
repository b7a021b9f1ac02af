// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonDistanceReference.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkMapper.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkProp3D.h"

#include <cmath>

vtkStandardNewMacro(vtkToonDistanceReference);

namespace
{
constexpr const char* ReferencePointNames[] = { "BoundsCenter", "Origin" };
constexpr const char* UnitNames[] = { "WorldUnits", "SceneSizeUnits" };

bool AreValidBounds(const double bounds[6])
{
  for (int i = 0; i < 3; ++i)
  {
    if (!std::isfinite(bounds[2 * i]) || !std::isfinite(bounds[2 * i + 1]) ||
      bounds[2 * i] > bounds[2 * i + 1])
    {
      return false;
    }
  }
  return true;
}

/// The prop's bounds in its model coordinates: its mapper's, for an actor.
bool GetModelBounds(vtkProp3D* prop, double bounds[6])
{
  vtkActor* actor = vtkActor::SafeDownCast(prop);
  vtkMapper* mapper = actor ? actor->GetMapper() : nullptr;
  if (!mapper)
  {
    return false;
  }
  mapper->GetBounds(bounds);
  return AreValidBounds(bounds);
}

void Transform(vtkMatrix4x4* matrix, const double in[3], double out[3])
{
  const double point[4] = { in[0], in[1], in[2], 1.0 };
  double result[4];
  matrix->MultiplyPoint(point, result);
  const double w = result[3] != 0.0 ? result[3] : 1.0;
  for (int i = 0; i < 3; ++i)
  {
    out[i] = result[i] / w;
  }
}
}

//------------------------------------------------------------------------------
const char* vtkToonDistanceReference::GetReferencePointAsString() const
{
  return ReferencePointNames[this->ReferencePoint];
}

//------------------------------------------------------------------------------
const char* vtkToonDistanceReference::GetUnitAsString() const
{
  return UnitNames[this->Unit];
}

//------------------------------------------------------------------------------
void vtkToonDistanceReference::SetBounds(const double bounds[6])
{
  if (!bounds || !AreValidBounds(bounds))
  {
    vtkWarningMacro("SetBounds: the bounds are not valid (each minimum finite and at most its "
                    "maximum); they are ignored.");
    return;
  }
  bool same = this->UseBounds;
  for (int i = 0; i < 6; ++i)
  {
    same = same && this->Bounds[i] == bounds[i];
    this->Bounds[i] = bounds[i];
  }
  if (!same)
  {
    this->UseBounds = true;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkToonDistanceReference::SetBounds(
  double xmin, double xmax, double ymin, double ymax, double zmin, double zmax)
{
  const double bounds[6] = { xmin, xmax, ymin, ymax, zmin, zmax };
  this->SetBounds(bounds);
}

//------------------------------------------------------------------------------
void vtkToonDistanceReference::ClearBounds()
{
  if (this->UseBounds)
  {
    this->UseBounds = false;
    vtkMath::UninitializeBounds(this->Bounds);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkToonDistanceReference::GetBounds(double bounds[6]) const
{
  for (int i = 0; i < 6; ++i)
  {
    bounds[i] = this->Bounds[i];
  }
}

//------------------------------------------------------------------------------
void vtkToonDistanceReference::SetSceneSize(double size)
{
  if (!std::isfinite(size) || size < 0.0)
  {
    vtkWarningMacro("SceneSize must be a finite number >= 0 (0: derived); "
      << size << " ignored, it stays " << this->SceneSize);
    return;
  }
  if (size != this->SceneSize)
  {
    this->SceneSize = size;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
double vtkToonDistanceReference::GetUnitLength(vtkProp3D* prop) const
{
  return this->GetUnitLength(prop, prop ? prop->GetMatrix() : nullptr);
}

//------------------------------------------------------------------------------
double vtkToonDistanceReference::GetUnitLength(vtkProp3D* prop, vtkMatrix4x4* m) const
{
  if (this->Unit == WorldUnits)
  {
    return 1.0;
  }
  double size = this->SceneSize;
  if (!(size > 0.0) && this->UseBounds)
  {
    const double* b = this->Bounds;
    size = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
      (b[5] - b[4]) * (b[5] - b[4]));
  }
  double model[6];
  if (!(size > 0.0) && prop && m && GetModelBounds(prop, model))
  {
    // The model diagonal through the prop's matrix: a turning prop keeps its size, which the
    // diagonal of its world-aligned bounds would not.
    double d[3];
    for (int i = 0; i < 3; ++i)
    {
      d[i] = m->GetElement(i, 0) * (model[1] - model[0]) +
        m->GetElement(i, 1) * (model[3] - model[2]) + m->GetElement(i, 2) * (model[5] - model[4]);
    }
    size = vtkMath::Norm(d);
  }
  if (!(size > 0.0) && prop)
  {
    size = prop->GetLength();
  }
  return std::isfinite(size) && size > 0.0 ? size : 1.0;
}

//------------------------------------------------------------------------------
bool vtkToonDistanceReference::GetWorldPoint(vtkProp3D* prop, double point[3]) const
{
  return this->GetWorldPoint(prop, prop ? prop->GetMatrix() : nullptr, point);
}

//------------------------------------------------------------------------------
bool vtkToonDistanceReference::GetWorldPoint(
  vtkProp3D* prop, vtkMatrix4x4* matrix, double point[3]) const
{
  point[0] = point[1] = point[2] = 0.0;
  if (!prop || !matrix)
  {
    return false;
  }
  if (this->UseBounds)
  {
    for (int i = 0; i < 3; ++i)
    {
      point[i] = 0.5 * (this->Bounds[2 * i] + this->Bounds[2 * i + 1]);
    }
    return true;
  }
  double model[3];
  this->GetModelPoint(prop, matrix, model);
  Transform(matrix, model, point);
  return true;
}

//------------------------------------------------------------------------------
bool vtkToonDistanceReference::GetModelPoint(vtkProp3D* prop, double point[3]) const
{
  return this->GetModelPoint(prop, prop ? prop->GetMatrix() : nullptr, point);
}

//------------------------------------------------------------------------------
bool vtkToonDistanceReference::GetModelPoint(
  vtkProp3D* prop, vtkMatrix4x4* matrix, double point[3]) const
{
  point[0] = point[1] = point[2] = 0.0;
  if (!prop || !matrix)
  {
    return false;
  }
  if (this->UseBounds)
  {
    double world[3];
    this->GetWorldPoint(prop, matrix, world);
    vtkNew<vtkMatrix4x4> inverse;
    vtkMatrix4x4::Invert(matrix, inverse);
    Transform(inverse, world, point);
    return true;
  }
  double bounds[6];
  if (this->ReferencePoint == BoundsCenter && GetModelBounds(prop, bounds))
  {
    // The centre of the model bounds maps to the centre of the world bounds: an affine map
    // keeps a box symmetric about the image of its centre.
    for (int i = 0; i < 3; ++i)
    {
      point[i] = 0.5 * (bounds[2 * i] + bounds[2 * i + 1]);
    }
  }
  else if (this->ReferencePoint == BoundsCenter)
  {
    const double* world = prop->GetBounds();
    if (world && AreValidBounds(world))
    {
      const double center[3] = { 0.5 * (world[0] + world[1]), 0.5 * (world[2] + world[3]),
        0.5 * (world[4] + world[5]) };
      vtkNew<vtkMatrix4x4> inverse;
      vtkMatrix4x4::Invert(matrix, inverse);
      Transform(inverse, center, point);
    }
  }
  return true;
}

//------------------------------------------------------------------------------
double vtkToonDistanceReference::ComputeDistance(vtkProp3D* prop, vtkCamera* camera) const
{
  return this->ComputeDistance(prop, prop ? prop->GetMatrix() : nullptr, camera);
}

//------------------------------------------------------------------------------
double vtkToonDistanceReference::ComputeDistance(
  vtkProp3D* prop, vtkMatrix4x4* matrix, vtkCamera* camera) const
{
  if (!prop || !matrix || !camera)
  {
    return std::nan("");
  }
  double point[3];
  this->GetWorldPoint(prop, matrix, point);
  return std::sqrt(vtkMath::Distance2BetweenPoints(point, camera->GetPosition())) /
    this->GetUnitLength(prop, matrix);
}

//------------------------------------------------------------------------------
void vtkToonDistanceReference::DeepCopy(vtkToonDistanceReference* other)
{
  if (!other || other == this)
  {
    return;
  }
  this->ReferencePoint = other->ReferencePoint;
  this->Unit = other->Unit;
  this->SceneSize = other->SceneSize;
  this->UseBounds = other->UseBounds;
  other->GetBounds(this->Bounds);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkToonDistanceReference::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ReferencePoint: " << this->GetReferencePointAsString() << "\n";
  os << indent << "Unit: " << this->GetUnitAsString() << "\n";
  os << indent << "SceneSize: " << this->SceneSize << "\n";
  os << indent << "Bounds: ";
  if (this->UseBounds)
  {
    os << "(" << this->Bounds[0] << ", " << this->Bounds[1] << ", " << this->Bounds[2] << ", "
       << this->Bounds[3] << ", " << this->Bounds[4] << ", " << this->Bounds[5] << ")\n";
  }
  else
  {
    os << "none\n";
  }
}
