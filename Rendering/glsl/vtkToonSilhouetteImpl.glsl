// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
  // ToonVTK: silhouette lines off the object (vtkToonSilhouetteActor). gl_Position is the
  // vertex in clip coordinates. Move the segment on screen, square to itself and away from
  // the object, by half its thickness, so that the inner edge of the wide line lies on the
  // silhouette: the whole width shows outside the object, where the surface beside the
  // silhouette, which turns towards the viewer, cannot hide half of it. The geometry shader
  // (vtkToonLineGS.glsl) then widens the moved segment by exactly the width on screen.
  {
    vec2 toonHere, toonAlong, toonNormal;
    if (toonSilhouetteFrame(MCDCMatrix, gl_Position, toonSilhouetteOtherEndMC,
          toonSilhouetteOutwardMC, toonHere, toonAlong, toonNormal))
    {
      float toonThickness = toonLineWidth;
      vec2 toonShift = max(0.0, 0.5 * toonThickness - toonSilhouetteOverlap) * toonNormal;

      // Where the silhouette goes on, lengthen the segment past this end so that it meets
      // the next one: by toonSilhouetteJoinOverlap, and where it turns towards the object
      // by less than a right angle, by what the outer edge of the turn needs (a mitre; a
      // sharper turn, a cusp of the silhouette, gets none, rather than a spike).
      vec2 toonAhead = toonSilhouetteScreen(MCDCMatrix, toonSilhouetteBeyondMC) - toonHere;
      float toonAheadLength = length(toonAhead);
      if (toonAheadLength > 1.0e-3)
      {
        toonAhead /= toonAheadLength;
        float toonExtend = toonSilhouetteJoinOverlap;
        float toonCos = dot(toonAlong, toonAhead);
        if (dot(toonAhead, toonNormal) < 0.0 && toonCos > 0.0)
        {
          // tan(turn / 2) = sin / (1 + cos), at most 1 for a right angle.
          float toonSin = abs(toonAlong.x * toonAhead.y - toonAlong.y * toonAhead.x);
          toonExtend += toonThickness * toonSin / (1.0 + toonCos);
        }
        toonShift += toonExtend * toonAlong;
      }
      gl_Position.xy += toonShift * (2.0 / toonLineViewport) * gl_Position.w;
    }
  }
