// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonOutline.h"

#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderer.h"
#include "vtkToonHullActor.h"
#include "vtkToonScreenOutlinePass.h"
#include "vtkToonSilhouetteActor.h"

#include <cctype>
#include <string>

vtkStandardNewMacro(vtkToonOutline);

namespace
{
constexpr const char* KindNames[] = { "none", "silhouette", "hull", "screen" };
}

//------------------------------------------------------------------------------
const char* vtkToonOutline::GetKindAsString(int kind)
{
  return kind >= NoOutline && kind <= Screen ? KindNames[kind] : nullptr;
}

//------------------------------------------------------------------------------
int vtkToonOutline::GetKindFromString(const char* name)
{
  if (!name)
  {
    return -1;
  }
  std::string lower(name);
  for (char& c : lower)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  for (int kind = NoOutline; kind <= Screen; ++kind)
  {
    if (lower == KindNames[kind])
    {
      return kind;
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkToonOutlineActor> vtkToonOutline::MakeOutline(int kind)
{
  switch (kind)
  {
    case Silhouette:
      return vtkSmartPointer<vtkToonSilhouetteActor>::New();
    case Hull:
      return vtkSmartPointer<vtkToonHullActor>::New();
    default:
      return nullptr;
  }
}

//------------------------------------------------------------------------------
vtkToonOutlineActor* vtkToonOutline::AddOutline(vtkRenderer* renderer,
  vtkActor* shaded,
  int kind)
{
  vtkObject* reporter = renderer ? static_cast<vtkObject*>(renderer) : shaded;
  if (kind < NoOutline || kind > Screen)
  {
    if (reporter)
    {
      vtkErrorWithObjectMacro(reporter,
        "vtkToonOutline::AddOutline: unknown outline kind " << kind
                                                            << " (none 0, silhouette 1, hull 2, screen 3).");
    }
    return nullptr;
  }
  if (kind == NoOutline)
  {
    return nullptr;
  }
  if (kind == Screen)
  {
    if (!renderer)
    {
      if (reporter)
      {
        vtkErrorWithObjectMacro(
          reporter, "vtkToonOutline::AddOutline: no renderer given; no screen outline added.");
      }
      return nullptr;
    }
    AddScreenOutline(renderer);
    return nullptr; // a pass of the renderer, not an actor
  }
  if (!renderer || !shaded)
  {
    if (reporter)
    {
      vtkErrorWithObjectMacro(reporter,
        "vtkToonOutline::AddOutline: " << (renderer ? "no shaded actor" : "no renderer")
                                       << " given; no outline added.");
    }
    return nullptr;
  }
  vtkSmartPointer<vtkToonOutlineActor> outline = MakeOutline(kind);
  outline->SetShadedActor(shaded);
  renderer->AddActor(outline); // the renderer keeps it
  return outline;
}

//------------------------------------------------------------------------------
vtkToonScreenOutlinePass* vtkToonOutline::AddScreenOutline(vtkRenderer* renderer)
{
  if (!renderer)
  {
    return nullptr;
  }
  if (auto* existing = vtkToonScreenOutlinePass::SafeDownCast(renderer->GetPass()))
  {
    return existing;
  }
  vtkNew<vtkToonScreenOutlinePass> pass;
  if (vtkRenderPass* previous = renderer->GetPass())
  {
    pass->SetDelegatePass(previous);
  }
  else
  {
    // The delegate draws this renderer's props and nothing else: the stages can keep to
    // where they are.
    vtkNew<vtkRenderStepsPass> steps;
    pass->SetDelegatePass(steps);
    pass->RestrictToPropBoundsOn();
  }
  renderer->SetPass(pass); // the renderer keeps it
  return pass;
}

//------------------------------------------------------------------------------
bool vtkToonOutline::RemoveScreenOutline(vtkRenderer* renderer)
{
  auto* pass = renderer ? vtkToonScreenOutlinePass::SafeDownCast(renderer->GetPass()) : nullptr;
  if (!pass)
  {
    return false;
  }
  renderer->SetPass(pass->GetDelegatePass());
  return true;
}

//------------------------------------------------------------------------------
void vtkToonOutline::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
