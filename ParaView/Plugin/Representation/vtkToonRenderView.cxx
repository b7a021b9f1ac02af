// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonRenderView.h"

#include "vtkCameraPass.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPVDefaultPass.h"
#include "vtkPVSynchronizedRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkToonDistanceMapping.h"
#include "vtkToonDistanceReference.h"
#include "vtkToonOutline.h"
#include "vtkToonOutlineActor.h"
#include "vtkToonPropertyChecks.h"
#include "vtkToonScreenOutlinePass.h"
#include "vtkToonSurfaceRepresentation.h"

#include <algorithm>

// Why the pass goes in as ParaView's image-processing pass, and not as the renderer's pass
// or a representation's: vtkPVSynchronizedRenderer owns the renderer's pass chain and
// rebuilds it (FXAA, IceT), so a pass set on the renderer directly is dropped; and under
// IceT, vtkIceTSynchronizedRenderers runs the image-processing pass around the composite
// pass, which with SetUseDepthBuffer(true) pastes the composited colour and depth into the
// pass's framebuffer. The pass then sees the one picture of all ranks: a piece's cut is no
// depth jump there, so it gets no line, where a pass per rank would ink every cut as a
// contour. On one process the same call puts it around the camera pass.
//
// The decision is made in Render(), which every rendering process runs for every render
// with the same representations and properties (they are pushed to all ranks), so all
// ranks install the same passes. It is skipped while a selection is made: PrepareSelect()
// has taken the image-processing pass out so that the colour buffer keeps the ids, and
// PostSelect() puts it back.

vtkStandardNewMacro(vtkToonRenderView);

namespace
{
constexpr const char* Owner = "Toon Render View";
constexpr double LowestWidth = vtkToonOutlineActor::LowestWidth;
constexpr double HighestWidth = vtkToonOutlineActor::HighestWidth;
// Toon Surface's outline defaults (scene sizes).
constexpr double DefaultWidthK = 5.0;
constexpr double DefaultNear = 1.5;
constexpr double DefaultFar = 4.5;
}

//------------------------------------------------------------------------------
vtkToonRenderView::vtkToonRenderView()
{
  vtkToonDistanceMapping* mapping = this->Pass->GetWidthMapping();
  mapping->SetModeToInverseDistance();
  mapping->SetK(DefaultWidthK);
  mapping->SetNearDistance(DefaultNear);
  mapping->SetFarDistance(DefaultFar);
  this->UpdateWidths();
  this->Pass->GetDistanceReference()->SetUnitToSceneSize();
}

//------------------------------------------------------------------------------
vtkToonRenderView::~vtkToonRenderView()
{
  if (this->SynchronizedRenderers->GetImageProcessingPass() == this->Pass)
  {
    this->SynchronizedRenderers->SetImageProcessingPass(nullptr);
  }
  if (this->SynchronizedRenderers->GetRenderPass() == this->Pass)
  {
    this->SynchronizedRenderers->SetRenderPass(nullptr);
  }
}

//------------------------------------------------------------------------------
vtkToonScreenOutlinePass* vtkToonRenderView::GetScreenOutlinePass()
{
  return this->Pass;
}

