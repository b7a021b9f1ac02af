// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// ToonVTK: the geometry shader of every outline line (vtkToonSilhouetteActor). It takes the
// place of VTK's own (vtkPolyDataWideLineGS.glsl) and keeps VTK's tags, so that the mapper
// passes its outputs through as it does for VTK's wide lines. Each segment becomes a
// screen-space quad of exactly toonLineWidth pixels across, whatever its direction, plus
// half a pixel on each long side where the fragment shader covers partial pixels
// (vtkToonLineCoverageImpl.glsl), so a width of 2.4 pixels shows as 2.4, not 2 or 3.

//VTK::System::Dec

// VC position of this fragment
//VTK::PositionVC::Dec

// primitiveID
//VTK::PrimID::Dec

// optional color passed in from the vertex shader, vertexColor
//VTK::Color::Dec

// optional surface normal declaration
//VTK::Normal::Dec

// extra lighting parameters
//VTK::Light::Dec

// Texture coordinates
//VTK::TCoord::Dec

// picking support
//VTK::Picking::Dec

// Depth Peeling Support
//VTK::DepthPeeling::Dec

// clipping plane vars
//VTK::Clip::Dec

// the output of this shader
//VTK::Output::Dec

// The line width in pixels for this draw, and the viewport size in pixels.
uniform float toonLineWidth;
uniform vec2 toonLineViewport;
// Signed distance from the segment's centre line, across it, in pixels: linear on screen.
noperspective out float toonLineAcross;
// Whether segments get square caps of half the width at both ends (lines that join other
// lines at an angle: borders, creases); the pass puts the value in when it builds the shader.
//TOON::LineCaps::Dec

layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

void main()
{
  // A segment with an end behind the eye has no screen direction; OpenGL clips the rest.
  if (gl_in[0].gl_Position.w <= 0.0 || gl_in[1].gl_Position.w <= 0.0)
  {
    return;
  }
  // A segment with both ends beyond the near or the far plane (the edges the GPU kind does not
  // draw are moved there: vtkToonGPUSilhouetteImpl.glsl) gives no quad: the quad keeps its
  // ends' depths, so OpenGL would clip it away whole after the work of emitting it.
  if ((gl_in[0].gl_Position.z > gl_in[0].gl_Position.w &&
        gl_in[1].gl_Position.z > gl_in[1].gl_Position.w) ||
    (gl_in[0].gl_Position.z < -gl_in[0].gl_Position.w &&
      gl_in[1].gl_Position.z < -gl_in[1].gl_Position.w))
  {
    return;
  }
  vec2 toonEnds[2] = vec2[2](gl_in[0].gl_Position.xy / gl_in[0].gl_Position.w,
    gl_in[1].gl_Position.xy / gl_in[1].gl_Position.w);
  vec2 toonAlong = (toonEnds[1] - toonEnds[0]) * 0.5 * toonLineViewport;
  float toonLength = length(toonAlong);
  toonAlong = toonLength > 1.0e-4 ? toonAlong / toonLength : vec2(1.0, 0.0);
  vec2 toonNormal = vec2(-toonAlong.y, toonAlong.x);
  // Half the quad across: half the width and the half pixel that coverage needs.
  float toonHalf = 0.5 * toonLineWidth + 0.5;
  float toonCap = toonLineCaps ? 0.5 * toonLineWidth : 0.0;

  //VTK::Normal::Start

  for (int j = 0; j < 4; j++)
  {
    int i = j / 2;
    float toonSide = (j % 2 == 0) ? 1.0 : -1.0;

    //VTK::PrimID::Impl

    //VTK::Clip::Impl

    //VTK::Color::Impl

    //VTK::Normal::Impl

    //VTK::Light::Impl

    //VTK::TCoord::Impl

    //VTK::DepthPeeling::Impl

    //VTK::Picking::Impl

    // VC position of this fragment
    //VTK::PositionVC::Impl

    vec2 toonOffset = toonSide * toonHalf * toonNormal + (i == 0 ? -toonCap : toonCap) * toonAlong;
    toonLineAcross = toonSide * toonHalf;
    gl_Position = gl_in[i].gl_Position;
    gl_Position.xy += toonOffset * (2.0 / toonLineViewport) * gl_in[i].gl_Position.w;
    EmitVertex();
  }
  EndPrimitive();
}
