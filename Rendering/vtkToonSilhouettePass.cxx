// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonSilhouettePass.h"

#include "vtkObjectFactory.h"
#include "vtkShaderProgram.h"

#include "vtkToonSilhouetteDec.h"
#include "vtkToonSilhouetteImpl.h"

vtkStandardNewMacro(vtkToonSilhouettePass);

namespace
{
// Names shared with glsl/vtkToonSilhouetteDec.glsl.
constexpr const char* WidthUniform = "toonSilhouetteWidth";
constexpr const char* ViewportUniform = "toonSilhouetteViewport";
constexpr const char* WidenerTag = "//TOON::SilhouetteWidener::Dec";
// VTK's tags in vtkPolyDataVS.glsl.
constexpr const char* DeclarationTag = "//VTK::CustomUniforms::Dec";
constexpr const char* PositionTag = "//VTK::PositionVC::Impl";
// A uniform of VTK's wide-line geometry shader (vtkPolyDataWideLineGS.glsl): present when
// VTK, not OpenGL, widens the lines.
constexpr const char* WideLineUniform = "lineWidthNVC";
}

//------------------------------------------------------------------------------
const char* vtkToonSilhouettePass::GetOtherEndAttributeName()
{
  return "toonSilhouetteOtherEndMC";
}

//------------------------------------------------------------------------------
const char* vtkToonSilhouettePass::GetBeyondAttributeName()
{
  return "toonSilhouetteBeyondMC";
}

//------------------------------------------------------------------------------
const char* vtkToonSilhouettePass::GetOutwardAttributeName()
{
  return "toonSilhouetteOutwardMC";
}

//------------------------------------------------------------------------------
std::string vtkToonSilhouettePass::MakeDeclarations(const std::string& geometryShader)
{
  std::string declarations = vtkToonSilhouetteDec;
  const bool geometry = geometryShader.find(WideLineUniform) != std::string::npos;
  vtkShaderProgram::Substitute(declarations,
    WidenerTag,
    std::string("const bool toonSilhouetteGeometryShader = ") + (geometry ? "true" : "false") + ";",
    false);
  return declarations;
}

//------------------------------------------------------------------------------
bool vtkToonSilhouettePass::PreReplaceShaderValues(std::string& vertexShader,
  std::string& geometryShader,
  std::string&,
  vtkAbstractMapper* mapper,
  vtkProp*)
{
  if (!mapper || mapper != this->Mapper || vertexShader.find(WidthUniform) != std::string::npos ||
    vertexShader.find(DeclarationTag) == std::string::npos ||
    vertexShader.find(PositionTag) == std::string::npos)
  {
    return true;
  }
  this->CountShaderBuild();
  const std::string declarations = MakeDeclarations(geometryShader);
  // Both of VTK's tags stay, after our code for the declarations and before it for the
  // position, so that VTK's own replacements still find them.
  vtkShaderProgram::Substitute(
    vertexShader, DeclarationTag, std::string(DeclarationTag) + "\n" + declarations + "\n", false);
  vtkShaderProgram::Substitute(vertexShader,
    PositionTag,
    std::string(PositionTag) + "\n" + vtkToonSilhouetteImpl + "\n",
    false);
  return true;
}

//------------------------------------------------------------------------------
bool vtkToonSilhouettePass::SetShaderParameters(vtkShaderProgram* program,
  vtkAbstractMapper*,
  vtkProp*,
  vtkOpenGLVertexArrayObject*)
{
  if (program && program->IsUniformUsed(WidthUniform))
  {
    program->SetUniformf(WidthUniform, this->Width);
    program->SetUniform2f(ViewportUniform, this->Viewport);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkToonSilhouettePass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Width: " << this->Width << "\n";
  os << indent << "Viewport: " << this->Viewport[0] << " x " << this->Viewport[1] << "\n";
}
