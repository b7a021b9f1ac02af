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
 * painter set the band uniforms. The banding code takes one of two forms (see
 * vtkDistanceBinnedToonPainter): the band count as a uniform the painter computes per draw,
 * for an actor that one renderer holds, or computed in the shader from the draw's matrices
 * otherwise; and the painter's SmoothTransitions and QuantizeSpecular select code too. Its
 * shader-stage time changes when the actor goes from one form to another (added to a second
 * renderer, say, or smooth transitions switched on), so that the mapper builds the new form
 * before the next draw. It does nothing once Painter is nullptr.
 */
#ifndef vtkToonPainterPass_h
#define vtkToonPainterPass_h

#include "vtkTimeStamp.h" // For vtkTimeStamp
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
  vtkMTimeType GetShaderStageMTime() override;

  /// The painter it serves; not owned. The painter clears it when it goes away.
  vtkDistanceBinnedToonPainter* Painter = nullptr;

  /// The actor it shades; not owned. The pass can also sit on the keys of an
  /// assembly holding the actor, which VTK hands to every part: it acts on this
  /// actor's draws only.
  vtkActor* Actor = nullptr;

protected:
  vtkToonPainterPass() = default;
  ~vtkToonPainterPass() override = default;

  // The form of the last build (vtkDistanceBinnedToonPainter::GetShaderForm()), NotBuilt
  // before the first one, and when the actor last went from one form to another.
  static constexpr int NotBuilt = -1;
  int BuiltForm = NotBuilt;
  vtkTimeStamp FormTime;

private:
  vtkToonPainterPass(const vtkToonPainterPass&) = delete;
  void operator=(const vtkToonPainterPass&) = delete;
};

#endif
