// ToonVTK: cel-shading declarations (vtkDistanceBinnedToonPainter).
// Inserted before main() of a lit vtkOpenGLPolyDataMapper fragment shader.

// Band count of the diffuse light for this draw, >= 1. A fractional value
// blends the two neighbouring integer band counts (smooth transitions).
uniform float toonBands;
// Band count of the specular highlight, >= 1, used when toonQuantizeSpecular is 1.
uniform float toonSpecularBands;
uniform int toonQuantizeSpecular;

// Light level x in [0, 1] clamped into n bands; the bands' levels are
// 1/n, 2/n, ..., 1 so that the darkest band still shows the object's colour.
float toonQuantize(float x, float n)
{
  float bands = max(1.0, n);
  float index = min(floor(clamp(x, 0.0, 1.0) * bands), bands - 1.0);
  return (index + 1.0) / bands;
}

// toonQuantize for a fractional band count: mixes floor(n) and floor(n) + 1.
float toonBand(float x, float n)
{
  float lower = floor(n);
  float t = n - lower;
  float level = toonQuantize(x, lower);
  if (t > 0.0001)
  {
    level = mix(level, toonQuantize(x, lower + 1.0), t);
  }
  return level;
}

// The highlight clamped into n levels (0, 1/n, ..., 1), rounding to nearest,
// so that one band gives a hard spot where the highlight exceeds one half.
float toonQuantizeSpecularLevel(float x, float n)
{
  float bands = max(1.0, floor(n + 0.5));
  return min(floor(clamp(x, 0.0, 1.0) * bands + 0.5), bands) / bands;
}

// How much light reached the fragment, per channel: lit / base colour.
float toonLightLevel(vec3 lit, vec3 base)
{
  vec3 level = vec3(
    base.r > 0.0001 ? lit.r / base.r : 0.0,
    base.g > 0.0001 ? lit.g / base.g : 0.0,
    base.b > 0.0001 ? lit.b / base.b : 0.0);
  return max(level.r, max(level.g, level.b));
}
