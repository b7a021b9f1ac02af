// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonOutline
 * @brief   One call that gives an actor its outline: silhouette edges, inverted hull or none.
 *
 * The outline kinds by name, for command-line tools (`--outline silhouette|hull|none`):
 * @code
 * int kind = vtkToonOutline::GetKindFromString(argument); // -1 when unknown
 * vtkSmartPointer<vtkToonOutlineActor> outline =
 *   vtkToonOutline::AddOutline(renderer, shadedActor, kind);
 * renderWindow->Render();
 * double width = outline ? outline->GetLastWidth(renderer) : 0.0;
 * @endcode
 * AddOutline() makes a vtkToonSilhouetteActor or a vtkToonHullActor that follows the shaded
 * actor and adds it to the renderer next to it; both take the width mapping, colour and
 * distance reference of vtkToonOutlineActor. Kind NoOutline adds nothing and returns nullptr, as does
 * a call with a null renderer or actor or an unknown kind (with an error on the renderer or
 * the actor, whichever there is).
 */
#ifndef vtkToonOutline_h
#define vtkToonOutline_h

#include "ToonVTKRenderingToonModule.h" // For export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h"     // For vtkSmartPointer
#include "vtkToonOutlineActor.h" // For the returned type

class vtkActor;
class vtkRenderer;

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
    Hull = 2
  };

  /**
   * "none", "silhouette", "hull"; nullptr for any other value.
   */
  static const char* GetKindAsString(int kind);

  /**
   * The kind named by "none", "silhouette" or "hull", in any letter case; -1 for any other
   * string, nullptr included.
   */
  static int GetKindFromString(const char* name);

  /**
   * A new outline actor of the kind (nullptr for NoOutline or an unknown kind), not yet
   * following any actor.
   */
  static vtkSmartPointer<vtkToonOutlineActor> MakeOutline(int kind);

  /**
   * Makes an outline of the kind for the shaded actor and adds it to the renderer. Returns
   * it, or nullptr for NoOutline and for bad arguments (see the class description).
   */
  static vtkSmartPointer<vtkToonOutlineActor> AddOutline(vtkRenderer* renderer,
    vtkActor* shaded,
    int kind);

protected:
  vtkToonOutline() = default;
  ~vtkToonOutline() override = default;

private:
  vtkToonOutline(const vtkToonOutline&) = delete;
  void operator=(const vtkToonOutline&) = delete;
};

#endif
