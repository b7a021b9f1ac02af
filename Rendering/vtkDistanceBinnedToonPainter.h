/**
 * @class   vtkDistanceBinnedToonPainter
 * @brief   Cel shades actors, with a band count chosen per actor from its camera distance.
 *
 * Attach() a vtkActor whose mapper is a standard VTK OpenGL poly-data mapper
 * (vtkPolyDataMapper, vtkCompositePolyDataMapper2); no mapper subclass is needed.
 * VTK computes its usual lighting for every light of the renderer (headlight,
 * light kit, scene lights) and every interpolation (flat, Gouraud, Phong); the
 * painter then clamps each fragment's diffuse light into N bands, and the
 * specular highlight into its own few bands (SpecularBands, default 1: a hard
 * spot). The object's colour is kept: actor colour, scalar colours through a
 * lookup table, textures and opacity all pass through, only the light is banded.
 *
 * N comes from the actor's distance to the camera, through GetBandMapping()
 * (vtkToonDistanceMapping: K / d by default, or a linear or logarithmic ramp
 * between a near and a far distance), clamped to [MinimumBandCount,
 * MaximumBandCount]. It is computed before each draw, for the renderer the
 * actor is drawn in, so the same actor shown in two renderers with different
 * cameras gets its own band count in each. With SmoothTransitions on, N is
 * fractional and the shader blends the two neighbouring band counts, so a moving
 * camera does not pop from 5 bands to 4 in one frame.
 *
 * How it hooks in: the painter puts a small vtkOpenGLRenderPass on the actor's
 * property keys (vtkOpenGLRenderPass::RenderPasses()), the mechanism VTK's own
 * passes use to change a prop's shaders. The pass adds the banding code after
 * VTK's light code when the mapper builds its shaders, and sets three uniforms
 * before every draw. Moving the camera or changing any painter or mapping setting
 * only changes uniform values; it never rebuilds a shader (GetShaderBuildCount()
 * lets a caller check).
 *
 * Parts of a vtkAssembly work too: VTK hands an assembly's property keys to its
 * parts before drawing them, so the pass is put on the keys of every assembly
 * holding the actor (found when attaching, before each render and when the
 * assembly hands the part its keys), and acts on the attached part's draws only;
 * attaching or detaching one part rebuilds the shaders of the assembly's other
 * parts once, since they share the key. The renderer drawing an actor held by
 * several renderers is the one between its StartEvent and EndEvent, or, before
 * the painter has seen it start, the one whose viewport OpenGL draws into. That
 * makes the first frame right for side-by-side renderers; for layered renderers
 * sharing one viewport, or renderers drawn through an offscreen pass, the first
 * frame of an actor the painter found no renderer for at Attach can use the
 * first renderer's camera.
 *
 * Caveats: fragments that VTK does not light (lighting off, points or lines
 * without normals, PBR interpolation) are drawn as VTK draws them. A mapper shared
 * between an attached and an unattached actor rebuilds its shaders whenever it
 * switches between them, as it does for any per-actor render pass in VTK.
 *
 * Minimal use:
 * @code
 * vtkNew<vtkDistanceBinnedToonPainter> painter;
 * painter->GetBandMapping()->SetK(30.0); // 30 / distance bands, clamped to [2, 8]
 * painter->Attach(actor);
 * renderWindow->Render();
 * painter->GetLastBandCount(actor); // the band count of that render
 * @endcode
 */
#ifndef vtkDistanceBinnedToonPainter_h
#define vtkDistanceBinnedToonPainter_h

#include "ToonVTKRenderingToonModule.h" // For export macro
#include "vtkNew.h"                     // For vtkNew
#include "vtkObject.h"
#include "vtkSmartPointer.h"        // For vtkSmartPointer
#include "vtkToonDistanceMapping.h" // For ReferencePoints

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class vtkActor;
class vtkRenderer;
class vtkShaderProgram;

