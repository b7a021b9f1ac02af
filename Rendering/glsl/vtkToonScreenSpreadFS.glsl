// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// ToonVTK screen outline, stage 3 of 4, for wide lines: the horizontal half of the dilation.
// A seed of width w inks the disc of radius w / 2 around it; a pixel (x, y) is in some
// seed's disc when for some dy the pixel (x, y + dy) has a seed s on its row with
// (w_s / 2)^2 - (x_s - x)^2 >= dy^2. This stage stores, for each pixel, the largest
// (w_s / 2)^2 - (x_s - x)^2 over the seeds of its row within the widest radius (-1 when
// there are none); stage 4 does the vertical half. Exact for discs of any mix of widths,
// at 2 (2R + 1) reads per pixel for the widest radius R, instead of (2R + 1)^2. For narrow
// lines stage 4 reads the disc of seeds itself and this stage is not run.
//VTK::System::Dec
in vec2 texCoord;
//VTK::Output::Dec
//TOON::ScreenCommon::Dec

// Stage 2's seeds (r: (w / 2)^2 for a line w pixels wide, -1 for none), and the widest
// radius in pixels.
uniform sampler2D toonSeedTexture;
uniform int toonRadius;

void main()
{
  ivec2 p = toonPixel();
  float best = -1.0;
  for (int dx = -toonRadius; dx <= toonRadius; ++dx)
  {
    float seed = texelFetch(toonSeedTexture, toonClampToRect(p + ivec2(dx, 0)), 0).r;
    if (seed >= 0.0)
    {
      best = max(best, seed - float(dx * dx));
    }
  }
  gl_FragData[0] = vec4(best, 0.0, 0.0, 0.0);
}
