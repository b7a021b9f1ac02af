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
// The inverse of the camera's projection: normalized device to view coordinates.
uniform mat4 toonDCVCMatrix;

// This fragment's pixel in the pictures (texCoord runs over pixel centres).
ivec2 toonPixel()
{
  return ivec2(texCoord * vec2(toonSize));
}

bool toonInside(ivec2 p)
{
  return all(greaterThanEqual(p, toonRectLow)) && all(lessThan(p, toonRectHigh));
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
  vec4 v = toonDCVCMatrix * vec4(ndc, depth * 2.0 - 1.0, 1.0);
  return v.xyz / v.w;
}
