// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonHullPass
 * @brief   The per-actor shader hook of vtkToonHullActor (private).
 *
 * A vtkToonPropShaderPass that sits on the hull actor's vtkOpenGLRenderPass::RenderPasses()
 * key. When the mapper builds shader source it inserts the hull's extrusion after VTK's
 * position code (keeping VTK's tag for later replacements) and counts the build
 * (GetShaderBuildCount()), and before every draw it sets the thickness, viewport and depth
 * offset uniforms from its public members.
 */
#ifndef vtkToonHullPass_h
#define vtkToonHullPass_h

#include "vtkToonPropShaderPass.h"

class vtkToonHullPass : public vtkToonPropShaderPass
{
public:
  static vtkToonHullPass* New();
  vtkTypeMacro(vtkToonHullPass, vtkToonPropShaderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  bool PreReplaceShaderValues(std::string& vertexShader,
    std::string& geometryShader,
    std::string& fragmentShader,
    vtkAbstractMapper* mapper,
    vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program,
    vtkAbstractMapper* mapper,
    vtkProp* prop,
    vtkOpenGLVertexArrayObject* vao = nullptr) override;

  /// The values of the next draw's uniforms, set by the hull actor before each draw.
  float Thickness = 0.0f;
  float Viewport[2] = { 1.0f, 1.0f };
  /// Clip z becomes z + DepthShift (see glsl/vtkToonHullDec.glsl).
  float DepthShift = 0.0f;

protected:
  vtkToonHullPass() = default;
  ~vtkToonHullPass() override = default;

private:
  vtkToonHullPass(const vtkToonHullPass&) = delete;
  void operator=(const vtkToonHullPass&) = delete;
};

#endif
