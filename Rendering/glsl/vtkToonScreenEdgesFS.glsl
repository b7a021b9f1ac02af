// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// ToonVTK screen outline, stage 2 of 4: the seeds of the lines. A pixel is a seed when,
// towards one of its four neighbours, the picture has an edge and this pixel is the nearer
// side of it:
// - a contour: this pixel is on a surface and the neighbour is background;
// - a depth jump: the neighbour lies off this pixel's tangent plane (or this pixel off the
//   neighbour's) by more than toonDepthThreshold times the camera distance, a test in view
//   space, relative to depth, so neither the depth buffer's non-linearity nor a dolly or a
//   zoom changes which jumps count. Under a parallel projection, where the camera's
//   distance changes nothing in the picture, the distance is toonParallelDistance (the
//   distance at which a perspective camera of the same view angle shows the same picture);
// - a crease: the two normals differ by more than the feature angle.
// Output (r): (w / 2)^2, the squared radius of the seed's disc, for the line width w in
// pixels from the seed's camera distance, through the width mapping
// (vtkToonDistanceMapping::Evaluate()), clamped to [1, toonMaximumWidth]; -1 for no seed.
//VTK::System::Dec
in vec2 texCoord;
//VTK::Output::Dec
//TOON::ScreenCommon::Dec

// Stage 1's normals (xyz) with the window depth (w, 1 on background): written over the
// whole rectangle, so that this stage reads no depth texel of its own.
uniform sampler2D toonNormalTexture;
// Relative depth jump that makes an edge, and cos(feature angle).
uniform float toonDepthThreshold;
uniform float toonCosFeatureAngle;
// 0 under a perspective projection; else the distance the depth threshold is relative to.
uniform float toonParallelDistance;
// The world length of one distance unit (vtkToonDistanceReference::GetUnitLength()).
uniform float toonUnitLength;
// The width mapping: mode (0 K/d, 1 linear, 2 logarithmic), K, near and far distances, and
// its clamp range; and the widest line drawn.
uniform int toonMappingMode;
uniform vec3 toonMappingKNearFar;
uniform vec2 toonMappingRange;
uniform float toonMaximumWidth;

// toonEvaluateMapping(d, mode, kNearFar, range): vtkToonDistanceMapping::Evaluate().
//TOON::Mapping::Dec

float toonWidthAt(float viewDistance)
{
  float width = toonEvaluateMapping(
    viewDistance / toonUnitLength, toonMappingMode, toonMappingKNearFar, toonMappingRange);
  return clamp(width, 1.0, toonMaximumWidth);
}

void main()
{
  ivec2 p = toonPixel();
  vec4 s0 = texelFetch(toonNormalTexture, p, 0);
  if (toonIsBackground(s0.w))
  {
    gl_FragData[0] = vec4(-1.0);
    return;
  }
  vec3 p0 = toonViewPosition(p, s0.w);
  vec3 n0 = s0.xyz;
  float r0 = length(p0);
  float tolerance = toonDepthThreshold * (toonParallelDistance > 0.0 ? toonParallelDistance : r0);
  bool seed = false;
  const ivec2 steps[4] = ivec2[4](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1));
  for (int i = 0; i < 4; ++i)
  {
    ivec2 q = toonClampToRect(p + steps[i]);
    vec4 sq = texelFetch(toonNormalTexture, q, 0);
    if (toonIsBackground(sq.w))
    {
      seed = true;
      continue;
    }
    vec3 pq = toonViewPosition(q, sq.w);
    if (length(pq) < r0)
    {
      continue; // the neighbour is the nearer side: the seed is there
    }
    vec3 nq = sq.xyz;
    float gap = max(abs(dot(n0, pq - p0)), abs(dot(nq, p0 - pq)));
    seed = seed || gap > tolerance || dot(n0, nq) < toonCosFeatureAngle;
  }
  float halfWidth = 0.5 * toonWidthAt(r0);
  gl_FragData[0] = vec4(seed ? halfWidth * halfWidth : -1.0, 0.0, 0.0, 0.0);
}
