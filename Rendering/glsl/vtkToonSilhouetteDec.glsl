// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// ToonVTK: silhouette-line shift declarations (vtkToonSilhouetteActor).
// Inserted into the vertex shader of the mapper that draws the silhouette lines, which are
// segments on points of their own (see vtkToonSilhouetteLineSplitter).

// The segment's other end, in model coordinates.
in vec3 toonSilhouetteOtherEndMC;
// The next silhouette point past this end, in model coordinates; this point itself where
// the silhouette does not go on in one line.
in vec3 toonSilhouetteBeyondMC;
// Points away from the object on screen, in model coordinates: which side is outside.
in vec3 toonSilhouetteOutwardMC;
// The line width in pixels for this draw: the geometry shader (vtkToonLineGS.glsl) makes
// each segment a quad exactly this wide across, in every direction.
uniform float toonLineWidth;
// The size of the viewport in pixels.
uniform vec2 toonLineViewport;

// How far, in pixels, the lines reach into the object: a line's inner edge and the object's
// own edge are computed apart, and a pixel centre on both could otherwise fall between.
const float toonSilhouetteOverlap = 0.25;
// How far, in pixels, a segment is lengthened where the silhouette goes on, beyond what
// the turn needs, so that neighbouring quads overlap rather than leave a crack.
const float toonSilhouetteJoinOverlap = 1.0;

// A point in model coordinates on screen, in pixels from the viewport's centre.
vec2 toonSilhouetteScreen(mat4 mcdc, vec3 pointMC)
{
  vec4 clip = mcdc * vec4(pointMC, 1.0);
  return clip.xy / clip.w * 0.5 * toonLineViewport;
}

// The screen frame of a silhouette segment at this vertex (clip position `clip`): `here`, the
// vertex in pixels from the viewport's centre; `along`, the unit direction away from the
// segment's other end; `normal`, the unit direction square to it on the outward side (the
// outward vector's screen direction: the derivative of clip.xy / clip.w along it, times
// w * w). False, with the outputs unset, where the segment has no length on screen.
bool toonSilhouetteFrame(mat4 mcdc, vec4 clip, vec3 otherEndMC, vec3 outwardMC,
  out vec2 here, out vec2 along, out vec2 normal)
{
  here = clip.xy / clip.w * 0.5 * toonLineViewport;
  along = here - toonSilhouetteScreen(mcdc, otherEndMC);
  float toonLength = length(along);
  if (toonLength <= 1.0e-3)
  {
    return false;
  }
  along /= toonLength;
  vec4 toonOutwardDC = mcdc * vec4(outwardMC, 0.0);
  vec2 toonOutward = (toonOutwardDC.xy * clip.w - clip.xy * toonOutwardDC.w) * toonLineViewport;
  normal = vec2(-along.y, along.x);
  if (dot(normal, toonOutward) < 0.0)
  {
    normal = -normal;
  }
  return true;
}
