// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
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
 * N comes from the actor's distance to the camera, measured as GetDistanceReference()
 * says (vtkToonDistanceReference: to the centre of the actor's bounds by default, or to
 * bounds set from outside, in world units or scene sizes), through GetBandMapping()
 * (vtkToonDistanceMapping: K / d by default, or a linear or logarithmic ramp between a near
 * and a far distance), clamped to [MinimumBandCount, MaximumBandCount]. The distance is
 * computed for each draw. When one renderer holds the actor (directly or through
 * assemblies), the painter computes the band count before every draw from that renderer's
 * active camera at that moment (which a render pass may have set: a shadow map's light
 * camera, an eye of a stereo pair), and passes it as one uniform; the shaders do no work for
 * it. When several renderers hold it (or none, and a pass draws it), the shader measures the
 * distance with the model-view matrix of the draw, from the reference point in model
 * coordinates and the mapping's parameters, which the painter passes as uniforms (the vertex
 * shader does, once per vertex, and hands the band count to the fragments unchanged; with a
 * geometry shader in between, the fragment shader does), so each renderer's draw gets its
 * own camera's band count with no guess about who draws. Adding the actor to a second
 * renderer, or taking it out of one, rebuilds its shaders once in the other form.
 * GetBandCount() and GetDistance() compute the same numbers on request, for a renderer's
 * active camera. With SmoothTransitions on, N is fractional and the shader blends the two
 * neighbouring band counts, so a moving camera does not pop from 5 bands to 4 in one frame.
 *
 * How it hooks in: the painter puts a small vtkOpenGLRenderPass on the actor's
 * property keys (vtkOpenGLRenderPass::RenderPasses()), the mechanism VTK's own
 * passes use to change a prop's shaders. The pass adds the banding code after
 * VTK's light code when the mapper builds its shaders, and sets its uniforms
 * before every draw. Moving the camera or changing the band limits, the specular band count
 * or any mapping or reference setting only changes uniform values; it never rebuilds a
 * shader (GetShaderBuildCount() lets a caller check). SmoothTransitions and QuantizeSpecular
 * select code instead (a CPU rasteriser such as llvmpipe runs both sides of a branch on a
 * uniform, so code that is switched off costs nothing only if it is left out): switching
 * either rebuilds each attached actor's shaders once. If the mapper's light code lacks the variables the banding reads
 * (`diffuse` and `specular`, as another VTK version might write it), the painter warns once
 * and the actor is drawn as VTK draws it; such a build is not counted.
 *
 * Parts of a vtkAssembly work too: VTK hands an assembly's property keys to its
 * parts before drawing them, so the pass is put on the keys of every assembly
 * holding the actor (found when attaching and when the assembly hands the part its
 * keys), and acts on the attached part's draws only; attaching or detaching one part
 * rebuilds the shaders of the assembly's other parts once, since they share the key.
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
 * painter->GetBandCount(actor); // the band count the shader uses for that camera
 * @endcode
 */
#ifndef vtkDistanceBinnedToonPainter_h
#define vtkDistanceBinnedToonPainter_h

#include "ToonVTKRenderingToonModule.h" // For export macro
#include "vtkNew.h"                     // For vtkNew
#include "vtkObject.h"
#include "vtkSmartPointer.h"        // For vtkSmartPointer
#include "vtkToonDistanceMapping.h"   // For the mapping
#include "vtkToonDistanceReference.h" // For the reference

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class vtkAbstractMapper;
class vtkActor;
class vtkRenderer;
class vtkShaderProgram;

