// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// The screen outline (vtkToonOutline::Screen, a vtkToonScreenOutlinePass) on the shapes of
// the silhouette and hull tests: a capped cylinder, a sphere with a slice cut away and a
// cube; then a cube, a torus and an L-shaped block. The checks, in words:
// - AddOutline(renderer, actor, Screen) installs the pass on the renderer and returns no
//   actor; AddScreenOutline() then returns that same pass, and RemoveScreenOutline() takes
//   it off again, leaving the renderer's pass as it was;
// - the outline covers at least 95% of each object's contour (every contour pixel of the
//   object drawn alone has an outline pixel within 2 pixels), in the front view, after the
//   camera turns by 90 degrees (when the outline pixels change) and under a parallel
//   projection; the front view is the window's first frame;
// - no outline pixel lies more than 3 pixels from every object (lines are on the objects,
//   widened by at most half the widest line): a frame inked all over fails here;
// - with the pass taken off, no outline pixel is left (the control: the coverage comes
//   from the pass);
// - the picture of the silhouette kind (left) beside the screen kind (right), one renderer
//   each in one window, matches the baseline TestToonOutlineScreen.png, and the screen
//   outline covers 95% of each contour in its half too (a renderer that is not the whole
//   window).
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCylinderSource.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkLinearExtrusionFilter.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkSuperquadricSource.h"
#include "vtkToonOutline.h"
#include "vtkToonScreenOutlinePass.h"
#include "vtkToonSilhouetteActor.h"
#include "vtkTriangleFilter.h"

#include "vtkToonOutlineTestUtilities.h"

namespace
{
using toonoutline::HullShapes;
using toonoutline::MakeShadedActor;
using toonoutline::Shapes;
using toonoutline::SilhouetteShapes;


// The screen outline's look in these tests, as AddOutlines() sets the actors': K = 30, at
// most 5 pixels, red.
void Configure(vtkToonScreenOutlinePass* pass)
{
  pass->GetWidthMapping()->SetK(30.0);
  pass->GetWidthMapping()->SetMaximum(5.0);
  pass->SetOutlineColor(1.0, 0.0, 0.0);
}

// "The screen outline covers at least 95% of each object's contour <when>", printed per
// object.
bool CheckCoverage(vtkRenderWindow* window,
  vtkRenderer* renderer,
  const Shapes& shapes,
  const char* when)
{
  const toontest::RGB red = { 255, 0, 0 };
  const toontest::Image image = toontest::Capture(window);
  const toonoutline::Mask outline = toonoutline::MaskOf(image, toonoutline::IsColour(red));
  bool all = true;
  toonoutline::Mask objects;
  for (size_t i = 0; i < shapes.Actors.size(); ++i)
  {
    const toonoutline::Mask object =
      toonoutline::ObjectMask(window, renderer, { shapes.Actors[i] });
    const auto boundary = toonoutline::Boundary(object);
    const double coverage = toonoutline::Coverage(boundary, outline, 2);
    std::cout << "  " << shapes.Names[i] << " " << when << ": " << boundary.size()
              << " contour pixels, " << 100.0 * coverage << "% within 2 px of the outline\n";
    all &= toontest::Check(coverage >= 0.95,
      std::string("the screen outline covers at least 95% of the ") + shapes.Names[i] +
        "'s contour " + when);
    if (objects.Bits.empty())
    {
      objects = object;
    }
    for (size_t p = 0; p < object.Bits.size(); ++p)
    {
      objects.Bits[p] = objects.Bits[p] || object.Bits[p];
    }
  }
  // Lines lie on the objects, widened by at most half the widest line (5 px): an outline
  // pixel farther than StrayDistance pixels from every object is a stray one.
  constexpr int StrayDistance = 3;
  int strays = 0;
  for (int y = 0; y < outline.Height; ++y)
  {
    for (int x = 0; x < outline.Width; ++x)
    {
      bool near = false;
      for (int dy = -StrayDistance; dy <= StrayDistance && !near; ++dy)
      {
        for (int dx = -StrayDistance; dx <= StrayDistance && !near; ++dx)
        {
          near = objects.At(x + dx, y + dy);
        }
      }
      strays += outline.At(x, y) && !near ? 1 : 0;
    }
  }
  std::cout << "  " << when << ": " << outline.Count() << " outline pixels, " << strays
            << " of them more than " << StrayDistance << " px from every object\n";
  all &= toontest::Check(
    strays == 0, std::string("no outline pixel lies more than 3 px from every object ") + when);
  return all;
}

bool RunShapes(const Shapes& shapes, const char* what)
{
  std::cout << what << ":\n";
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  auto window = toonoutline::MakeWindowWith(renderer, 600, 300);
  vtkNew<vtkDistanceBinnedToonPainter> painter;
  bool ok = true;
  for (vtkActor* actor : shapes.Actors)
  {
    renderer->AddActor(actor);
    ok &= painter->Attach(actor);
  }
  ok &= toontest::Check(
    vtkToonOutline::AddOutline(renderer, nullptr, vtkToonOutline::Screen) == nullptr,
    "AddOutline(screen) returns no actor");
  vtkToonScreenOutlinePass* pass = vtkToonOutline::AddScreenOutline(renderer);
  ok &= toontest::Check(pass && renderer->GetPass() == pass &&
      vtkRenderStepsPass::SafeDownCast(pass->GetDelegatePass()) != nullptr,
    "AddOutline(screen) installed a screen outline pass wrapping the default passes, which "
    "AddScreenOutline() returns");
  if (!pass)
  {
    return false;
  }
  Configure(pass);
  toonoutline::AimAtOrigin(renderer, 0.0, 2.0, 9.0);

  // The window's first frame (Capture() renders): it once came out inked all over.
  ok &= CheckCoverage(window, renderer, shapes, "(front view, the window's first frame)");
  const toontest::Image before = toontest::Capture(window);
  toonoutline::TurnOver(renderer);
  const toontest::Image after = toontest::Capture(window);
  const toonoutline::OutlineChange change = toonoutline::CompareOutlines(before, after);
  std::cout << "  outline pixels " << change.Before << " before, " << change.After << " after, "
            << change.Changed << " changed\n";
  ok &= toontest::Check(change.Changed > change.Before / 2,
    "after a 90 degree turn, more than half as many outline pixels changed as there were");
  ok &= CheckCoverage(window, renderer, shapes, "(after the turn)");
  ok &= toontest::Check(!pass->GetLastGeneralProjection(),
    "a perspective view is drawn with the usual projection's few entries");
  toonoutline::ViewParallel(renderer, 0.0, 2.0, 9.0, 2.5);
  ok &= CheckCoverage(window, renderer, shapes, "(parallel projection)");
  ok &= toontest::Check(!pass->GetLastGeneralProjection(),
    "so is a parallel projection");
  // A view shear puts the depth into the projection's x and y: the stages read all of it.
  renderer->GetActiveCamera()->ParallelProjectionOff();
  toonoutline::AimAtOrigin(renderer, 0.0, 2.0, 9.0);
  renderer->GetActiveCamera()->SetViewShear(0.3, 0.2, 1.0);
  ok &= CheckCoverage(window, renderer, shapes, "(sheared view)");
  ok &= toontest::Check(pass->GetLastGeneralProjection(),
    "a sheared view is drawn with the whole inverse projection");
  renderer->GetActiveCamera()->SetViewShear(0.0, 0.0, 1.0);

  // The control: without the pass, no red pixel.
  vtkSmartPointer<vtkToonScreenOutlinePass> kept = pass;
  ok &= toontest::Check(
    vtkToonOutline::RemoveScreenOutline(renderer) && renderer->GetPass() == kept->GetDelegatePass(),
    "RemoveScreenOutline() gives the renderer its delegate back");
  const toontest::RGB red = { 255, 0, 0 };
  const int left =
    toonoutline::MaskOf(toontest::Capture(window), toonoutline::IsColour(red)).Count();
  std::cout << "  without the pass: " << left << " outline pixels\n";
  ok &= toontest::Check(left == 0, "control: without the pass there is no outline pixel");
  return ok;
}
}

