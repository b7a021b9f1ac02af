// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonOutline
 * @brief   One call that gives an actor its outline (silhouette edges, inverted hull) or a
 *          renderer its screen-space outline.
 *
 * The outline kinds by name, for command-line tools
 * (`--outline silhouette|hull|screen|none`):
 * @code
 * int kind = vtkToonOutline::GetKindFromString(argument); // -1 when unknown
 * vtkToonOutlineActor* outline = vtkToonOutline::AddOutline(renderer, shadedActor, kind);
 * renderWindow->Render();
 * double width = outline ? outline->GetLastWidth(renderer) : 0.0;
 * @endcode
 * AddOutline() makes a vtkToonSilhouetteActor or a vtkToonHullActor that follows the shaded
 * actor and adds it to the renderer next to it; both take the width mapping, colour and
 * distance reference of vtkToonOutlineActor. Kind NoOutline adds nothing and returns
 * nullptr, as does a call with a null renderer or actor or an unknown kind (with an error on
 * the renderer or the actor, whichever there is).
 *
 * The Screen kind is not an actor but a render pass of the whole renderer
 * (vtkToonScreenOutlinePass): it outlines everything the renderer draws, at a cost set by
 * the picture's size, not the triangle count. AddScreenOutline() installs it and returns it;
 * AddOutline(renderer, actor, Screen) does the same (the actor is not needed, and may be
 * nullptr) and returns nullptr, as there is no outline actor. Set its width mapping, distance
 * reference and colour on the pass.
 */
#ifndef vtkToonOutline_h
#define vtkToonOutline_h

#include "ToonVTKRenderingToonModule.h" // For export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h"     // For vtkSmartPointer
#include "vtkToonOutlineActor.h" // For the returned type

class vtkActor;
class vtkRenderer;
class vtkToonScreenOutlinePass;

class TOONVTKRENDERINGTOON_EXPORT vtkToonOutline : public vtkObject
{
public:
  static vtkToonOutline* New();
  vtkTypeMacro(vtkToonOutline, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The outline kinds. (Not `None`: X11 defines a macro of that name, and VTK's Python
  /// wrapping renames such a member.)
  enum Kinds
  {
    NoOutline = 0,
    Silhouette = 1,
    Hull = 2,
    Screen = 3
  };

  /**
   * "none", "silhouette", "hull", "screen"; nullptr for any other value.
   */
  static const char* GetKindAsString(int kind);

  /**
   * The kind named by "none", "silhouette", "hull" or "screen", in any letter case; -1 for any other
   * string, nullptr included.
   */
  static int GetKindFromString(const char* name);

#ifndef __VTK_WRAP__
  /**
   * A new outline actor of the kind (nullptr for NoOutline, Screen or an unknown kind), not yet
   * following any actor. (C++ only; from Python, make a vtkToonSilhouetteActor or a
   * vtkToonHullActor, or call AddOutline().)
   */
  static vtkSmartPointer<vtkToonOutlineActor> MakeOutline(int kind);
#endif

  /**
   * Makes an outline of the kind for the shaded actor and adds it to the renderer, which
   * keeps it. Returns it, or nullptr for NoOutline, for Screen (which installs the
   * renderer's screen outline, see AddScreenOutline()) and for bad arguments (see the class
   * description).
   */
  static vtkToonOutlineActor* AddOutline(vtkRenderer* renderer, vtkActor* shaded, int kind);

  /**
   * Makes the renderer draw through a vtkToonScreenOutlinePass and returns the pass, which
   * the renderer keeps. The renderer's existing pass, if it has one, becomes the outline
   * pass's delegate, so the outline is drawn over what that pass renders (a vtkSSAOPass, a
   * vtkRenderStepsPass of one's own...); without one, a new vtkRenderStepsPass (what the
   * renderer draws by default) is the delegate, and the pass's RestrictToPropBounds is
   * turned on (that delegate draws the renderer's own props only). A renderer whose pass is already a screen
   * outline gets that pass back, unchanged. nullptr renderer: nullptr, with no error.
   * RemoveScreenOutline() undoes it.
   */
  static vtkToonScreenOutlinePass* AddScreenOutline(vtkRenderer* renderer);

  /**
   * Takes the screen outline off the renderer: its pass becomes the outline pass's
   * delegate again (when AddScreenOutline() made that, a vtkRenderStepsPass, which draws
   * what the renderer's default passes draw). Returns whether there was a screen outline.
   * nullptr does nothing.
   */
  static bool RemoveScreenOutline(vtkRenderer* renderer);

protected:
  vtkToonOutline() = default;
  ~vtkToonOutline() override = default;

private:
  vtkToonOutline(const vtkToonOutline&) = delete;
  void operator=(const vtkToonOutline&) = delete;
};

#endif
