#include "vtkDistanceBinnedToonPainter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkToonPainterPass.h"
#include "vtkWeakPointer.h"
#include "vtk_glew.h" // For GL_VIEWPORT

#include "vtkToonBandsDec.h"
#include "vtkToonBandsImpl.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkDistanceBinnedToonPainter);

namespace
{
// Uniform names shared with glsl/vtkToonBandsDec.glsl.
constexpr const char* BandsUniform = "toonBands";
constexpr const char* SpecularBandsUniform = "toonSpecularBands";
constexpr const char* QuantizeSpecularUniform = "toonQuantizeSpecular";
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

/// True when the renderer's viewport is the one OpenGL draws into now.
bool IsDrawingNow(vtkRenderer* renderer)
{
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  if (!window || !window->GetState())
  {
    return false;
  }
  int viewport[4];
  window->GetState()->vtkglGetIntegerv(GL_VIEWPORT, viewport);
  int size[2];
  int origin[2];
  renderer->GetTiledSizeAndOrigin(&size[0], &size[1], &origin[0], &origin[1]);
  return viewport[0] == origin[0] && viewport[1] == origin[1] && viewport[2] == size[0] &&
    viewport[3] == size[1];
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
  };
  struct DrawRecord
  {
    double Distance = -1.0;
    double Bands = -1.0;
  };
  struct WatchedRenderer
  {
    vtkWeakPointer<vtkRenderer> Renderer;
    unsigned long StartTag = 0;
    unsigned long EndTag = 0;
    unsigned long DeleteTag = 0;
  };

  std::map<vtkActor*, AttachedActor> Actors;
  std::map<std::pair<vtkActor*, vtkRenderer*>, DrawRecord> Draws;
  std::map<vtkActor*, vtkRenderer*> LastRenderer;
  std::map<vtkRenderer*, WatchedRenderer> Renderers;
  // The renderer between its StartEvent and EndEvent, if one of ours.
  vtkRenderer* Current = nullptr;
  // The shader builds counted by the passes of actors no longer attached.
  int DetachedShaderBuilds = 0;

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

  void ForgetActor(vtkActor* actor)
  {
    this->Actors.erase(actor);
    this->LastRenderer.erase(actor);
    for (auto it = this->Draws.begin(); it != this->Draws.end();)
    {
      it = it->first.first == actor ? this->Draws.erase(it) : std::next(it);
    }
  }

  void ForgetRenderer(vtkRenderer* renderer)
  {
    this->Renderers.erase(renderer);
    if (this->Current == renderer)
    {
      this->Current = nullptr;
    }
    for (auto it = this->Draws.begin(); it != this->Draws.end();)
    {
      it = it->first.second == renderer ? this->Draws.erase(it) : std::next(it);
    }
    for (auto& last : this->LastRenderer)
    {
      if (last.second == renderer)
      {
        last.second = nullptr;
      }
    }
  }
};

