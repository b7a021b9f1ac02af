// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDistanceBinnedToonPainter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkMapper.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkToonPainterPass.h"
#include "vtkWeakPointer.h"

#include "vtkToonBandsDec.h"
#include "vtkToonBandsImpl.h"
#include "vtkToonMappingDec.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

vtkStandardNewMacro(vtkDistanceBinnedToonPainter);

namespace
{
// Uniform names shared with glsl/vtkToonBandsDec.glsl.
constexpr const char* ReferenceUniform = "toonReferenceMC";
constexpr const char* UnitLengthUniform = "toonUnitLength";
constexpr const char* MappingModeUniform = "toonMappingMode";
constexpr const char* MappingParametersUniform = "toonMappingKNearFar";
constexpr const char* MappingRangeUniform = "toonMappingRange";
constexpr const char* BandLimitsUniform = "toonBandLimits";
constexpr const char* SpecularBandsUniform = "toonSpecularBands";
constexpr const char* DrawBandCountUniform = "toonDrawBandCount";
// How many assembly levels above an actor are searched for its renderers.
constexpr int MaximumAssemblyDepth = 16;

/**
 * Calls visit(consumer) for every prop or renderer that holds `prop`, directly
 * or through assemblies: a renderer, and a vtkAssembly or vtkPropAssembly,
 * registers itself as a consumer of each prop it holds.
 */
template<typename Visit>
void VisitHolders(vtkProp* prop, Visit&& visit, int depth = 0)
{
  if (!prop || depth > MaximumAssemblyDepth)
  {
    return;
  }
  for (int i = 0; i < prop->GetNumberOfConsumers(); ++i)
  {
    vtkObject* consumer = prop->GetConsumer(i);
    visit(consumer);
    if (vtkProp* holder = vtkProp::SafeDownCast(consumer))
    {
      VisitHolders(holder, visit, depth + 1);
    }
  }
}

/**
 * The renderer `wanted` (nullptr: the first one) holding `prop`, directly or through
 * assemblies, and the matrix a draw there gives the prop (the assemblies' matrices times its
 * own). nullptr when no such renderer holds it.
 */
vtkRenderer* FindHolder(vtkProp3D* prop, vtkRenderer* wanted, vtkMatrix4x4* matrix, int depth = 0)
{
  if (!prop || depth > MaximumAssemblyDepth)
  {
    return nullptr;
  }
  for (int i = 0; i < prop->GetNumberOfConsumers(); ++i)
  {
    vtkObject* consumer = prop->GetConsumer(i);
    if (vtkRenderer* renderer = vtkRenderer::SafeDownCast(consumer))
    {
      if (!wanted || renderer == wanted)
      {
        matrix->DeepCopy(prop->GetMatrix());
        return renderer;
      }
    }
    else if (vtkRenderer* renderer =
               FindHolder(vtkProp3D::SafeDownCast(consumer), wanted, matrix, depth + 1))
    {
      vtkMatrix4x4::Multiply4x4(matrix, prop->GetMatrix(), matrix);
      return renderer;
    }
  }
  return nullptr;
}

/**
 * The point in the coordinates the mapper's vertex buffer holds: the mapper may store
 * coordinates shifted and scaled (VTK's VBO shift-scale for data far from the origin) and
 * folds the inverse into MCVCMatrix.
 */
void ToVertexBufferCoordinates(vtkAbstractMapper* mapper, double point[3])
{
  auto* glMapper = vtkOpenGLPolyDataMapper::SafeDownCast(mapper);
  vtkOpenGLVertexBufferObjectGroup* vbos = glMapper ? glMapper->GetVBOs() : nullptr;
  vtkOpenGLVertexBufferObject* vbo = vbos ? vbos->GetVBO("vertexMC") : nullptr;
  if (!vbo || !vbo->GetCoordShiftAndScaleEnabled())
  {
    return;
  }
  const std::vector<double>& shift = vbo->GetShift();
  const std::vector<double>& scale = vbo->GetScale();
  for (size_t i = 0; i < 3 && i < shift.size() && i < scale.size(); ++i)
  {
    point[i] = (point[i] - shift[i]) * scale[i];
  }
}
}

