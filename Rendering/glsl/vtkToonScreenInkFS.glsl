// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// ToonVTK screen outline, stage 4 of 4: the lines, over the delegate's picture. A pixel is
// inked when a texel q of toonBudgetTexture within (dx, dy) of it holds a value of at least
// dx^2 + dy^2. For wide lines that texture holds stage 3's row budgets and the texels read
// are the column |dy| <= toonRadius (the vertical half of the dilation); for narrow ones it
// holds stage 2's seeds, (w / 2)^2 each, and the texels read are the first toonReads of
// toonDiscTexels (toonDisc 1): the same lines, without stage 3.
//
// The pass has usually copied the delegate's colour and depth into the renderer's
// framebuffer already (glBlitFramebuffer): this stage then writes the outline colour
// (opaque) where a line covers the pixel and discards every other fragment, with the depth
// test off, so the depth stays the delegate's. Where that copy is not possible the pass
// builds this stage with TOON_COPY_PICTURE defined: it writes every pixel, the delegate's
// colour or the outline colour, and the delegate's depth, so that passes drawn after this
// one still meet the scene's depth.
//VTK::System::Dec
in vec2 texCoord;
//VTK::Output::Dec
//TOON::ScreenInk::Dec
//TOON::ScreenCommon::Dec

uniform sampler2D toonColorTexture;
// Stage 3's row budgets or stage 2's seeds (see above); the column's half-height; 1 to read
// a disc, 0 a column; the number of texels read.
uniform sampler2D toonBudgetTexture;
uniform int toonRadius;
uniform int toonDisc;
uniform int toonReads;
uniform vec3 toonOutlineColor;

// The disc's texels, nearest first: the first 1, 5, 9 or 13 are those with dx^2 + dy^2 at
// most 0, 1, 2 (or 3) and 4 (vtkToonScreenOutlinePass.cxx's DiscReads). A table read in
// one loop of a uniform length: on llvmpipe, nested loops of per-row lengths cost twice as
// much for the same texels.
const ivec2 toonDiscTexels[13] = ivec2[13](ivec2(0, 0), ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1),
  ivec2(0, -1), ivec2(1, 1), ivec2(-1, 1), ivec2(1, -1), ivec2(-1, -1), ivec2(2, 0),
  ivec2(-2, 0), ivec2(0, 2), ivec2(0, -2));

void main()
{
  ivec2 p = toonPixel();
  bool ink = false;
  // A column of row budgets, or the disc of seeds (toonReads of toonDiscTexels).
  for (int i = 0; i < toonReads; ++i)
  {
    ivec2 d = toonDisc == 1 ? toonDiscTexels[i] : ivec2(0, i - toonRadius);
    ivec2 q = p + d;
    ink = ink ||
      texelFetch(toonBudgetTexture, toonClampToRect(q), 0).r >= float(d.x * d.x + d.y * d.y);
  }
#ifdef TOON_COPY_PICTURE
  gl_FragData[0] = ink ? vec4(toonOutlineColor, 1.0) : texelFetch(toonColorTexture, p, 0);
  gl_FragDepth = texelFetch(toonDepthTexture, p, 0).r;
#else
  if (!ink)
  {
    discard;
  }
  gl_FragData[0] = vec4(toonOutlineColor, 1.0);
#endif
}
