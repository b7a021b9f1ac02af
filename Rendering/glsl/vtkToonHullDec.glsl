// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// ToonVTK: inverted-hull outline declarations (vtkToonHullActor).
// Inserted into the vertex shader of the hull's vtkOpenGLPolyDataMapper.

// Normal averaged over all triangles at the vertex, in model coordinates: the same for
// every triangle at a hard edge, so that the extruded hull has no crack there.
in vec3 toonHullNormalMC;
// How far the hull reaches beyond the surface, in pixels, for this draw.
uniform float toonHullThickness;
// The size of the viewport in pixels.
uniform vec2 toonHullViewport;
// The depth offset, which pushes the hull back so that where the inside of an open surface
// shows, the surface is drawn over its own hull: clip z becomes z + toonHullDepthShift.
// Under perspective, moving a point away from the eye along its line of sight to (1 + k)
// times its distance changes only its clip z, by -k / (1 + k) * P[2][3] (P the projection
// matrix); under a parallel projection the push is k times the view's half height, which
// changes clip z by -P[2][2] times that. The actor sets the uniform from k = DepthOffset.
uniform float toonHullDepthShift;
