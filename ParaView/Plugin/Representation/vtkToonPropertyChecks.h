// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The checks the plugin's setters share (header only, not installed, not wrapped): a value
 * set from Python or a state file is not bound by the XML's domains, so each setter of
 * vtkToonSurfaceRepresentation and vtkToonRenderView refuses or clamps a bad one with one
 * warning that names the setting and the valid values.
 *
 * - CheckPositive(): true for a positive finite number; else warns and returns false (the
 *   caller keeps its old value).
 * - Clamp(): the value clamped to [low, high], with a warning when it was outside.
 *
 * `owner` starts the message ("Toon Surface", "Toon Render View"), so the user knows which
 * panel the setting is in.
 */
#ifndef vtkToonPropertyChecks_h
#define vtkToonPropertyChecks_h

#include "vtkObject.h"
#include "vtkSetGet.h"

#include <algorithm>
#include <cmath>

namespace toonparaview
{
inline bool CheckPositive(vtkObject* self, const char* owner, const char* name, double value)
{
  if (std::isfinite(value) && value > 0.0)
  {
    return true;
  }
  vtkGenericWarningMacro(<< self->GetClassName() << " (" << self << "): " << owner << ": " << name
                         << " must be a positive number, not " << value
                         << "; the old value stays.");
  return false;
}

template <typename T>
T Clamp(vtkObject* self, const char* owner, const char* name, T value, T low, T high)
{
  if (value >= low && value <= high)
  {
    return value;
  }
  const T clamped = std::min(std::max(value, low), high);
  vtkGenericWarningMacro(<< self->GetClassName() << " (" << self << "): " << owner << ": " << name
                         << " " << value << " is outside [" << low << ", " << high
                         << "]; using " << clamped << ".");
  return clamped;
}
}

#endif
