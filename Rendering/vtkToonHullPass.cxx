// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonHullPass.h"

#include "vtkObjectFactory.h"
#include "vtkShaderProgram.h"

#include "vtkToonHullDec.h"
#include "vtkToonHullImpl.h"

vtkStandardNewMacro(vtkToonHullPass);

namespace
{
// Names shared with glsl/vtkToonHullDec.glsl.
constexpr const char* ThicknessUniform = "toonHullThickness";
constexpr const char* ViewportUniform = "toonHullViewport";
constexpr const char* DepthShiftUniform = "toonHullDepthShift";
// VTK's tags in vtkPolyDataVS.glsl.
constexpr const char* DeclarationTag = "//VTK::CustomUniforms::Dec";
constexpr const char* PositionTag = "//VTK::PositionVC::Impl";
}

//------------------------------------------------------------------------------
bool vtkToonHullPass::PreReplaceShaderValues(std::string& vertexShader,
  std::string&,
  std::string&,
  vtkAbstractMapper*,
  vtkProp*)
{
  if (vertexShader.find(ThicknessUniform) != std::string::npos ||
    vertexShader.find(DeclarationTag) == std::string::npos ||
    vertexShader.find(PositionTag) == std::string::npos)
  {
    return true;
  }
  this->CountShaderBuild();
  // Both tags stay, after our code for the declarations and before it for the position,
  // so that VTK's own replacements still find them.
  vtkShaderProgram::Substitute(vertexShader,
    DeclarationTag,
    std::string(DeclarationTag) + "\n" + vtkToonHullDec + "\n",
    false);
  vtkShaderProgram::Substitute(
    vertexShader, PositionTag, std::string(PositionTag) + "\n" + vtkToonHullImpl + "\n", false);
  return true;
}

//------------------------------------------------------------------------------
bool vtkToonHullPass::SetShaderParameters(vtkShaderProgram* program,
  vtkAbstractMapper*,
  vtkProp*,
  vtkOpenGLVertexArrayObject*)
{
  if (program && program->IsUniformUsed(ThicknessUniform))
  {
    program->SetUniformf(ThicknessUniform, this->Thickness);
    program->SetUniform2f(ViewportUniform, this->Viewport);
    program->SetUniformf(DepthShiftUniform, this->DepthShift);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkToonHullPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Thickness: " << this->Thickness << "\n";
  os << indent << "Viewport: " << this->Viewport[0] << " x " << this->Viewport[1] << "\n";
  os << indent << "DepthShift: " << this->DepthShift << "\n";
}