struct vtkDistanceBinnedToonPainter::Internals
{
  struct AttachedActor
  {
    vtkWeakPointer<vtkActor> Actor;
    vtkSmartPointer<vtkToonPainterPass> Pass;
    unsigned long DeleteTag = 0;
    unsigned long ModifiedTag = 0;
    // Assemblies holding the actor, whose property keys carry the pass too:
    // vtkAssembly hands its own keys to its parts before drawing them.
    std::vector<vtkWeakPointer<vtkProp>> Assemblies;

    // The reference point (model coordinates) and unit length of the last draw, and what
    // they were computed from. A camera move changes none of it, so a draw mostly reads them
    // instead of asking the mapper for its bounds, which runs the mapper's pipeline once
    // more per draw (with 1,000 small actors, a quarter of the painter's own host work).
    vtkToonDistanceReference* DrawReference = nullptr; // compared only
    vtkMTimeType DrawReferenceTime = 0;
    vtkDataObject* DrawInput = nullptr; // compared only
    vtkMTimeType DrawInputTime = 0;
    vtkMTimeType DrawMatrixTime = 0;
    double DrawPoint[3] = { 0.0, 0.0, 0.0 };
    double DrawUnitLength = 1.0;
  };

  std::map<vtkActor*, AttachedActor> Actors;
  // The shader builds counted by the passes of actors no longer attached.
  int DetachedShaderBuilds = 0;
  // Set once the painter has warned about a lit shader it could not band.
  bool WarnedUnknownLightCode = false;

  // Stops an actor's pass serving the painter, keeping the count of its builds.
  void ReleasePass(AttachedActor& attached)
  {
    this->DetachedShaderBuilds += attached.Pass->GetShaderBuildCount();
    for (vtkProp* assembly : attached.Assemblies)
    {
      attached.Pass->RemoveFrom(assembly);
    }
    attached.Pass->Painter = nullptr;
    attached.Pass->Actor = nullptr;
  }

  void ForgetActor(vtkActor* actor) { this->Actors.erase(actor); }
};

//------------------------------------------------------------------------------
vtkDistanceBinnedToonPainter::vtkDistanceBinnedToonPainter()
  : BandMapping(vtkSmartPointer<vtkToonDistanceMapping>::New())
  , DistanceReference(vtkSmartPointer<vtkToonDistanceReference>::New())
  , Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkDistanceBinnedToonPainter::~vtkDistanceBinnedToonPainter()
{
  this->DetachAll();
}

