// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
  // ToonVTK: the share of this pixel the line covers, across the line: the overlap of the
  // pixel's extent [d - 0.5, d + 0.5] (d its centre's distance from the centre line) with
  // the line's [-w / 2, w / 2]. It scales the alpha, so the line's long edges blend into
  // what lies under them and a fractional width shows as fractional. A pixel it does not
  // reach has alpha 0 and is discarded below.
  {
    float toonHalfWidth = 0.5 * toonLineWidth;
    float toonCoverage = clamp(min(toonLineAcross + 0.5, toonHalfWidth) -
        max(toonLineAcross - 0.5, -toonHalfWidth),
      0.0, 1.0);
    gl_FragData[0].a *= toonCoverage;
  }