//------------------------------------------------------------------------------
vtkDistanceBinnedToonPainter::vtkDistanceBinnedToonPainter()
  : BandMapping(vtkSmartPointer<vtkToonDistanceMapping>::New())
  , Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkDistanceBinnedToonPainter::~vtkDistanceBinnedToonPainter()
{
  this->DetachAll();
  for (auto& watched : this->Internal->Renderers)
  {
    if (vtkRenderer* renderer = watched.second.Renderer)
    {
      renderer->RemoveObserver(watched.second.StartTag);
      renderer->RemoveObserver(watched.second.EndTag);
      renderer->RemoveObserver(watched.second.DeleteTag);
    }
  }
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
  if (mapper->GetNumberOfInputConnections(0) == 0 && !mapper->GetInputDataObject(0, 0))
  {
    vtkWarningMacro("Attach: the actor's mapper has no input yet; it is shaded once it has one.");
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
  // The actor is going away together with its property keys and our pass.
  auto* actor = static_cast<vtkActor*>(caller);
  auto found = this->Internal->Actors.find(actor);
  if (found != this->Internal->Actors.end())
  {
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
void vtkDistanceBinnedToonPainter::OnRendererEvent(vtkObject* caller, unsigned long event, void*)
{
  auto* renderer = static_cast<vtkRenderer*>(caller);
  switch (event)
  {
    case vtkCommand::StartEvent:
      this->Internal->Current = renderer;
      // Actors may have joined renderers or assemblies since they were attached:
      // watching a renderer now still catches its StartEvent later in this frame.
      for (auto& attached : this->Internal->Actors)
      {
        this->CoverHolders(attached.first);
      }
      break;
    case vtkCommand::EndEvent:
      if (this->Internal->Current == renderer)
      {
        this->Internal->Current = nullptr;
      }
      break;
    case vtkCommand::DeleteEvent:
      this->Internal->ForgetRenderer(renderer);
      break;
    default:
      break;
  }
}

//------------------------------------------------------------------------------
void vtkDistanceBinnedToonPainter::CoverHolders(vtkActor* actor)
{
  // Watches the renderers holding the actor and puts its pass on the keys of the
  // assemblies holding it, taking it off those that no longer do.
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
      if (vtkRenderer* renderer = vtkRenderer::SafeDownCast(holder))
      {
        this->WatchRenderer(renderer);
      }
      else if (vtkProp* assembly = vtkProp::SafeDownCast(holder))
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
vtkRenderer* vtkDistanceBinnedToonPainter::FindRenderer(vtkActor* actor)
{
  // The renderers holding the actor, directly or through assemblies. When there
  // are several, the one drawing now is the one between its StartEvent and
  // EndEvent; failing that (not watched yet), the one whose viewport OpenGL
  // draws into.
  std::vector<vtkRenderer*> holders;
  VisitHolders(actor,
    [&](vtkObject* holder)
    {
      if (vtkRenderer* renderer = vtkRenderer::SafeDownCast(holder))
      {
        this->WatchRenderer(renderer);
        holders.push_back(renderer);
      }
    });
  vtkRenderer* current = this->Internal->Current;
  if (holders.empty() || std::find(holders.begin(), holders.end(), current) != holders.end())
  {
    return current;
  }
  if (holders.size() > 1)
  {
    for (vtkRenderer* renderer : holders)
    {
      if (IsDrawingNow(renderer))
      {
        return renderer;
      }
    }
  }
  return holders.front();
}

//------------------------------------------------------------------------------
void vtkDistanceBinnedToonPainter::WatchRenderer(vtkRenderer* renderer)
{
  if (this->Internal->Renderers.count(renderer))
  {
    return;
  }
  Internals::WatchedRenderer watched;
  watched.Renderer = renderer;
  watched.StartTag = renderer->AddObserver(
    vtkCommand::StartEvent, this, &vtkDistanceBinnedToonPainter::OnRendererEvent);
  watched.EndTag = renderer->AddObserver(
    vtkCommand::EndEvent, this, &vtkDistanceBinnedToonPainter::OnRendererEvent);
  watched.DeleteTag = renderer->AddObserver(
    vtkCommand::DeleteEvent, this, &vtkDistanceBinnedToonPainter::OnRendererEvent);
  this->Internal->Renderers[renderer] = watched;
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
void vtkDistanceBinnedToonPainter::InjectShaderCode(std::string& fragmentShader)
{
  // Only VTK's Blinn-Phong style light code leaves `diffuse` and `specular`
  // behind; unlit fragments (complexity 0, value passes) and PBR stay as VTK
  // writes them.
  // (`vec3 diffuseColor` and `vec3 specularColor` are declared in every lit
  // shader, so the locals are looked for with their initialisation.)
  const bool lit = fragmentShader.find("vec3 diffuse =") != std::string::npos &&
    fragmentShader.find("vec3 specular =") != std::string::npos;
  const bool pbr = fragmentShader.find("F_Schlick") != std::string::npos;
  const bool done = fragmentShader.find(BandsUniform) != std::string::npos;
  const std::string::size_type mainAt = fragmentShader.find("void main()");
  if (!lit || pbr || done || mainAt == std::string::npos ||
    fragmentShader.find("//VTK::Light::Impl") == std::string::npos)
  {
    return;
  }
  fragmentShader.insert(mainAt, std::string(vtkToonBandsDec) + "\n");
  // Keep the tag so that later replacements still find it.
  vtkShaderProgram::Substitute(fragmentShader,
    "//VTK::Light::Impl",
    std::string(vtkToonBandsImpl) + "\n  //VTK::Light::Impl",
    false);
}

//------------------------------------------------------------------------------
void vtkDistanceBinnedToonPainter::SetDrawUniforms(vtkShaderProgram* program, vtkActor* actor)
{
  vtkRenderer* renderer = this->FindRenderer(actor);
  const double distance = renderer ? vtkToonDistanceMapping::ComputeDistance(
                                       actor, renderer->GetActiveCamera(), this->ReferencePoint)
                                   : std::nan("");
  const double bands = this->ComputeBandCount(distance);

  Internals::DrawRecord& record = this->Internal->Draws[std::make_pair(actor, renderer)];
  record.Distance = std::isfinite(distance) ? distance : -1.0;
  record.Bands = bands;
  this->Internal->LastRenderer[actor] = renderer;

  if (program->IsUniformUsed(BandsUniform))
  {
    program->SetUniformf(BandsUniform, static_cast<float>(bands));
    program->SetUniformf(SpecularBandsUniform, static_cast<float>(this->SpecularBands));
    program->SetUniformi(QuantizeSpecularUniform, this->QuantizeSpecular ? 1 : 0);
  }
}

//------------------------------------------------------------------------------
double vtkDistanceBinnedToonPainter::GetLastDistance(vtkActor* actor, vtkRenderer* renderer) const
{
  if (!renderer)
  {
    auto last = this->Internal->LastRenderer.find(actor);
    if (last == this->Internal->LastRenderer.end())
    {
      return -1.0;
    }
    renderer = last->second;
  }
  auto found = this->Internal->Draws.find(std::make_pair(actor, renderer));
  return found == this->Internal->Draws.end() ? -1.0 : found->second.Distance;
}

//------------------------------------------------------------------------------
double vtkDistanceBinnedToonPainter::GetLastBandCount(vtkActor* actor, vtkRenderer* renderer) const
{
  if (!renderer)
  {
    auto last = this->Internal->LastRenderer.find(actor);
    if (last == this->Internal->LastRenderer.end())
    {
      return -1.0;
    }
    renderer = last->second;
  }
  auto found = this->Internal->Draws.find(std::make_pair(actor, renderer));
  return found == this->Internal->Draws.end() ? -1.0 : found->second.Bands;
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
  os << indent << "ReferencePoint: "
     << (this->ReferencePoint == vtkToonDistanceMapping::Origin ? "Origin" : "BoundsCenter")
     << "\n";
  os << indent << "SmoothTransitions: " << this->SmoothTransitions << "\n";
  os << indent << "QuantizeSpecular: " << this->QuantizeSpecular << "\n";
  os << indent << "SpecularBands: " << this->SpecularBands << "\n";
  os << indent << "ShaderBuildCount: " << this->GetShaderBuildCount() << "\n";
  os << indent << "AttachedActors: " << this->Internal->Actors.size() << "\n";
}
