// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// ToonVTK: the distance mapping in GLSL, written once here for every shader that maps a
// distance (the painter's band count, the screen outline's line width). Put in place of
// //TOON::Mapping::Dec. It mirrors vtkToonDistanceMapping::Evaluate(), the one C++ copy;
// TestToonShaderDistance checks that the two agree for every mode.

// The mapped value at distance d (in the mapping's unit), clamped to range = [minimum,
// maximum]. mode: 0 K / d, 1 linear, 2 logarithmic (vtkToonDistanceMapping::Modes);
// kNearFar: K, the near distance and the far distance.
float toonEvaluateMapping(float d, int mode, vec3 kNearFar, vec2 range)
{
  float lo = range.x;
  float hi = range.y;
  if (d <= 0.0)
  {
    return hi;
  }
  float value;
  if (mode == 0)
  {
    value = kNearFar.x / d;
  }
  else
  {
    float nearD = kNearFar.y;
    float farD = kNearFar.z;
    float t; // 1 at the near distance, 0 at the far one
    if (farD <= nearD)
    {
      t = d <= nearD ? 1.0 : 0.0;
    }
    else if (mode == 1)
    {
      t = (farD - d) / (farD - nearD);
    }
    else
    {
      t = 1.0 - log(d / nearD) / log(farD / nearD);
    }
    value = lo + clamp(t, 0.0, 1.0) * (hi - lo);
  }
  return clamp(value, lo, hi);
}
