// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// ToonVTK screen outline, stage 1 of 4 (after the delegate's picture): the geometric normal
// of the surface at each pixel, in view coordinates, rebuilt from the depth picture alone.
// Output: xyz the unit normal facing the camera (0 on background), w the window depth (1 on
// background): stage 2 reads both from this one texture, one read per pixel.
//
// A one-sided difference is taken on each axis, from the side where the depth continues
// straight: window depth is affine in screen position over a plane (under both perspective
// and parallel projections), so the side whose second difference is smaller lies on the
// same plane as the pixel. A pixel next to a crease or a contour thus gets the normal of its
// own facet, not a blend across the edge.
//VTK::System::Dec
in vec2 texCoord;
//VTK::Output::Dec
//TOON::ScreenCommon::Dec

// The step from this pixel along one axis (unit step `axis`), in view coordinates,
// oriented along +axis, taken on the straighter side.
vec3 toonTangent(ivec2 p, ivec2 axis, float d0, vec3 p0)
{
  float dm1 = toonDepthAt(p - axis);
  float dm2 = toonDepthAt(p - 2 * axis);
  float dp1 = toonDepthAt(p + axis);
  float dp2 = toonDepthAt(p + 2 * axis);
  // A missing neighbour (background) makes its side unusable; a missing second neighbour
  // leaves the first difference alone to judge by.
  float errM = toonIsBackground(dm1) ? 1e30
                                     : (toonIsBackground(dm2) ? abs(dm1 - d0)
                                                              : abs(2.0 * dm1 - dm2 - d0));
  float errP = toonIsBackground(dp1) ? 1e30
                                     : (toonIsBackground(dp2) ? abs(dp1 - d0)
                                                              : abs(2.0 * dp1 - dp2 - d0));
  if (errM >= 1e30 && errP >= 1e30)
  {
    return vec3(0.0);
  }
  // One view position, of the side chosen (a CPU rasteriser runs both sides of a branch).
  bool minus = errM <= errP;
  vec3 step = toonViewPosition(minus ? p - axis : p + axis, minus ? dm1 : dp1) - p0;
  return minus ? -step : step;
}

void main()
{
  ivec2 p = toonPixel();
  float d0 = toonDepthAt(p);
  if (toonIsBackground(d0))
  {
    gl_FragData[0] = vec4(0.0, 0.0, 0.0, 1.0);
    return;
  }
  vec3 p0 = toonViewPosition(p, d0);
  vec3 n = cross(toonTangent(p, ivec2(1, 0), d0, p0), toonTangent(p, ivec2(0, 1), d0, p0));
  float len = length(n);
  // A pixel-wide sliver has no tangent on one axis: face the camera.
  n = len > 0.0 ? n / len : normalize(-p0);
  if (dot(n, p0) > 0.0)
  {
    n = -n;
  }
  gl_FragData[0] = vec4(n, d0);
}