//------------------------------------------------------------------------------
bool vtkToonRenderView::IsScreenOutlineWanted()
{
  if (this->ScreenOutline)
  {
    return true;
  }
  // A Toon Surface is one of the sub-representations that ParaView's composite
  // representation adds to the view; only the one shown (Representation "Toon Surface")
  // is visible.
  for (int i = 0; i < this->GetNumberOfRepresentations(); ++i)
  {
    auto* toon = vtkToonSurfaceRepresentation::SafeDownCast(this->GetRepresentation(i));
    if (toon && toon->GetVisibility() && toon->GetOutlineKind() == vtkToonOutline::Screen)
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkToonRenderView::UpdateScreenOutline()
{
  const bool wanted = this->IsScreenOutlineWanted();
  vtkPVSynchronizedRenderer* sync = this->SynchronizedRenderers;
  // Out of the place it is in, if it should not be there (any more).
  if (sync->GetImageProcessingPass() == this->Pass && !(wanted && this->AfterCompositing))
  {
    sync->SetImageProcessingPass(nullptr);
    sync->SetUseDepthBuffer(false);
  }
  if (sync->GetRenderPass() == this->Pass && !(wanted && !this->AfterCompositing))
  {
    sync->SetRenderPass(nullptr);
  }
  // Into the place it should be in.
  if (wanted && this->AfterCompositing && sync->GetImageProcessingPass() != this->Pass)
  {
    sync->SetImageProcessingPass(this->Pass); // its delegate: the camera (or IceT) pass
    sync->SetUseDepthBuffer(true);
  }
  else if (wanted && !this->AfterCompositing && sync->GetRenderPass() != this->Pass)
  {
    // The control: the pass in place of the default pass that IceT (or the camera pass)
    // runs on each rank, drawing the rank's own props; a camera pass of its own clears its
    // framebuffer (the default pass does not) and keeps the camera IceT set.
    vtkNew<vtkCameraPass> camera;
    camera->SetDelegatePass(vtkSmartPointer<vtkPVDefaultPass>::New());
    this->Pass->SetDelegatePass(camera);
    sync->SetRenderPass(this->Pass);
  }
  this->ScreenOutlineActive = wanted;

  vtkToonDistanceReference* reference = this->Pass->GetDistanceReference();
  if (this->WorldUnits)
  {
    reference->SetUnitToWorld();
  }
  else
  {
    // The view's geometry bounds: those of every visible representation, reduced over all
    // ranks in Update() (vtkPVRenderView::SynchronizeGeometryBounds()).
    double bounds[6];
    this->GeometryBounds.GetBounds(bounds);
    reference->SetBounds(bounds);
    reference->SetUnitToSceneSize();
  }
}

//------------------------------------------------------------------------------
void vtkToonRenderView::Render(bool interactive, bool skip_rendering)
{
  if (!this->GetMakingSelection())
  {
    this->UpdateScreenOutline();
  }
  this->Superclass::Render(interactive, skip_rendering);
}

//------------------------------------------------------------------------------
void vtkToonRenderView::SetScreenOutline(int on)
{
  if (this->ScreenOutline != (on != 0))
  {
    this->ScreenOutline = on != 0;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkToonRenderView::SetScreenOutlineColor(double r, double g, double b)
{
  this->Pass->SetOutlineColor(r, g, b);
}

//------------------------------------------------------------------------------
void vtkToonRenderView::SetScreenOutlineWidthMode(int mode)
{
  vtkToonDistanceMapping* mapping = this->Pass->GetWidthMapping();
  if (mode < vtkToonDistanceMapping::InverseDistance || mode > vtkToonDistanceMapping::Logarithmic)
  {
    vtkWarningMacro(<< Owner << ": unknown screen outline width mapping " << mode
                    << "; use 0 (K/d), 1 (linear) or 2 (log). The mapping stays "
                    << mapping->GetModeAsString() << ".");
    return;
  }
  mapping->SetMode(mode);
}

//------------------------------------------------------------------------------
void vtkToonRenderView::SetScreenOutlineWidthK(double k)
{
  if (toonparaview::CheckPositive(this, Owner, "Screen Outline Width K", k))
  {
    this->Pass->GetWidthMapping()->SetK(k);
  }
}

//------------------------------------------------------------------------------
void vtkToonRenderView::SetScreenOutlineNear(double d)
{
  if (toonparaview::CheckPositive(this, Owner, "Screen Outline Near", d))
  {
    this->Pass->GetWidthMapping()->SetNearDistance(d);
  }
}

//------------------------------------------------------------------------------
void vtkToonRenderView::SetScreenOutlineFar(double d)
{
  if (toonparaview::CheckPositive(this, Owner, "Screen Outline Far", d))
  {
    this->Pass->GetWidthMapping()->SetFarDistance(d);
  }
}

//------------------------------------------------------------------------------
void vtkToonRenderView::SetScreenOutlineMinimumWidth(double width)
{
  this->MinimumWidth = toonparaview::Clamp(
    this, Owner, "Screen Outline Minimum Width", width, LowestWidth, HighestWidth);
  this->UpdateWidths();
}

//------------------------------------------------------------------------------
void vtkToonRenderView::SetScreenOutlineMaximumWidth(double width)
{
  this->MaximumWidth = toonparaview::Clamp(
    this, Owner, "Screen Outline Maximum Width", width, LowestWidth, HighestWidth);
  this->UpdateWidths();
}

//------------------------------------------------------------------------------
void vtkToonRenderView::UpdateWidths()
{
  // The mapping's maximum and the pass's MaximumWidth (which bounds its cost) are the same
  // setting here; below the minimum it counts as the minimum.
  const double maximum = std::max(this->MinimumWidth, this->MaximumWidth);
  this->Pass->GetWidthMapping()->SetRange(this->MinimumWidth, maximum);
  this->Pass->SetMaximumWidth(maximum);
}

//------------------------------------------------------------------------------
void vtkToonRenderView::SetScreenOutlineFeatureAngle(double degrees)
{
  this->Pass->SetFeatureAngle(toonparaview::Clamp(this, Owner, "Screen Outline Feature Angle",
    degrees, static_cast<double>(vtkToonScreenOutlinePass::LowestFeatureAngle),
    static_cast<double>(vtkToonScreenOutlinePass::HighestFeatureAngle)));
}

//------------------------------------------------------------------------------
void vtkToonRenderView::SetScreenOutlineDepthThreshold(double threshold)
{
  this->Pass->SetDepthThreshold(
    toonparaview::Clamp(this, Owner, "Screen Outline Depth Threshold", threshold, 0.0, 1.0));
}

//------------------------------------------------------------------------------
void vtkToonRenderView::SetScreenOutlineWorldUnits(int worldUnits)
{
  this->WorldUnits = worldUnits != 0;
}

//------------------------------------------------------------------------------
void vtkToonRenderView::SetScreenOutlineAfterCompositing(int after)
{
  this->AfterCompositing = after != 0;
}

//------------------------------------------------------------------------------
void vtkToonRenderView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ScreenOutline: " << this->ScreenOutline << "\n";
  os << indent << "ScreenOutlineActive: " << this->ScreenOutlineActive << "\n";
  os << indent << "WorldUnits: " << this->WorldUnits << "\n";
  os << indent << "MinimumWidth: " << this->MinimumWidth << "\n";
  os << indent << "MaximumWidth: " << this->MaximumWidth << "\n";
  os << indent << "AfterCompositing: " << this->AfterCompositing << "\n";
  os << indent << "Pass:\n";
  this->Pass->PrintSelf(os, indent.GetNextIndent());
}
