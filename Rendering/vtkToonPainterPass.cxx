#include "vtkToonPainterPass.h"

#include "vtkActor.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkToonPainterPass);

//------------------------------------------------------------------------------
bool vtkToonPainterPass::PostReplaceShaderValues(std::string&,
  std::string&,
  std::string& fragmentShader,
  vtkAbstractMapper*,
  vtkProp*)
{
  if (this->Painter)
  {
    this->CountShaderBuild();
    this->Painter->InjectShaderCode(fragmentShader);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkToonPainterPass::SetShaderParameters(vtkShaderProgram* program,
  vtkAbstractMapper*,
  vtkProp* prop,
  vtkOpenGLVertexArrayObject*)
{
  vtkActor* actor = vtkActor::SafeDownCast(prop);
  if (this->Painter && actor && program)
  {
    this->Painter->SetDrawUniforms(program, actor);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkToonPainterPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Painter: " << this->Painter << "\n";
}