class TOONVTKRENDERINGTOON_EXPORT vtkDistanceBinnedToonPainter : public vtkObject
{
public:
  static vtkDistanceBinnedToonPainter* New();
  vtkTypeMacro(vtkDistanceBinnedToonPainter, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The band counts a draw can use, [MinimumBandCount, MaximumBandCount], and the range of
   * SpecularBands, [MinimumSpecularBands, MaximumSpecularBands].
   */
  enum Limits
  {
    MinimumBandCount = 1,
    MaximumBandCount = 64,
    MinimumSpecularBands = 1,
    MaximumSpecularBands = 16
  };

  ///@{
  /**
   * Starts or stops cel shading an actor. Attach() needs an actor whose mapper
   * is a vtkOpenGLPolyDataMapper (vtkPolyDataMapper and
   * vtkCompositePolyDataMapper2 are); it reports an error and returns false
   * otherwise. The mapper need not have an input yet: the actor is shaded once
   * it has one. Attaching an attached actor warns and changes nothing. An actor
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
   * Where each actor's distance is measured to, and in which unit. Default: the centre
   * of the actor's bounds, in world units. It may be shared with outlines and other
   * painters; nullptr is refused with an error.
   */
  vtkToonDistanceReference* GetDistanceReference();
  void SetDistanceReference(vtkToonDistanceReference* reference);
  ///@}

  ///@{
  /**
   * Blend between neighbouring band counts as the distance changes, instead of
   * rounding the band count to an integer. Default off. Switching it rebuilds the attached
   * actors' shaders once.
   */
  vtkSetMacro(SmoothTransitions, bool);
  vtkGetMacro(SmoothTransitions, bool);
  vtkBooleanMacro(SmoothTransitions, bool);
  ///@}

  ///@{
  /**
   * Quantize the specular highlight into SpecularBands levels. Default on; off
   * leaves VTK's smooth highlight. The highlight's strength is the actor
   * property's Specular and SpecularPower, as usual. Switching it rebuilds the attached
   * actors' shaders once.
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
   * The camera distance (in the reference's unit) and the band count the shader uses for
   * an attached actor drawn by the renderer, computed now for the renderer's active camera.
   * nullptr: the first renderer holding the actor (directly or through assemblies). Both are
   * -1 for an actor that is not attached or is held by no renderer. The band count is an
   * integer unless SmoothTransitions is on. A part of an assembly is placed as the draw
   * places it, by the assemblies' matrices times its own.
   */
  double GetDistance(vtkActor* actor, vtkRenderer* renderer = nullptr);
  double GetBandCount(vtkActor* actor, vtkRenderer* renderer = nullptr);
  ///@}

  /**
   * The band count this painter gives an actor at this distance (in the reference's unit).
   */
  double ComputeBandCount(double distance) const;

  /**
   * How many times a mapper has built shader source for an actor while it was
   * attached, over all actors this painter has shaded. It grows when a shader
   * must be built (first draw, new data layout, a changed actor property, SmoothTransitions
   * or QuantizeSpecular switched, the actor put in a second renderer or taken out of one) and
   * never when only the camera or another painter setting changes.
   */
  virtual int GetShaderBuildCount();

protected:
  vtkDistanceBinnedToonPainter();
  ~vtkDistanceBinnedToonPainter() override;

private:
  vtkDistanceBinnedToonPainter(const vtkDistanceBinnedToonPainter&) = delete;
  void operator=(const vtkDistanceBinnedToonPainter&) = delete;

  friend class vtkToonPainterPass;
  // What an actor's banding code is built for, as flags: the band count comes from the
  // painter (one renderer holds the actor, GetOnlyRenderer()) or from the shader's own
  // measure; SmoothTransitions; QuantizeSpecular. The pass rebuilds the actor's shaders when
  // the form changes.
  enum ShaderFormFlags
  {
    DrawBandCountForm = 1,
    SmoothTransitionsForm = 2,
    QuantizeSpecularForm = 4
  };
  int GetShaderForm(vtkActor* actor) const;
  // Called by the pass when a mapper builds shaders and before each draw. InjectShaderCode
  // adds the code of that form; it returns whether it changed the shader.
  bool InjectShaderCode(std::string& vertexShader,
    const std::string& geometryShader,
    std::string& fragmentShader,
    int form);
  // The renderer holding the actor (directly or through assemblies) when exactly one does,
  // else nullptr: its draws then get the band count the painter computes.
  vtkRenderer* GetOnlyRenderer(vtkActor* actor) const;
  void SetDrawUniforms(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkActor* actor);
  void CoverHolders(vtkActor* actor);
  void OnActorDeleted(vtkObject* caller, unsigned long event, void* data);
  void OnActorModified(vtkObject* caller, unsigned long event, void* data);

  vtkSmartPointer<vtkToonDistanceMapping> BandMapping;
  vtkSmartPointer<vtkToonDistanceReference> DistanceReference;
  bool SmoothTransitions = false;
  bool QuantizeSpecular = true;
  int SpecularBands = 1;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
