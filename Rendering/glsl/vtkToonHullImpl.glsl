// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
  // ToonVTK: inverted hull (vtkToonHullActor). gl_Position is the vertex in clip
  // coordinates. Move it on screen, along the normal as projected there, by
  // toonHullThickness pixels: the hull is as thick near as far, in pixels, and the
  // distance mapping alone sets its width.
  {
    vec4 toonNormalDC = MCDCMatrix * vec4(toonHullNormalMC, 0.0);
    // The screen direction of the normal: the derivative of the projected position
    // gl_Position.xy / gl_Position.w along the normal, times w * w, in pixels.
    vec2 toonDirection = (toonNormalDC.xy * gl_Position.w - gl_Position.xy * toonNormalDC.w) *
      toonHullViewport;
    float toonLength = length(toonDirection);
    if (toonLength > 0.0)
    {
      gl_Position.xy += (toonDirection / toonLength) *
        (2.0 * toonHullThickness / toonHullViewport) * gl_Position.w;
    }
    // Push the hull away from the camera along each vertex's line of sight (see
    // toonHullDepthShift): x, y and w stay.
    gl_Position.z += toonHullDepthShift;
  }
