// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonSilhouettePass.h"

#include "vtkObjectFactory.h"
#include "vtkShaderProgram.h"

#include "vtkToonLineCoverageDec.h"
#include "vtkToonLineCoverageImpl.h"
#include "vtkToonLineGS.h"
#include "vtkToonSilhouetteDec.h"
#include "vtkToonSilhouetteImpl.h"

vtkStandardNewMacro(vtkToonSilhouettePass);

namespace
{
// Names shared with glsl/vtkToonLineGS.glsl, vtkToonLineCoverage*.glsl and
// vtkToonSilhouette*.glsl.
constexpr const char* WidthUniform = "toonLineWidth";
constexpr const char* ViewportUniform = "toonLineViewport";
constexpr const char* AcrossVarying = "toonLineAcross";
constexpr const char* CapsTag = "//TOON::LineCaps::Dec";
// VTK's tags in vtkPolyDataVS.glsl and vtkPolyDataFS.glsl.
constexpr const char* DeclarationTag = "//VTK::CustomUniforms::Dec";
constexpr const char* PositionTag = "//VTK::PositionVC::Impl";
// The last colour code before VTK discards fragments of alpha 0.
constexpr const char* ColourTag = "//VTK::TCoord::Impl";

// Puts `code` after `tag`, keeping the tag for later replacements.
void InsertAfter(std::string& source, const char* tag, const std::string& code)
{
  vtkShaderProgram::Substitute(source, tag, std::string(tag) + "\n" + code + "\n", false);
}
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
bool vtkToonSilhouettePass::ReplaceLineShaders(std::string& vertexShader,
  std::string& geometryShader,
  std::string& fragmentShader,
  bool caps,
  bool shiftDeclarations)
{
  if (geometryShader.find(AcrossVarying) != std::string::npos ||
    vertexShader.find(DeclarationTag) == std::string::npos ||
    vertexShader.find(PositionTag) == std::string::npos ||
    fragmentShader.find(DeclarationTag) == std::string::npos ||
    fragmentShader.find(ColourTag) == std::string::npos)
  {
    return false;
  }
  // The lines' own geometry shader, whatever VTK chose (none, or its wide lines when the
  // property's width is above 1): VTK fills its tags next, as for its own.
  geometryShader = vtkToonLineGS;
  vtkShaderProgram::Substitute(geometryShader,
    CapsTag,
    std::string("const bool toonLineCaps = ") + (caps ? "true" : "false") + ";",
    false);
  InsertAfter(fragmentShader, DeclarationTag, vtkToonLineCoverageDec);
  InsertAfter(fragmentShader, ColourTag, vtkToonLineCoverageImpl);
  if (shiftDeclarations)
  {
    InsertAfter(vertexShader, DeclarationTag, vtkToonSilhouetteDec);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkToonSilhouettePass::PreReplaceShaderValues(std::string& vertexShader,
  std::string& geometryShader,
  std::string& fragmentShader,
  vtkAbstractMapper* mapper,
  vtkProp*)
{
  const bool silhouette = mapper == this->Mapper;
  if (!mapper || !this->LineMappers.count(mapper) ||
    !ReplaceLineShaders(vertexShader, geometryShader, fragmentShader, !silhouette, silhouette))
  {
    return true;
  }
  this->CountShaderBuild();
  if (silhouette)
  {
    // After VTK's position tag, which stays for its own replacements.
    InsertAfter(vertexShader, PositionTag, vtkToonSilhouetteImpl);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkToonSilhouettePass::SetShaderParameters(vtkShaderProgram* program,
  vtkAbstractMapper* mapper,
  vtkProp*,
  vtkOpenGLVertexArrayObject*)
{
  if (program && this->LineMappers.count(mapper) && program->IsUniformUsed(WidthUniform))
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
