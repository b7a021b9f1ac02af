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
  const bool drawBandCount = this->Painter->GetOnlyRenderer(this->Actor) != nullptr;
  if (this->Painter->InjectShaderCode(vertexShader, geometryShader, fragmentShader, drawBandCount))
  {
    this->CountShaderBuild();
  }
  this->BuiltWithDrawBandCount = drawBandCount;
  this->Built = true;
  return true;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkToonPainterPass::GetShaderStageMTime()
{
  // Asked by the mapper before each draw, which rebuilds its shaders when this time is
  // newer than their source.
  if (this->Painter && this->Actor && this->Built &&
    (this->Painter->GetOnlyRenderer(this->Actor) != nullptr) != this->BuiltWithDrawBandCount)
  {
    this->Built = false; // one rebuild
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
