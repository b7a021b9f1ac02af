/**
 * @class   vtkToonHullPass
 * @brief   The per-actor shader hook of vtkToonHullActor (private).
 *
 * Like the painter's vtkToonPainterPass, a vtkOpenGLRenderPass that is never a renderer's
 * pass: it sits on the hull actor's vtkOpenGLRenderPass::RenderPasses() key. When the
 * mapper builds shader source it inserts the hull's extrusion after VTK's position code
 * (keeping VTK's tag for later replacements), and before every draw it sets the thickness,
 * viewport and depth offset uniforms from its public members. Its shader-stage time never
 * changes, so it never makes the mapper rebuild a shader.
 */
#ifndef vtkToonHullPass_h
#define vtkToonHullPass_h

#include "vtkOpenGLRenderPass.h"

class vtkToonHullPass : public vtkOpenGLRenderPass
{
public:
  static vtkToonHullPass* New();
  vtkTypeMacro(vtkToonHullPass, vtkOpenGLRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Not used as a renderer's pass; does nothing.
  void Render(const vtkRenderState* s) override;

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
  float DepthOffset = 0.0f;

  /// How many times shader source was built with the hull code in it.
  int ShaderBuildCount = 0;

protected:
  vtkToonHullPass() = default;
  ~vtkToonHullPass() override = default;

private:
  vtkToonHullPass(const vtkToonHullPass&) = delete;
  void operator=(const vtkToonHullPass&) = delete;
};

#endif
