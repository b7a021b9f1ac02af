// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonGPUSilhouetteMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkRenderer.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtkToonEdgeSegmentFilter.h"
#include "vtkToonSilhouettePass.h"

#include "vtkToonGPUSilhouetteDec.h"
#include "vtkToonGPUSilhouetteImpl.h"

#include <chrono>
#include <cmath>

// What a draw costs the host here: SetMapperShaderParameters() takes the camera into the
// input's coordinates (one 4x4 inverse, two points) and sets seven uniforms; nothing else of
// ours runs. Culled edges are moved outside clip space in the vertex shader, where OpenGL clips
// them away whole; the kept ones are widened by the outline lines' own geometry shader
// (vtkToonSilhouettePass::ReplaceLineShaders), as the CPU kind's are.

vtkStandardNewMacro(vtkToonGPUSilhouetteMapper);

namespace
{
// Names shared with glsl/vtkToonGPUSilhouetteDec.glsl.
constexpr const char* NormalAAttribute = "toonEdgeNormalA";
constexpr const char* NormalBAttribute = "toonEdgeNormalB";
constexpr const char* FlagsAttribute = "toonEdgeFlags";
constexpr const char* ViewUniform = "toonEdgeViewMC";
constexpr const char* ParallelUniform = "toonEdgeParallel";
constexpr const char* KindsUniform = "toonEdgeKinds";
constexpr const char* CreaseUniform = "toonEdgeCreaseCos";
// Names shared with glsl/vtkToonSilhouetteDec.glsl.
constexpr const char* WidthUniform = "toonLineWidth";
constexpr const char* ViewportUniform = "toonLineViewport";
// VTK's tags in vtkPolyDataVS.glsl.
constexpr const char* DeclarationTag = "//VTK::CustomUniforms::Dec";
constexpr const char* PositionTag = "//VTK::PositionVC::Impl";
// The bits of toonEdgeKinds.
constexpr int SilhouetteBit = 1;
constexpr int CreaseBit = 2;
constexpr int BorderBit = 4;
}

//------------------------------------------------------------------------------
vtkToonGPUSilhouetteMapper::vtkToonGPUSilhouetteMapper()
{
  const std::pair<const char*, const char*> attributes[] = {
    { vtkToonSilhouettePass::GetOtherEndAttributeName(),
      vtkToonEdgeSegmentFilter::GetOtherEndArrayName() },
    { vtkToonSilhouettePass::GetOutwardAttributeName(),
      vtkToonEdgeSegmentFilter::GetOutwardArrayName() },
    { NormalAAttribute, vtkToonEdgeSegmentFilter::GetNormalAArrayName() },
    { NormalBAttribute, vtkToonEdgeSegmentFilter::GetNormalBArrayName() },
    { FlagsAttribute, vtkToonEdgeSegmentFilter::GetFlagsArrayName() },
  };
  for (const auto& attribute : attributes)
  {
    this->MapDataArrayToVertexAttribute(
      attribute.first, attribute.second, vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
  }
  this->ScalarVisibilityOff();
  this->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
}

//------------------------------------------------------------------------------
void vtkToonGPUSilhouetteMapper::SetEdgeKinds(bool silhouettes, bool creases, bool borders)
{
  this->EdgeKinds =
    (silhouettes ? SilhouetteBit : 0) | (creases ? CreaseBit : 0) | (borders ? BorderBit : 0);
}

//------------------------------------------------------------------------------
void vtkToonGPUSilhouetteMapper::SetLineWidthAndViewport(float width, const int viewport[2])
{
  this->Width = width;
  this->Viewport[0] = static_cast<float>(viewport[0]);
  this->Viewport[1] = static_cast<float>(viewport[1]);
}

//------------------------------------------------------------------------------
void vtkToonGPUSilhouetteMapper::ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders,
  vtkRenderer* ren,
  vtkActor* act)
{
  std::string vertexShader = shaders[vtkShader::Vertex]->GetSource();
  std::string geometryShader = shaders[vtkShader::Geometry]->GetSource();
  std::string fragmentShader = shaders[vtkShader::Fragment]->GetSource();
  // The lines drawn as the CPU kind's are, without the geometry shader's caps: the vertex
  // shader lengthens the kept segments itself (glsl/vtkToonGPUSilhouetteImpl.glsl).
  if (vtkToonSilhouettePass::ReplaceLineShaders(
        vertexShader, geometryShader, fragmentShader, false, true))
  {
    ++this->ShaderBuildCount;
    // VTK's tags stay, before our code, so that VTK's own replacements still find them (and
    // put the position code before ours).
    vtkShaderProgram::Substitute(vertexShader,
      DeclarationTag,
      std::string(DeclarationTag) + "\n" + vtkToonGPUSilhouetteDec + "\n",
      false);
    vtkShaderProgram::Substitute(vertexShader,
      PositionTag,
      std::string(PositionTag) + "\n" + vtkToonGPUSilhouetteImpl + "\n",
      false);
    shaders[vtkShader::Vertex]->SetSource(vertexShader);
    shaders[vtkShader::Geometry]->SetSource(geometryShader);
    shaders[vtkShader::Fragment]->SetSource(fragmentShader);
  }
  this->Superclass::ReplaceShaderValues(shaders, ren, act);
}

