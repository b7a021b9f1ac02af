// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// ToonVTK: outline-line coverage declarations (fragment shader, vtkToonSilhouetteActor).

// Signed distance of this pixel's centre from the segment's centre line, in pixels
// (vtkToonLineGS.glsl).
noperspective in float toonLineAcross;
// The line width in pixels for this draw.
uniform float toonLineWidth;