int TestToonOutlineScreen(int argc, char* argv[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  bool ok = true;
  ok &= RunShapes(SilhouetteShapes(), "the silhouette test's shapes");
  ok &= RunShapes(HullShapes(), "the hull test's shapes");

  // The picture: silhouette actors on the left, the screen pass on the right.
  std::cout << "side by side:\n";
  const Shapes left = HullShapes();
  const Shapes right = HullShapes();
  vtkNew<vtkRenderer> silhouetteRenderer;
  vtkNew<vtkRenderer> screenRenderer;
  silhouetteRenderer->SetViewport(0.0, 0.0, 0.5, 1.0);
  screenRenderer->SetViewport(0.5, 0.0, 1.0, 1.0);
  auto window = toonoutline::MakeWindowWith(silhouetteRenderer, 800, 260);
  window->AddRenderer(screenRenderer);
  vtkNew<vtkDistanceBinnedToonPainter> painter;
  for (vtkRenderer* renderer : { silhouetteRenderer.Get(), screenRenderer.Get() })
  {
    renderer->SetBackground(1.0, 1.0, 1.0);
    for (vtkActor* actor : (renderer == silhouetteRenderer ? left : right).Actors)
    {
      renderer->AddActor(actor);
      ok &= painter->Attach(actor);
      vtkToonOutlineActor* outline = vtkToonOutline::AddOutline(renderer,
        actor,
        renderer == silhouetteRenderer ? vtkToonOutline::Silhouette : vtkToonOutline::Screen);
      if (outline)
      {
        outline->GetWidthMapping()->SetK(30.0);
        outline->SetMaximumWidth(5.0);
        outline->SetOutlineColor(1.0, 0.0, 0.0);
      }
    }
    toonoutline::AimAtOrigin(renderer, 0.0, 2.0, 9.0);
  }
  Configure(vtkToonOutline::AddScreenOutline(screenRenderer));
  // The masks are of the whole window: the left renderer sits this check out.
  silhouetteRenderer->DrawOff();
  ok &= CheckCoverage(window, screenRenderer, right, "(right half of a window)");
  silhouetteRenderer->DrawOn();
  window->Render();
  ok &= toontest::Check(toontest::CompareWithBaseline(argc, argv, window),
    "the picture matches the baseline TestToonOutlineScreen.png");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