//------------------------------------------------------------------------------
bool vtkDistanceBinnedToonPainter::Attach(vtkActor* actor)
{
  if (!actor)
  {
    vtkErrorMacro("Attach: no actor given.");
    return false;
  }
  if (this->IsAttached(actor))
  {
    vtkWarningMacro("Attach: actor " << actor << " is already attached; nothing changed.");
    return true;
  }
  vtkMapper* mapper = actor->GetMapper();
  if (!mapper)
  {
    vtkErrorMacro("Attach: actor " << actor << " has no mapper; give it one before attaching.");
    return false;
  }
  if (!vtkOpenGLPolyDataMapper::SafeDownCast(mapper))
  {
    vtkErrorMacro("Attach: the actor's mapper is a "
      << mapper->GetClassName()
      << ", not a vtkOpenGLPolyDataMapper (vtkPolyDataMapper or vtkCompositePolyDataMapper2 "
         "with the OpenGL2 rendering module initialized).");
    return false;
  }
  Internals::AttachedActor attached;
  attached.Actor = actor;
  attached.Pass = vtkSmartPointer<vtkToonPainterPass>::New();
  attached.Pass->Painter = this;
  attached.Pass->Actor = actor;
  attached.Pass->InstallOn(actor);
  attached.DeleteTag = actor->AddObserver(
    vtkCommand::DeleteEvent, this, &vtkDistanceBinnedToonPainter::OnActorDeleted);
  // vtkAssembly replaces a part's property keys with its own right before drawing it, which
  // modifies the part: the pass then goes on the new keys before the draw.
  attached.ModifiedTag = actor->AddObserver(
    vtkCommand::ModifiedEvent, this, &vtkDistanceBinnedToonPainter::OnActorModified);
  this->Internal->Actors[actor] = attached;
  this->CoverHolders(actor);
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
void vtkDistanceBinnedToonPainter::Detach(vtkActor* actor)
{
  auto found = this->Internal->Actors.find(actor);
  if (found == this->Internal->Actors.end())
  {
    return;
  }
  Internals::AttachedActor& attached = found->second;
  if (vtkActor* live = attached.Actor)
  {
    live->RemoveObserver(attached.DeleteTag);
    live->RemoveObserver(attached.ModifiedTag);
    attached.Pass->RemoveFrom(live);
  }
  this->Internal->ReleasePass(attached);
  this->Internal->ForgetActor(actor);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkDistanceBinnedToonPainter::DetachAll()
{
  while (!this->Internal->Actors.empty())
  {
    this->Detach(this->Internal->Actors.begin()->first);
  }
}

//------------------------------------------------------------------------------
bool vtkDistanceBinnedToonPainter::IsAttached(vtkActor* actor) const
{
  return actor && this->Internal->Actors.count(actor) > 0;
}

//------------------------------------------------------------------------------
int vtkDistanceBinnedToonPainter::GetNumberOfAttachedActors() const
{
  return static_cast<int>(this->Internal->Actors.size());
}

//------------------------------------------------------------------------------
void vtkDistanceBinnedToonPainter::OnActorDeleted(vtkObject* caller, unsigned long, void*)
{
  // The actor is going away together with its property keys (which would release the pass
  // too); taken off them now, the pass is done with before the painter forgets it.
  auto* actor = static_cast<vtkActor*>(caller);
  auto found = this->Internal->Actors.find(actor);
  if (found != this->Internal->Actors.end())
  {
    found->second.Pass->RemoveFrom(actor);
    this->Internal->ReleasePass(found->second);
  }
  this->Internal->ForgetActor(actor);
}

//------------------------------------------------------------------------------
void vtkDistanceBinnedToonPainter::OnActorModified(vtkObject* caller, unsigned long, void*)
{
  auto* actor = static_cast<vtkActor*>(caller);
  auto found = this->Internal->Actors.find(actor);
  if (found != this->Internal->Actors.end())
  {
    found->second.Pass->InstallOn(actor); // does nothing when the keys still hold it
    this->CoverHolders(actor);
  }
}

//------------------------------------------------------------------------------
void vtkDistanceBinnedToonPainter::CoverHolders(vtkActor* actor)
{
  // Puts the actor's pass on the keys of the assemblies holding it, taking it off those
  // that no longer do.
  auto found = this->Internal->Actors.find(actor);
  if (found == this->Internal->Actors.end() || !found->second.Actor)
  {
    return;
  }
  Internals::AttachedActor& attached = found->second;
  std::vector<vtkWeakPointer<vtkProp>> holding;
  VisitHolders(actor,
    [&](vtkObject* holder)
    {
      if (vtkProp* assembly = vtkProp::SafeDownCast(holder))
      {
        attached.Pass->InstallOn(assembly); // once per key object
        holding.emplace_back(assembly);
      }
    });
  for (vtkProp* assembly : attached.Assemblies)
  {
    if (assembly && std::find(holding.begin(), holding.end(), assembly) == holding.end())
    {
      attached.Pass->RemoveFrom(assembly);
    }
  }
  attached.Assemblies = std::move(holding);
}

//------------------------------------------------------------------------------
double vtkDistanceBinnedToonPainter::ComputeBandCount(double distance) const
{
  double bands = this->SmoothTransitions ? this->BandMapping->Evaluate(distance)
                                         : this->BandMapping->Quantize(distance);
  if (!std::isfinite(bands))
  {
    bands = MinimumBandCount;
  }
  bands = std::min<double>(MaximumBandCount, std::max<double>(MinimumBandCount, bands));
  return this->SmoothTransitions ? bands : std::round(bands);
}

//------------------------------------------------------------------------------
int vtkDistanceBinnedToonPainter::GetShaderBuildCount()
{
  int builds = this->Internal->DetachedShaderBuilds;
  for (const auto& attached : this->Internal->Actors)
  {
    builds += attached.second.Pass->GetShaderBuildCount();
  }
  return builds;
}

//------------------------------------------------------------------------------
vtkRenderer* vtkDistanceBinnedToonPainter::GetOnlyRenderer(vtkActor* actor) const
{
  vtkRenderer* found = nullptr;
  bool several = false;
  VisitHolders(actor,
    [&](vtkObject* holder)
    {
      if (vtkRenderer* renderer = vtkRenderer::SafeDownCast(holder))
      {
        several = several || (found && found != renderer);
        found = renderer;
      }
    });
  return several ? nullptr : found;
}

//------------------------------------------------------------------------------
int vtkDistanceBinnedToonPainter::GetShaderForm(vtkActor* actor) const
{
  return (this->GetOnlyRenderer(actor) ? DrawBandCountForm : 0) |
    (this->SmoothTransitions ? SmoothTransitionsForm : 0) |
    (this->QuantizeSpecular ? QuantizeSpecularForm : 0);
}

//------------------------------------------------------------------------------
bool vtkDistanceBinnedToonPainter::InjectShaderCode(std::string& vertexShader,
  const std::string& geometryShader,
  std::string& fragmentShader,
  int form)
{
  // Only VTK's Blinn-Phong style light code leaves `diffuse` and `specular`
  // behind; unlit fragments (complexity 0, value passes) and PBR stay as VTK
  // writes them. A lit shader computes a view-space normal; unlit ones do not.
  // (`vec3 diffuseColor` and `vec3 specularColor` are declared in every lit
  // shader, so the locals are looked for with their initialisation.)
  if (fragmentShader.find("toonBandCount") != std::string::npos)
  {
    return false; // banded already
  }
  const bool lit = fragmentShader.find("normalVCVSOutput") != std::string::npos;
  const bool pbr = fragmentShader.find("F_Schlick") != std::string::npos;
  if (!lit || pbr)
  {
    return false;
  }
  const std::string::size_type mainAt = fragmentShader.find("void main()");
  if (fragmentShader.find("vec3 diffuse =") == std::string::npos ||
    fragmentShader.find("vec3 specular =") == std::string::npos ||
    fragmentShader.find("//VTK::Light::Impl") == std::string::npos || mainAt == std::string::npos)
  {
    if (!this->Internal->WarnedUnknownLightCode)
    {
      this->Internal->WarnedUnknownLightCode = true;
      vtkWarningMacro("This VTK's lit fragment shader lacks what the cel shading reads (the "
                      "`vec3 diffuse` and `vec3 specular` light sums before //VTK::Light::Impl); "
                      "its actors are drawn with VTK's own smooth lighting.");
    }
    return false;
  }
  // The switches that select code (see glsl/vtkToonBandsDec.glsl).
  std::string bands;
  if (form & SmoothTransitionsForm)
  {
    bands += "#define TOON_SMOOTH_TRANSITIONS\n";
  }
  if (form & QuantizeSpecularForm)
  {
    bands += "#define TOON_QUANTIZE_SPECULAR\n";
  }
  bands += vtkToonBandsDec;
  // The mapping's GLSL is shared with vtkToonScreenOutlinePass.
  vtkShaderProgram::Substitute(bands, "//TOON::Mapping::Dec", vtkToonMappingDec);
  // The band count is the same for the whole draw: it is computed once per vertex rather
  // than once per fragment where the vertex shader's outputs reach the fragment shader
  // directly (no geometry shader). Measured with toon-bench on llvmpipe (docs/benchmarks.md),
  // computed per fragment it cost 15 to 25% of a frame.
  const std::string::size_type vertexMainAt = vertexShader.find("void main()");
  const std::string::size_type vertexBodyAt =
    vertexMainAt == std::string::npos ? vertexMainAt : vertexShader.find('{', vertexMainAt);
  const bool perVertex = geometryShader.empty() && vertexBodyAt != std::string::npos &&
    vertexShader.find("toonBandCountVSOutput") == std::string::npos;
  // The band count is measured with the draw's model-view matrix, a uniform the mapper sets
  // by name; lit vertex shaders, and positional lights' fragment shaders, declare it already.
  const auto withModelView = [](const std::string& shader, const std::string& code)
  {
    return shader.find("uniform mat4 MCVCMatrix") == std::string::npos
      ? "uniform mat4 MCVCMatrix;\n" + code
      : code;
  };
  std::string declarations;
  if (form & DrawBandCountForm)
  {
    declarations = "#define TOON_BAND_COUNT_FROM_PAINTER\n" + bands;
  }
  else if (perVertex)
  {
    vertexShader.insert(vertexBodyAt + 1, "\n  toonBandCountVSOutput = toonBandCount();\n");
    vertexShader.insert(vertexMainAt,
      withModelView(vertexShader, "#define TOON_BAND_COUNT_IN_VERTEX_SHADER\n" + bands) + "\n");
    declarations = "#define TOON_BAND_COUNT_FROM_VERTEX_SHADER\n" + bands;
  }
  else
  {
    declarations = withModelView(fragmentShader, bands);
  }
  fragmentShader.insert(mainAt, declarations + "\n");
  // Keep the tag so that later replacements still find it.
  vtkShaderProgram::Substitute(fragmentShader,
    "//VTK::Light::Impl",
    std::string(vtkToonBandsImpl) + "\n  //VTK::Light::Impl",
    false);
  return true;
}

//------------------------------------------------------------------------------
void vtkDistanceBinnedToonPainter::SetDrawUniforms(
  vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkActor* actor)
{
  const bool drawBandCount = program->IsUniformUsed(DrawBandCountUniform);
  if (!drawBandCount && !program->IsUniformUsed(ReferenceUniform))
  {
    return;
  }
  auto found = this->Internal->Actors.find(actor);
  if (found == this->Internal->Actors.end())
  {
    return;
  }
  Internals::AttachedActor& attached = found->second;
  // The mapper brought its input up to date for this draw: its data object's time says
  // whether the bounds may have changed, without running the pipeline again.
  vtkMapper* actorMapper = actor->GetMapper();
  vtkDataObject* input = actorMapper && actorMapper->GetNumberOfInputConnections(0) > 0
    ? actorMapper->GetInputDataObject(0, 0)
    : nullptr;
  vtkToonDistanceReference* distanceReference = this->DistanceReference;
  const vtkMTimeType matrixTime = actor->GetMatrix()->GetMTime();
  if (!input || input != attached.DrawInput || input->GetMTime() != attached.DrawInputTime ||
    distanceReference != attached.DrawReference ||
    distanceReference->GetMTime() != attached.DrawReferenceTime ||
    matrixTime != attached.DrawMatrixTime)
  {
    distanceReference->GetModelPoint(actor, attached.DrawPoint);
    attached.DrawUnitLength = distanceReference->GetUnitLength(actor);
    attached.DrawInput = input;
    attached.DrawInputTime = input ? input->GetMTime() : 0;
    attached.DrawReference = distanceReference;
    attached.DrawReferenceTime = distanceReference->GetMTime();
    attached.DrawMatrixTime = matrixTime;
  }
  if (program->IsUniformUsed(SpecularBandsUniform))
  {
    program->SetUniformf(SpecularBandsUniform, static_cast<float>(this->SpecularBands));
  }
  if (drawBandCount)
  {
    // The one renderer holding the actor draws it now, with its active camera; the actor's
    // matrix is the one this draw uses (an assembly sets its parts' before drawing them).
    vtkRenderer* renderer = this->GetOnlyRenderer(actor);
    vtkCamera* camera =
      renderer && renderer->IsActiveCameraCreated() ? renderer->GetActiveCamera() : nullptr;
    double bands = MaximumBandCount;
    if (camera)
    {
      double world[4] = { attached.DrawPoint[0], attached.DrawPoint[1], attached.DrawPoint[2],
        1.0 };
      actor->GetMatrix()->MultiplyPoint(world, world);
      for (int i = 0; i < 3; ++i)
      {
        world[i] /= world[3];
      }
      const double distance = std::sqrt(vtkMath::Distance2BetweenPoints(world,
                                camera->GetPosition())) /
        attached.DrawUnitLength;
      bands = std::isfinite(distance) ? this->ComputeBandCount(distance) : MaximumBandCount;
    }
    program->SetUniformf(DrawBandCountUniform, static_cast<float>(bands));
    return;
  }
  double reference[3] = { attached.DrawPoint[0], attached.DrawPoint[1], attached.DrawPoint[2] };
  ToVertexBufferCoordinates(mapper, reference);
  const float referenceMC[3] = { static_cast<float>(reference[0]),
    static_cast<float>(reference[1]), static_cast<float>(reference[2]) };
  vtkToonDistanceMapping* mapping = this->BandMapping;
  const float parameters[3] = { static_cast<float>(mapping->GetK()),
    static_cast<float>(mapping->GetNearDistance()), static_cast<float>(mapping->GetFarDistance()) };
  const float range[2] = { static_cast<float>(mapping->GetMinimum()),
    static_cast<float>(mapping->GetMaximum()) };
  const float limits[2] = { static_cast<float>(MinimumBandCount),
    static_cast<float>(MaximumBandCount) };
  program->SetUniform3f(ReferenceUniform, referenceMC);
  program->SetUniformf(UnitLengthUniform, static_cast<float>(attached.DrawUnitLength));
  program->SetUniformi(MappingModeUniform, mapping->GetMode());
  program->SetUniform3f(MappingParametersUniform, parameters);
  program->SetUniform2f(MappingRangeUniform, range);
  program->SetUniform2f(BandLimitsUniform, limits);
}

//------------------------------------------------------------------------------
double vtkDistanceBinnedToonPainter::GetDistance(vtkActor* actor, vtkRenderer* renderer)
{
  if (!this->IsAttached(actor))
  {
    return -1.0;
  }
  vtkNew<vtkMatrix4x4> matrix;
  vtkRenderer* holder = FindHolder(actor, renderer, matrix);
  if (!holder && renderer)
  {
    holder = renderer; // not held by it: the actor as it stands
    matrix->DeepCopy(actor->GetMatrix());
  }
  if (!holder)
  {
    return -1.0;
  }
  const double distance =
    this->DistanceReference->ComputeDistance(actor, matrix, holder->GetActiveCamera());
  return std::isfinite(distance) ? distance : -1.0;
}

//------------------------------------------------------------------------------
double vtkDistanceBinnedToonPainter::GetBandCount(vtkActor* actor, vtkRenderer* renderer)
{
  const double distance = this->GetDistance(actor, renderer);
  return distance < 0.0 ? -1.0 : this->ComputeBandCount(distance);
}

//------------------------------------------------------------------------------
vtkToonDistanceReference* vtkDistanceBinnedToonPainter::GetDistanceReference()
{
  return this->DistanceReference;
}

//------------------------------------------------------------------------------
void vtkDistanceBinnedToonPainter::SetDistanceReference(vtkToonDistanceReference* reference)
{
  if (!reference)
  {
    vtkErrorMacro("SetDistanceReference: a painter needs a reference; nullptr refused.");
    return;
  }
  if (reference != this->DistanceReference)
  {
    this->DistanceReference = reference;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkToonDistanceMapping* vtkDistanceBinnedToonPainter::GetBandMapping()
{
  return this->BandMapping;
}

//------------------------------------------------------------------------------
void vtkDistanceBinnedToonPainter::SetBandMapping(vtkToonDistanceMapping* mapping)
{
  if (!mapping)
  {
    vtkErrorMacro("SetBandMapping: a painter needs a mapping; nullptr refused.");
    return;
  }
  if (mapping != this->BandMapping)
  {
    this->BandMapping = mapping;
    this->Modified();
  }
}

namespace
{
int ClampWithWarning(vtkObject* self, const char* what, int value, int lo, int hi)
{
  if (value < lo || value > hi)
  {
    const int clamped = std::min(hi, std::max(lo, value));
    vtkWarningWithObjectMacro(self,
      << what << " " << value << " is outside [" << lo << ", " << hi << "]; clamped to " << clamped
      << ".");
    return clamped;
  }
  return value;
}
}

//------------------------------------------------------------------------------
void vtkDistanceBinnedToonPainter::SetMinimumBands(int bands)
{
  this->BandMapping->SetMinimum(
    ClampWithWarning(this, "MinimumBands", bands, MinimumBandCount, MaximumBandCount));
}

//------------------------------------------------------------------------------
void vtkDistanceBinnedToonPainter::SetMaximumBands(int bands)
{
  this->BandMapping->SetMaximum(
    ClampWithWarning(this, "MaximumBands", bands, MinimumBandCount, MaximumBandCount));
}

//------------------------------------------------------------------------------
void vtkDistanceBinnedToonPainter::SetSpecularBands(int bands)
{
  bands =
    ClampWithWarning(this, "SpecularBands", bands, MinimumSpecularBands, MaximumSpecularBands);
  if (bands != this->SpecularBands)
  {
    this->SpecularBands = bands;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkDistanceBinnedToonPainter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BandMapping:\n";
  this->BandMapping->PrintSelf(os, indent.GetNextIndent());
  os << indent << "DistanceReference:\n";
  this->DistanceReference->PrintSelf(os, indent.GetNextIndent());
  os << indent << "SmoothTransitions: " << this->SmoothTransitions << "\n";
  os << indent << "QuantizeSpecular: " << this->QuantizeSpecular << "\n";
  os << indent << "SpecularBands: " << this->SpecularBands << "\n";
  os << indent << "ShaderBuildCount: " << this->GetShaderBuildCount() << "\n";
  os << indent << "AttachedActors: " << this->Internal->Actors.size() << "\n";
}
