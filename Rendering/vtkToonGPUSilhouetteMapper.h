// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonGPUSilhouetteMapper
 * @brief   Draws a surface's silhouette, crease and border edges with the choice made in the
 *          vertex shader, so that a camera move costs the host no work.
 *
 * The GPU silhouette kind of vtkToonSilhouetteActor (SetSilhouetteExtractorToGPU()), which
 * owns one and connects it; it is public for its counters. Its input is the output of a
 * vtkToonEdgeSegmentFilter: every edge of the surface once, as a segment on points of its own,
 * with its two polygons' normals, its outward side and its flags as point arrays, mapped to
 * vertex attributes and uploaded once per surface. For every draw the vertex shader decides, per
 * edge, what the CPU kind decides per view on the host:
 * - a silhouette (when Silhouettes is on): one polygon faces the viewer and the other does not,
 *   seen from the camera position taken into the input's coordinates at the edge's midpoint, or
 *   along the direction of projection for a parallel camera (vtkPolyDataSilhouette's rule, in
 *   single precision: an edge on the verge of turning may go the other way than on the CPU).
 *   Silhouettes are moved off the object by half their width, as the CPU kind's are, and
 *   lengthened at both ends by one pixel and a quarter of their width, since their neighbours
 *   are not known;
 * - a crease (when Creases is on): the normals differ by more than FeatureAngle, or three or
 *   more polygons meet there;
 * - a border (when Borders is on): one polygon;
 * and moves every other edge outside clip space, so that it is clipped whole.
 *
 * A camera move, another renderer or a new width, feature angle or choice of kinds changes
 * uniforms only: no upload (GetBufferBuildCount()), no new shader (GetShaderBuildCount()), no
 * pipeline run. The settings below are read at the next draw and do not call Modified(). The
 * positions are uploaded without VTK's shift and scale, which would move them apart from the
 * other-end attribute.
 *
 * Caveats: every edge is sent through the vertex shader at every draw (on llvmpipe that runs on
 * the CPU, about 3 vertices per triangle); at a sharp turn of the silhouette a notch can show on
 * its outer side. One mapper serves the renderers of one window (VTK's buffers belong to one
 * OpenGL context); vtkToonSilhouetteActor makes one per window.
 */
#ifndef vtkToonGPUSilhouetteMapper_h
#define vtkToonGPUSilhouetteMapper_h

#include "ToonVTKRenderingToonModule.h" // For export macro
#include "vtkOpenGLPolyDataMapper.h"

class TOONVTKRENDERINGTOON_EXPORT vtkToonGPUSilhouetteMapper : public vtkOpenGLPolyDataMapper
{
public:
  static vtkToonGPUSilhouetteMapper* New();
  vtkTypeMacro(vtkToonGPUSilhouetteMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Which kinds are drawn, and the crease angle in degrees: the values of
   * vtkToonEdgeExtractor's settings, which vtkToonSilhouetteActor copies from its extractor
   * before each draw. All on, 30 degrees by default. Read at the next draw; no Modified().
   */
  void SetEdgeKinds(bool silhouettes, bool creases, bool borders);
  void SetFeatureAngle(double degrees) { this->FeatureAngle = degrees; }
  ///@}

  ///@{
  /// The line width in pixels and the viewport size, set before each draw; no Modified().
  void SetLineWidthAndViewport(float width, const int viewport[2]);
  ///@}

  /// How many times the edge buffers were uploaded: once per surface.
  vtkGetMacro(BufferBuildCount, int);

  /// How many times shader source was built with the edge code: once, then again only when
  /// the property changes as it would for any mapper (colour, a width across one pixel).
  vtkGetMacro(ShaderBuildCount, int);

  /// Seconds the last draw spent in VTK's draw call (RenderPieceDraw), for the benchmark to
  /// take away from the time of the actor's whole render path.
  vtkGetMacro(LastDrawSeconds, double);

protected:
  vtkToonGPUSilhouetteMapper();
  ~vtkToonGPUSilhouetteMapper() override = default;

  void ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders,
    vtkRenderer* ren,
    vtkActor* act) override;
  void SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  void BuildBufferObjects(vtkRenderer* ren, vtkActor* act) override;
  void RenderPieceDraw(vtkRenderer* ren, vtkActor* act) override;

private:
  vtkToonGPUSilhouetteMapper(const vtkToonGPUSilhouetteMapper&) = delete;
  void operator=(const vtkToonGPUSilhouetteMapper&) = delete;

  int EdgeKinds = 7;
  double FeatureAngle = 30.0;
  float Width = 1.0f;
  float Viewport[2] = { 1.0f, 1.0f };
  int BufferBuildCount = 0;
  int ShaderBuildCount = 0;
  double LastDrawSeconds = 0.0;
};

#endif
