// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// ToonVTK screen outline, stage 4 of 4: the vertical half of the dilation (see stage 3),
// over the delegate's picture. When the pass has already copied the delegate's colour and
// depth into the renderer's framebuffer (glBlitFramebuffer, toonCopyPicture 0), this stage
// writes the outline colour (opaque) where a line covers the pixel and discards every other
// fragment, and the depth test is off: the depth stays the delegate's. Where that copy is not
// possible (toonCopyPicture 1) it writes every pixel: the delegate's colour or the outline
// colour, and the delegate's depth, so that passes drawn after this one still meet the
// scene's depth.
//VTK::System::Dec
in vec2 texCoord;
//VTK::Output::Dec
//TOON::ScreenCommon::Dec

uniform sampler2D toonColorTexture;
// Stage 3's row budgets, and the widest radius in pixels.
uniform sampler2D toonBudgetTexture;
uniform int toonRadius;
uniform vec3 toonOutlineColor;
// 1: write the delegate's picture here too; 0: it is in the framebuffer already.
uniform int toonCopyPicture;

void main()
{
  ivec2 p = toonPixel();
  bool ink = false;
  for (int dy = -toonRadius; dy <= toonRadius && !ink; ++dy)
  {
    ivec2 q = p + ivec2(0, dy);
    ink = toonInside(q) && texelFetch(toonBudgetTexture, q, 0).r >= float(dy * dy);
  }
  if (!ink && toonCopyPicture == 0)
  {
    discard;
  }
  gl_FragData[0] = ink ? vec4(toonOutlineColor, 1.0) : texelFetch(toonColorTexture, p, 0);
  gl_FragDepth = texelFetch(toonDepthTexture, p, 0).r;
}