//------------------------------------------------------------------------------
void vtkToonGPUSilhouetteMapper::SetMapperShaderParameters(vtkOpenGLHelper& cellBO,
  vtkRenderer* ren,
  vtkActor* act)
{
  this->Superclass::SetMapperShaderParameters(cellBO, ren, act);
  vtkShaderProgram* program = cellBO.Program;
  if (!program || !program->IsUniformUsed(KindsUniform))
  {
    return;
  }
  // The camera in the input's coordinates, as vtkPolyDataSilhouette takes it.
  vtkCamera* camera = ren->GetActiveCamera();
  double position[4] = { 0.0, 0.0, 0.0, 1.0 };
  double focal[4] = { 0.0, 0.0, 0.0, 1.0 };
  camera->GetPosition(position);
  camera->GetFocalPoint(focal);
  double inverse[16];
  vtkMatrix4x4::Invert(act->GetMatrix()->GetData(), inverse);
  vtkMatrix4x4::MultiplyPoint(inverse, position, position);
  vtkMatrix4x4::MultiplyPoint(inverse, focal, focal);
  for (int c = 0; c < 3; ++c)
  {
    position[c] /= position[3];
    focal[c] /= focal[3];
  }
  const bool parallel = camera->GetParallelProjection() != 0;
  float view[3];
  for (int c = 0; c < 3; ++c)
  {
    view[c] = static_cast<float>(parallel ? focal[c] - position[c] : position[c]);
  }
  program->SetUniform3f(ViewUniform, view);
  program->SetUniformi(ParallelUniform, parallel ? 1 : 0);
  program->SetUniformi(KindsUniform, this->EdgeKinds);
  program->SetUniformf(
    CreaseUniform, static_cast<float>(std::cos(vtkMath::RadiansFromDegrees(this->FeatureAngle))));
  program->SetUniformf(WidthUniform, this->Width);
  program->SetUniform2f(ViewportUniform, this->Viewport);
}

//------------------------------------------------------------------------------
void vtkToonGPUSilhouetteMapper::BuildBufferObjects(vtkRenderer* ren, vtkActor* act)
{
  ++this->BufferBuildCount;
  this->Superclass::BuildBufferObjects(ren, act);
}

//------------------------------------------------------------------------------
void vtkToonGPUSilhouetteMapper::RenderPieceDraw(vtkRenderer* ren, vtkActor* act)
{
  const auto start = std::chrono::steady_clock::now();
  this->Superclass::RenderPieceDraw(ren, act);
  this->LastDrawSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

//------------------------------------------------------------------------------
void vtkToonGPUSilhouetteMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "EdgeKinds: " << this->EdgeKinds << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "BufferBuildCount: " << this->BufferBuildCount << "\n";
  os << indent << "ShaderBuildCount: " << this->ShaderBuildCount << "\n";
}
