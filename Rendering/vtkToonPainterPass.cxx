// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonPainterPass.h"

#include "vtkActor.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkToonPainterPass);

//------------------------------------------------------------------------------
bool vtkToonPainterPass::PostReplaceShaderValues(std::string& vertexShader,
  std::string& geometryShader,
  std::string& fragmentShader,
  vtkAbstractMapper*,
  vtkProp* prop)
{
  if (this->Painter && prop == this->Actor &&
    this->Painter->InjectShaderCode(vertexShader, geometryShader, fragmentShader))
  {
    this->CountShaderBuild();
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkToonPainterPass::SetShaderParameters(vtkShaderProgram* program,
  vtkAbstractMapper* mapper,
  vtkProp* prop,
  vtkOpenGLVertexArrayObject*)
{
  if (this->Painter && this->Actor && prop == this->Actor && program)
  {
    this->Painter->SetDrawUniforms(program, mapper, this->Actor);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkToonPainterPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Painter: " << this->Painter << "\n";
}