class TOONVTKRENDERINGTOON_EXPORT vtkDistanceBinnedToonPainter : public vtkObject
{
public:
  static vtkDistanceBinnedToonPainter* New();
  vtkTypeMacro(vtkDistanceBinnedToonPainter, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The band counts a draw can use: [MinimumBandCount, MaximumBandCount].
  static constexpr int MinimumBandCount = 1;
  static constexpr int MaximumBandCount = 64;
  /// The range of SpecularBands.
  static constexpr int MinimumSpecularBands = 1;
  static constexpr int MaximumSpecularBands = 16;

  ///@{
  /**
   * Starts or stops cel shading an actor. Attach() needs an actor whose mapper
   * is a vtkOpenGLPolyDataMapper (vtkPolyDataMapper and
   * vtkCompositePolyDataMapper2 are); it reports an error and returns false
   * otherwise. Attaching an attached actor warns and changes nothing. An actor
   * deleted while attached is forgotten; deleting the painter detaches all.
   */
  bool Attach(vtkActor* actor);
  void Detach(vtkActor* actor);
  void DetachAll();
  bool IsAttached(vtkActor* actor) const;
  int GetNumberOfAttachedActors() const;
  ///@}

  ///@{
  /**
   * The distance-to-band-count mapping. Default: K / d with K = 20, clamped to
   * [2, 8]. Its result is clamped again to [MinimumBandCount, MaximumBandCount].
   * Several painters (or a painter and an outline) may share one mapping.
   * Setting nullptr is refused with an error.
   */
  vtkToonDistanceMapping* GetBandMapping();
  void SetBandMapping(vtkToonDistanceMapping* mapping);
  ///@}

  ///@{
  /**
   * Shorthands for GetBandMapping()->SetMinimum()/SetMaximum(). Values outside
   * [MinimumBandCount, MaximumBandCount] are clamped, with a warning.
   */
  void SetMinimumBands(int bands);
  void SetMaximumBands(int bands);
  ///@}

  ///@{
  /**
   * The point of each actor its distance is measured to:
   * vtkToonDistanceMapping::BoundsCenter (default) or ::Origin.
   */
  vtkSetClampMacro(ReferencePoint,
    int,
    vtkToonDistanceMapping::BoundsCenter,
    vtkToonDistanceMapping::Origin);
  vtkGetMacro(ReferencePoint, int);
  ///@}

  ///@{
  /**
   * Blend between neighbouring band counts as the distance changes, instead of
   * rounding the band count to an integer. Default off.
   */
  vtkSetMacro(SmoothTransitions, bool);
  vtkGetMacro(SmoothTransitions, bool);
  vtkBooleanMacro(SmoothTransitions, bool);
  ///@}

  ///@{
  /**
   * Quantize the specular highlight into SpecularBands levels. Default on; off
   * leaves VTK's smooth highlight. The highlight's strength is the actor
   * property's Specular and SpecularPower, as usual.
   */
  vtkSetMacro(QuantizeSpecular, bool);
  vtkGetMacro(QuantizeSpecular, bool);
  vtkBooleanMacro(QuantizeSpecular, bool);
  ///@}

  ///@{
  /**
   * Number of specular levels above zero. Default 1 (a hard spot); clamped to
   * [MinimumSpecularBands, MaximumSpecularBands] with a warning.
   */
  void SetSpecularBands(int bands);
  vtkGetMacro(SpecularBands, int);
  ///@}

  ///@{
  /**
   * The camera distance and band count used for an actor in its last draw, in
   * the given renderer (nullptr: the renderer it was last drawn in). Both are
   * -1 when the actor has not been drawn since it was attached. The band count
   * is an integer unless SmoothTransitions is on.
   */
  double GetLastDistance(vtkActor* actor, vtkRenderer* renderer = nullptr) const;
  double GetLastBandCount(vtkActor* actor, vtkRenderer* renderer = nullptr) const;
  ///@}

  /**
   * The band count this painter gives an actor at this distance.
   */
  double ComputeBandCount(double distance) const;

  /**
   * How many times a mapper has built shader source for an actor while it was
   * attached, over all actors this painter has shaded. It grows when a shader
   * must be built (first draw, new data layout, a changed actor property) and
   * never when only the camera or a painter setting changes.
   */
  virtual int GetShaderBuildCount();

protected:
  vtkDistanceBinnedToonPainter();
  ~vtkDistanceBinnedToonPainter() override;

private:
  vtkDistanceBinnedToonPainter(const vtkDistanceBinnedToonPainter&) = delete;
  void operator=(const vtkDistanceBinnedToonPainter&) = delete;

  friend class vtkToonPainterPass;
  // Called by the pass when a mapper builds shaders and before each draw.
  void InjectShaderCode(std::string& fragmentShader);
  void SetDrawUniforms(vtkShaderProgram* program, vtkActor* actor);
  vtkRenderer* FindRenderer(vtkActor* actor);
  void CoverHolders(vtkActor* actor);
  void WatchRenderer(vtkRenderer* renderer);
  void OnActorDeleted(vtkObject* caller, unsigned long event, void* data);
  void OnActorModified(vtkObject* caller, unsigned long event, void* data);
  void OnRendererEvent(vtkObject* caller, unsigned long event, void* data);

  vtkSmartPointer<vtkToonDistanceMapping> BandMapping;
  int ReferencePoint = vtkToonDistanceMapping::BoundsCenter;
  bool SmoothTransitions = false;
  bool QuantizeSpecular = true;
  int SpecularBands = 1;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
