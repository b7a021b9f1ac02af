// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
  // ToonVTK: which edges are drawn for this view (vtkToonGPUSilhouetteMapper). gl_Position is
  // the vertex in clip coordinates. A silhouette edge has one polygon facing the viewer and
  // one facing away (vtkPolyDataSilhouette's rule, seen from the edge's midpoint, or along the
  // direction of projection); it is moved off the object by half its thickness, as
  // vtkToonSilhouetteImpl.glsl moves the CPU kind's silhouettes. Creases, non-manifold edges
  // and borders stay on their edges. Every other edge is moved outside clip space, where it is
  // clipped away whole.
  {
    int toonFlags = int(toonEdgeFlags + 0.5);
    bool toonIsSilhouette = false;
    if ((toonEdgeKinds & 1) != 0 && (toonFlags & 1) != 0)
    {
      vec3 toonView = toonEdgeParallel != 0
        ? toonEdgeViewMC
        : toonEdgeViewMC - 0.5 * (vertexMC.xyz + toonSilhouetteOtherEndMC);
      float toonDotA = dot(toonView, toonEdgeNormalA);
      float toonDotB = dot(toonView, toonEdgeNormalB);
      // The sign test of d1 * d2 < 0, without the product's underflow in single precision.
      toonIsSilhouette = (toonDotA < 0.0 && toonDotB > 0.0) || (toonDotA > 0.0 && toonDotB < 0.0);
    }
    bool toonIsCrease = (toonFlags & 4) != 0 ||
      ((toonFlags & 8) != 0 && dot(toonEdgeNormalA, toonEdgeNormalB) < toonEdgeCreaseCos);
    bool toonKeep = toonIsSilhouette || ((toonEdgeKinds & 2) != 0 && toonIsCrease) ||
      ((toonEdgeKinds & 4) != 0 && (toonFlags & 2) != 0);
    if (!toonKeep)
    {
      gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    }
    else if (toonIsSilhouette)
    {
      vec2 toonHere, toonAlong, toonNormal;
      if (toonSilhouetteFrame(MCDCMatrix, gl_Position, toonSilhouetteOtherEndMC,
            toonSilhouetteOutwardMC, toonHere, toonAlong, toonNormal))
      {
        float toonThickness = toonLineWidth;
        vec2 toonShift = max(0.0, 0.5 * toonThickness - toonSilhouetteOverlap) * toonNormal;
        // The fixed overlap shrinks with thin lines, where it would add whole pixels.
        float toonJoin = min(toonSilhouetteJoinOverlap, 0.6 * toonThickness);
        toonShift += (toonJoin + toonEdgeJoinReach * toonThickness) * toonAlong;
        gl_Position.xy += toonShift * (2.0 / toonLineViewport) * gl_Position.w;
      }
    }
    else
    {
      // Creases, non-manifold edges and borders: square caps of half the width, as the CPU
      // kind's geometry shader gives them, so that they meet at corners without a notch.
      vec2 toonHere = gl_Position.xy / gl_Position.w * 0.5 * toonLineViewport;
      vec2 toonAlong = toonHere - toonSilhouetteScreen(MCDCMatrix, toonSilhouetteOtherEndMC);
      float toonLength = length(toonAlong);
      if (toonLength > 1.0e-3)
      {
        gl_Position.xy += (0.5 * toonLineWidth / toonLength) * toonAlong *
          (2.0 / toonLineViewport) * gl_Position.w;
      }
    }
  }
