// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// ToonVTK: what the screen-outline stages (vtkToonScreenOutlinePass) share. Put in place of
// //TOON::ScreenCommon::Dec in each stage, after `in vec2 texCoord`.

// The delegate's depth picture: window depth in [0, 1], 1 where nothing was drawn.
uniform sampler2D toonDepthTexture;
// The picture's size in pixels.
uniform ivec2 toonSize;
// The pixels the stages work on, [low, high): the whole picture, or the part where
// the renderer's props are (vtkToonScreenOutlinePass::RestrictToPropBounds); nothing is
// drawn outside it, so what lies there reads as background.
uniform ivec2 toonRectLow;
uniform ivec2 toonRectHigh;
// The inverse of the camera's projection: normalized device to view coordinates. A VTK
// camera's projection (perspective or parallel, on or off axis, tiled) has an inverse whose
// view x and y are affine in device x and y alone, and view z and w in device depth alone:
// the stages then read the matrix's diagonal and last column only (m00, m11, m22, m32 and
// m03, m13, m23, m33), a few operations per position instead of a matrix product. For
// any other projection (stereo, a view shear, a user transform) the pass builds the stages
// with TOON_GENERAL_PROJECTION defined, and the whole matrix is read.
#if defined(TOON_GENERAL_PROJECTION)
uniform mat4 toonDCVCMatrix;
#else
uniform vec4 toonDCVCScale;
uniform vec4 toonDCVCOffset;
#endif

// This fragment's pixel in the pictures (texCoord runs over pixel centres).
ivec2 toonPixel()
{
  return ivec2(texCoord * vec2(toonSize));
}

bool toonInside(ivec2 p)
{
  return all(greaterThanEqual(p, toonRectLow)) && all(lessThan(p, toonRectHigh));
}

// The nearest pixel of the rectangle. The seeds and row budgets are read there instead of
// testing toonInside() (fewer operations a read): every pixel at the rectangle's edge is
// background unless the picture's edge cuts the props, and there the pixel read instead lies
// between the pixel inked and the one asked for, nearer, so it inks no pixel that the other
// would not, and a neighbour read instead is the pixel itself, which makes no edge.
ivec2 toonClampToRect(ivec2 q)
{
  return clamp(q, toonRectLow, toonRectHigh - 1);
}

// Window depth at a pixel; pixels outside the rectangle read as background.
float toonDepthAt(ivec2 p)
{
  return toonInside(p) ? texelFetch(toonDepthTexture, p, 0).r : 1.0;
}

bool toonIsBackground(float depth)
{
  return depth >= 1.0;
}

// The view-space position (camera at the origin) of the surface seen at a pixel.
vec3 toonViewPosition(ivec2 p, float depth)
{
  vec2 ndc = (vec2(p) + 0.5) / vec2(toonSize) * 2.0 - 1.0;
  float z = depth * 2.0 - 1.0;
#if defined(TOON_GENERAL_PROJECTION)
  vec4 v = toonDCVCMatrix * vec4(ndc, z, 1.0);
#else
  vec4 v = vec4(ndc, z, z) * toonDCVCScale + toonDCVCOffset;
#endif
  return v.xyz / v.w;
}
