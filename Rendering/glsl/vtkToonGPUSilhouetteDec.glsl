// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// ToonVTK: GPU edge classification declarations (vtkToonGPUSilhouetteMapper). Inserted into
// the vertex shader after vtkToonSilhouetteDec.glsl, whose other-end and outward attributes,
// width and viewport uniforms and screen helpers it uses. Every edge is a segment on points of
// its own (vtkToonEdgeSegmentFilter), so both ends of a segment decide alike.

// The unit normals of the edge's two polygons, in model coordinates (zero where none).
in vec3 toonEdgeNormalA;
in vec3 toonEdgeNormalB;
// The edge's vtkToonEdgeSegmentFilter::EdgeFlags, as a float.
in float toonEdgeFlags;
// Perspective: the camera position in model coordinates; parallel projection: the direction
// of projection in model coordinates.
uniform vec3 toonEdgeViewMC;
// 1 for a parallel projection, 0 for a perspective one.
uniform int toonEdgeParallel;
// Which kinds are drawn: 1 silhouettes, 2 creases and non-manifold edges, 4 borders.
uniform int toonEdgeKinds;
// The cosine of the feature angle: two normals with a smaller dot product make a crease.
uniform float toonEdgeCreaseCos;

// How far a silhouette segment is lengthened at each end, in line thicknesses, on top of
// toonSilhouetteJoinOverlap: its neighbours are not known here, so each end gets what a turn
// of about 28 degrees needs on its outer edge (tan(14 degrees)).
const float toonEdgeJoinReach = 0.25;
