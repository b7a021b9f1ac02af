// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// ToonVTK: cel-shading declarations (vtkDistanceBinnedToonPainter).
// Inserted before main() of a lit vtkOpenGLPolyDataMapper fragment shader, and of its vertex
// shader (which only computes toonBandCount()).

// The band count comes from the distance of this draw, measured in the shader with the draw's
// own model-view matrix (MCVCMatrix, set by the mapper), so it is right for whichever renderer
// or render pass draws. The mapping is vtkToonMappingDec.glsl's; the rest mirrors
// vtkToonDistanceMapping::Quantize() and vtkDistanceBinnedToonPainter::ComputeBandCount();
// the painter sets:
// the reference point in the coordinates of the draw's vertices (model coordinates with
// the mapper's VBO shift and scale applied),
uniform vec3 toonReferenceMC;
// the world length of one distance unit (1, or the scene size),
uniform float toonUnitLength;
// the mapping: mode (0 K/d, 1 linear, 2 logarithmic), K, near and far distances, and its
// clamp range [minimum, maximum],
uniform int toonMappingMode;
uniform vec3 toonMappingKNearFar;
uniform vec2 toonMappingRange;
// the painter's band-count limits.
uniform vec2 toonBandLimits;
// Band count of the specular highlight, an integer >= 1, used with TOON_QUANTIZE_SPECULAR.
uniform float toonSpecularBands;
//
// The painter's two switches select code rather than uniform values, because a CPU
// rasteriser such as llvmpipe runs both sides of every branch: TOON_SMOOTH_TRANSITIONS
// (fractional band counts, blended) and TOON_QUANTIZE_SPECULAR (the highlight banded too)
// are defined when they are on, and switching one rebuilds the shaders once.

// toonEvaluateMapping(d, mode, kNearFar, range): vtkToonDistanceMapping::Evaluate().
//TOON::Mapping::Dec

// The band count of this draw (vtkDistanceBinnedToonPainter::ComputeBandCount()). It is the
// same for every vertex and fragment of a draw: the vertex shader computes it (with
// TOON_BAND_COUNT_IN_VERTEX_SHADER defined) and hands it on flat, and the fragment shader
// (with TOON_BAND_COUNT_FROM_VERTEX_SHADER defined) only reads it, since fragments outnumber
// vertices on all but the densest meshes. With a geometry shader in between, the fragment
// shader computes it.
//
// When one renderer holds the actor, the painter knows the camera of every draw and computes
// the band count itself, the same number as below (TOON_BAND_COUNT_FROM_PAINTER): the shaders
// then do no work for it, which on a CPU rasteriser is a few percent of a frame.
#if defined(TOON_BAND_COUNT_FROM_PAINTER)
uniform float toonDrawBandCount;
float toonBandCount()
{
  return toonDrawBandCount;
}
#elif defined(TOON_BAND_COUNT_FROM_VERTEX_SHADER)
flat in float toonBandCountVSOutput;
float toonBandCount()
{
  return toonBandCountVSOutput;
}
#else
#if defined(TOON_BAND_COUNT_IN_VERTEX_SHADER)
flat out float toonBandCountVSOutput;
#endif
float toonBandCount()
{
  vec4 reference = MCVCMatrix * vec4(toonReferenceMC, 1.0);
  float d = length(reference.xyz / reference.w) / toonUnitLength;
  float bands = toonEvaluateMapping(d, toonMappingMode, toonMappingKNearFar, toonMappingRange);
#if defined(TOON_SMOOTH_TRANSITIONS)
  return clamp(bands, toonBandLimits.x, toonBandLimits.y);
#else
  // vtkToonDistanceMapping::Quantize(): the nearest integer inside the clamp range.
  bands = floor(bands + 0.5);
  float lo = ceil(toonMappingRange.x);
  float hi = floor(toonMappingRange.y);
  if (lo <= hi)
  {
    bands = clamp(bands, lo, hi);
  }
  return floor(clamp(bands, toonBandLimits.x, toonBandLimits.y) + 0.5);
#endif
}
#endif

// Light level x >= 0 clamped into n bands, n an integer >= 1 (toonBandCount() is); the
// bands' levels are 1/n, 2/n, ..., 1 so that the darkest band still shows the object's
// colour. (Levels above 1 fall in the top band.)
float toonQuantize(float x, float n)
{
  return min(floor(max(x, 0.0) * n) + 1.0, n) / n;
}

// The banded level of light level x for band count n: with smooth transitions n is
// fractional and the level mixes those of floor(n) and floor(n) + 1 bands.
float toonBand(float x, float n)
{
#if defined(TOON_SMOOTH_TRANSITIONS)
  float lower = floor(n);
  return mix(toonQuantize(x, lower), toonQuantize(x, lower + 1.0), n - lower);
#else
  return toonQuantize(x, n);
#endif
}

// The highlight clamped into n levels (0, 1/n, ..., 1), n an integer >= 1, rounding to
// nearest, so that one band gives a hard spot where the highlight exceeds one half.
float toonQuantizeSpecularLevel(float x, float n)
{
  return min(floor(max(x, 0.0) * n + 0.5), n) / n;
}

// How much light reached the fragment: the largest of lit / base over the channels. A
// channel whose base colour is (nearly) black counts for nothing: its lit value is as small.
float toonLightLevel(vec3 lit, vec3 base)
{
  vec3 level = lit / max(base, vec3(0.0001));
  return max(level.r, max(level.g, level.b));
}
