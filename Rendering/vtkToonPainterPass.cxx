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
  if (!this->Painter || prop != this->Actor)
  {
    return true;
  }
  const int form = this->Painter->GetShaderForm(this->Actor);
  if (this->Painter->InjectShaderCode(vertexShader, geometryShader, fragmentShader, form))
  {
    this->CountShaderBuild();
  }
  this->BuiltForm = form;
  return true;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkToonPainterPass::GetShaderStageMTime()
{
  // Asked by the mapper before each draw, which rebuilds its shaders when this time is
  // newer than their source.
  if (this->Painter && this->Actor && this->BuiltForm != NotBuilt &&
    this->Painter->GetShaderForm(this->Actor) != this->BuiltForm)
  {
    this->BuiltForm = NotBuilt; // one rebuild
    this->FormTime.Modified();
  }
  return this->FormTime.GetMTime();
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
