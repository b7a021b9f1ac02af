/**
 * @class   vtkToonPainterPass
 * @brief   The per-actor shader hook of vtkDistanceBinnedToonPainter (private).
 *
 * A vtkOpenGLRenderPass that is never a renderer's pass: the painter puts it on
 * an actor's vtkOpenGLRenderPass::RenderPasses() key, where every
 * vtkOpenGLPolyDataMapper asks it to edit the shader source it builds and to
 * set uniforms before each draw. Its shader-stage time never changes, so it
 * never makes a mapper rebuild a shader.
 */
#ifndef vtkToonPainterPass_h
#define vtkToonPainterPass_h

#include "vtkOpenGLRenderPass.h"

class vtkDistanceBinnedToonPainter;

class vtkToonPainterPass : public vtkOpenGLRenderPass
{
public:
  static vtkToonPainterPass* New();
  vtkTypeMacro(vtkToonPainterPass, vtkOpenGLRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Not used as a renderer's pass; does nothing.
  void Render(const vtkRenderState* s) override;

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

protected:
  vtkToonPainterPass() = default;
  ~vtkToonPainterPass() override = default;

private:
  vtkToonPainterPass(const vtkToonPainterPass&) = delete;
  void operator=(const vtkToonPainterPass&) = delete;
};

#endif
