// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonDistanceMapping.h"

#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkToonDistanceMapping);

namespace
{
constexpr const char* ModeNames[] = { "InverseDistance", "Linear", "Logarithmic" };
}

//------------------------------------------------------------------------------
const char* vtkToonDistanceMapping::GetModeAsString() const
{
  return ModeNames[this->Mode];
}

//------------------------------------------------------------------------------
void vtkToonDistanceMapping::SetK(double k)
{
  if (!std::isfinite(k) || k <= 0.0)
  {
    vtkWarningMacro("K must be a positive number; " << k << " ignored, K stays " << this->K);
    return;
  }
  if (k != this->K)
  {
    this->K = k;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkToonDistanceMapping::SetNearDistance(double d)
{
  if (!std::isfinite(d) || d <= 0.0)
  {
    vtkWarningMacro(
      "NearDistance must be positive; " << d << " ignored, it stays " << this->NearDistance);
    return;
  }
  if (d != this->NearDistance)
  {
    this->NearDistance = d;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkToonDistanceMapping::SetFarDistance(double d)
{
  if (!std::isfinite(d) || d <= 0.0)
  {
    vtkWarningMacro(
      "FarDistance must be positive; " << d << " ignored, it stays " << this->FarDistance);
    return;
  }
  if (d != this->FarDistance)
  {
    this->FarDistance = d;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkToonDistanceMapping::SetMinimum(double v)
{
  if (!std::isfinite(v) || v < 0.0)
  {
    vtkWarningMacro("Minimum must be a finite number >= 0; " << v << " clamped to 0");
    v = 0.0;
  }
  if (v > this->Maximum)
  {
    vtkWarningMacro(
      "Minimum " << v << " is above Maximum " << this->Maximum << "; Maximum raised to " << v);
    this->Maximum = v;
  }
  if (v != this->Minimum)
  {
    this->Minimum = v;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkToonDistanceMapping::SetMaximum(double v)
{
  if (!std::isfinite(v) || v < 0.0)
  {
    vtkWarningMacro("Maximum must be a finite number >= 0; " << v << " clamped to 0");
    v = 0.0;
  }
  if (v < this->Minimum)
  {
    vtkWarningMacro(
      "Maximum " << v << " is below Minimum " << this->Minimum << "; Minimum lowered to " << v);
    this->Minimum = v;
  }
  if (v != this->Maximum)
  {
    this->Maximum = v;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkToonDistanceMapping::SetRange(double minimum, double maximum)
{
  if (minimum > maximum)
  {
    vtkWarningMacro("SetRange(" << minimum << ", " << maximum << "): bounds swapped");
    std::swap(minimum, maximum);
  }
  // Widen first so that neither setter sees a crossed range.
  if (maximum >= this->Maximum)
  {
    this->SetMaximum(maximum);
    this->SetMinimum(minimum);
  }
  else
  {
    this->SetMinimum(minimum);
    this->SetMaximum(maximum);
  }
}

//------------------------------------------------------------------------------
double vtkToonDistanceMapping::Evaluate(double distance) const
{
  const double lo = this->Minimum;
  const double hi = this->Maximum;
  if (std::isnan(distance) || std::isinf(distance))
  {
    return lo;
  }
  if (distance <= 0.0)
  {
    return hi;
  }

  double value = lo;
  switch (this->Mode)
  {
    case InverseDistance:
      value = this->K / distance;
      break;
    case Linear:
    case Logarithmic:
    {
      const double nearD = this->NearDistance;
      const double farD = this->FarDistance;
      double t; // 1 at the near distance, 0 at the far one
      if (farD <= nearD)
      {
        t = distance <= nearD ? 1.0 : 0.0;
      }
      else if (this->Mode == Linear)
      {
        t = (farD - distance) / (farD - nearD);
      }
      else
      {
        t = 1.0 - std::log(distance / nearD) / std::log(farD / nearD);
      }
      t = std::min(1.0, std::max(0.0, t));
      value = lo + t * (hi - lo);
      break;
    }
    default:
      break;
  }
  if (std::isnan(value))
  {
    return lo;
  }
  return std::min(hi, std::max(lo, value));
}

//------------------------------------------------------------------------------
int vtkToonDistanceMapping::Quantize(double distance) const
{
  const double v = this->Evaluate(distance);
  int n = static_cast<int>(std::lround(v));
  const double lo = std::ceil(this->Minimum);
  const double hi = std::floor(this->Maximum);
  if (lo <= hi)
  {
    n = static_cast<int>(std::min(hi, std::max(lo, static_cast<double>(n))));
  }
  return n;
}

//------------------------------------------------------------------------------
void vtkToonDistanceMapping::DeepCopy(vtkToonDistanceMapping* other)
{
  if (!other || other == this)
  {
    return;
  }
  this->Mode = other->Mode;
  this->K = other->K;
  this->NearDistance = other->NearDistance;
  this->FarDistance = other->FarDistance;
  this->Minimum = other->Minimum;
  this->Maximum = other->Maximum;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkToonDistanceMapping::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << this->GetModeAsString() << "\n";
  os << indent << "K: " << this->K << "\n";
  os << indent << "NearDistance: " << this->NearDistance << "\n";
  os << indent << "FarDistance: " << this->FarDistance << "\n";
  os << indent << "Minimum: " << this->Minimum << "\n";
  os << indent << "Maximum: " << this->Maximum << "\n";
}
