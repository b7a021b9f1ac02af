// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonPainterPass
 * @brief   The per-actor shader hook of vtkDistanceBinnedToonPainter (private).
 *
 * A vtkToonPropShaderPass: the painter puts one on each attached actor's
 * vtkOpenGLRenderPass::RenderPasses() key. When a mapper builds shader source for
 * the actor, the pass has the painter add its banding code (to lit fragments only) and
 * counts the builds it changed (GetShaderBuildCount()); before every draw it has the
 * painter set the band uniforms: distance reference, mapping and band settings. It does nothing once Painter is nullptr.
 */
#ifndef vtkToonPainterPass_h
#define vtkToonPainterPass_h

#include "vtkToonPropShaderPass.h"

class vtkActor;
class vtkDistanceBinnedToonPainter;

class vtkToonPainterPass : public vtkToonPropShaderPass
{
public:
  static vtkToonPainterPass* New();
  vtkTypeMacro(vtkToonPainterPass, vtkToonPropShaderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  bool PostReplaceShaderValues(std::string& vertexShader,
    std::string& geometryShader,
    std::string& fragmentShader,
    vtkAbstractMapper* mapper,
    vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program,
    vtkAbstractMapper* mapper,
    vtkProp* prop,
    vtkOpenGLVertexArrayObject* vao = nullptr) override;

  /// The painter it serves; not owned. The painter clears it when it goes away.
  vtkDistanceBinnedToonPainter* Painter = nullptr;

  /// The actor it shades; not owned. The pass can also sit on the keys of an
  /// assembly holding the actor, which VTK hands to every part: it acts on this
  /// actor's draws only.
  vtkActor* Actor = nullptr;

protected:
  vtkToonPainterPass() = default;
  ~vtkToonPainterPass() override = default;

private:
  vtkToonPainterPass(const vtkToonPainterPass&) = delete;
  void operator=(const vtkToonPainterPass&) = delete;
};

#endif
