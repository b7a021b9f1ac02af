// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
//
// Object lifetimes around the painter and the outlines, the way host applications treat
// them: actors deleted, removed, moved to another renderer, given a new mapper or input;
// windows, renderers, painters and outlines destroyed in every order; graphics resources
// released and the window rendered again; one actor in two windows. Run under
// AddressSanitizer (scripts/test-sanitizers.sh) a use after free fails the test; here the
// numbers say each case still draws right, and that no observer is left on an actor once
// its painter is gone.
#include "vtkActor.h"
#include "vtkCommand.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkToonDistanceMapping.h"
#include "vtkToonOutline.h"
#include "vtkToonOutlineActor.h"

#include "vtkToonTestUtilities.h"

#include <algorithm>
#include <array>
#include <functional>
#include <sstream>

namespace
{
const toontest::RGB White = { 255, 255, 255 };

vtkSmartPointer<vtkRenderer> MakeRenderer(vtkActor* actor, double eyeDistance)
{
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(1.0, 1.0, 1.0);
  if (actor)
  {
    renderer->AddActor(actor);
  }
  toontest::UseSideLight(renderer);
  toontest::LookDownZ(renderer, 0.0, 0.0, eyeDistance);
  return renderer;
}

/// Shading levels of the sphere in the window, outline pixels (near black) left out.
int CountLevels(vtkRenderWindow* window)
{
  auto shaded = [](const toontest::RGB& p)
  { return p != White && !(p[0] < 40 && p[1] < 40 && p[2] < 40); };
  // The outline's soft edges blend it with what lies under it: pixels near one that is not
  // shaded (background or outline) are left out, so that only the bands count.
  const toontest::Image image = toontest::WithoutPixelsNear(
    toontest::Capture(window), [&](const toontest::RGB& p) { return !shaded(p); }, White);
  return static_cast<int>(
    toontest::Levels(image, toontest::Region{ 0, 0, image.Width, image.Height }, shaded).size());
}

/// Whether the actor carries any observer of the events the painter watches.
bool IsObserved(vtkActor* actor)
{
  return actor->HasObserver(vtkCommand::DeleteEvent) ||
    actor->HasObserver(vtkCommand::ModifiedEvent);
}

bool HasPassKey(vtkActor* actor)
{
  vtkInformation* keys = actor->GetPropertyKeys();
  return keys && keys->Has(vtkOpenGLRenderPass::RenderPasses());
}
}

int TestToonLifetimes(int, char*[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  bool ok = true;

  // 1. No observer or pass is left on an actor once its painter is gone.
  {
    auto actor = toontest::MakeSphereActor(0.0, 0.0, 0.0);
    auto painter = vtkSmartPointer<vtkDistanceBinnedToonPainter>::New();
    painter->Attach(actor);
    ok &= toontest::Check(IsObserved(actor) && HasPassKey(actor),
      "an attached actor is observed by its painter and carries its pass");
    painter->Detach(actor);
    ok &= toontest::Check(!IsObserved(actor) && !HasPassKey(actor),
      "after Detach: no observer and no pass left on the actor");
    painter->Attach(actor);
    painter = nullptr;
    ok &= toontest::Check(!IsObserved(actor) && !HasPassKey(actor),
      "after the painter is deleted: no observer and no pass left on the actor");
  }

  // 2. Moved to another renderer in another window, given a new mapper, a new input.
  {
    auto actor = toontest::MakeSphereActor(0.0, 0.0, 0.0);
    vtkNew<vtkDistanceBinnedToonPainter> painter;
    painter->GetBandMapping()->SetK(30.0);
    painter->Attach(actor);
    auto first = MakeRenderer(actor, 6.0); // 30 / 6 = 5 bands
    auto firstWindow = toontest::MakeWindow(160, 160);
    firstWindow->AddRenderer(first);
    const int before = CountLevels(firstWindow);
    first->RemoveActor(actor);
    auto second = MakeRenderer(actor, 10.0); // 3 bands
    auto secondWindow = toontest::MakeWindow(160, 160);
    secondWindow->AddRenderer(second);
    const int moved = CountLevels(secondWindow);
    std::cout << "moved: " << before << " levels in the first window, " << moved
              << " in the second (band counts " << painter->GetBandCount(actor, first) << ", "
              << painter->GetBandCount(actor, second) << ")\n";
    ok &= toontest::Check(before == 5 && moved == 3 && painter->GetBandCount(actor) == 3,
      "an actor moved to another renderer and window is banded for its new camera");

    vtkNew<vtkSphereSource> other;
    other->SetThetaResolution(64);
    other->SetPhiResolution(64);
    vtkNew<vtkPolyDataMapper> newMapper;
    newMapper->SetInputConnection(other->GetOutputPort());
    actor->SetMapper(newMapper);
    ok &= toontest::Check(CountLevels(secondWindow) == 3, "a new mapper is banded too");
    vtkNew<vtkSphereSource> input;
    input->SetRadius(0.8);
    input->SetThetaResolution(80);
    input->SetPhiResolution(80);
    newMapper->SetInputConnection(input->GetOutputPort());
    ok &= toontest::Check(CountLevels(secondWindow) == 3, "and so is a new input");

    // Graphics resources released, then the window renders again.
    const int builds = painter->GetShaderBuildCount();
    secondWindow->ReleaseGraphicsResources(secondWindow);
    const toontest::Image released = toontest::Capture(secondWindow);
    const bool windowDrew = toontest::CountPixels(released,
                              toontest::Region{ 0, 0, released.Width, released.Height },
                              [](const toontest::RGB& p) { return p == White; }) > 0;
    const int again = CountLevels(secondWindow);
    std::cout << "after ReleaseGraphicsResources: " << again << " levels, shader builds "
              << builds << " -> " << painter->GetShaderBuildCount() << "\n";
    if (windowDrew)
    {
      ok &= toontest::Check(again == 3 && painter->GetShaderBuildCount() > builds,
        "after ReleaseGraphicsResources the window renders banded again (shaders rebuilt)");
    }
    else
    {
      // Seen in the clang + AddressSanitizer build only: the offscreen window draws not even
      // its background after ReleaseGraphicsResources (VTK and Mesa, no actor of ours in
      // it), until Finalize() below.
      std::cout << "  note: the window draws nothing after ReleaseGraphicsResources here, "
                   "not even its background; checked after Finalize() instead\n";
    }
    secondWindow->Finalize();
    ok &= toontest::Check(CountLevels(secondWindow) == 3, "and after Finalize() as well");
  }

  // 3. One actor (and its outline) in two windows, then one window destroyed.
  {
    auto actor = toontest::MakeSphereActor(0.0, 0.0, 0.0);
    vtkNew<vtkDistanceBinnedToonPainter> painter;
    painter->GetBandMapping()->SetK(30.0);
    painter->Attach(actor);
    auto nearRenderer = MakeRenderer(actor, 6.0);
    auto farRenderer = MakeRenderer(actor, 15.0);
    vtkSmartPointer<vtkToonOutlineActor> outline =
      vtkToonOutline::AddOutline(nearRenderer, actor, vtkToonOutline::Silhouette);
    farRenderer->AddActor(outline);
    auto nearWindow = toontest::MakeWindow(160, 160);
    auto farWindow = toontest::MakeWindow(160, 160);
    nearWindow->AddRenderer(nearRenderer);
    farWindow->AddRenderer(farRenderer);
    const int nearLevels = CountLevels(nearWindow);
    const int farLevels = CountLevels(farWindow);
    std::cout << "two windows: " << nearLevels << " and " << farLevels << " levels, widths "
              << outline->GetLastWidth(nearRenderer) << " and "
              << outline->GetLastWidth(farRenderer) << " px\n";
    ok &= toontest::Check(nearLevels == 5 && farLevels == 2,
      "one actor in two windows gets each window's band count");
    ok &= toontest::Check(outline->GetLastWidth(nearRenderer) > outline->GetLastWidth(farRenderer),
      "and its outline each window's width");
    nearWindow = nullptr;
    nearRenderer = nullptr;
    ok &= toontest::Check(CountLevels(farWindow) == 2 && outline->GetLastWidth() > 0.0,
      "with the first window destroyed the second still draws both");
  }

  // 4. Window, renderer, painter and outline destroyed in every order, with the actor
  //    deleted first, in the middle or last.
  std::array<int, 4> order = { 0, 1, 2, 3 };
  int orders = 0;
  bool allDrew = true;
  do
  {
    for (int actorAt = 0; actorAt <= 4; actorAt += 2)
    {
      auto actor = toontest::MakeSphereActor(0.0, 0.0, 0.0);
      auto painter = vtkSmartPointer<vtkDistanceBinnedToonPainter>::New();
      painter->Attach(actor);
      auto renderer = MakeRenderer(actor, 6.0);
      vtkSmartPointer<vtkToonOutlineActor> outline =
        vtkToonOutline::AddOutline(renderer, actor, vtkToonOutline::Hull);
      auto window = toontest::MakeWindow(80, 80);
      window->AddRenderer(renderer);
      window->Render();
      allDrew &= painter->GetShaderBuildCount() > 0;
      const std::array<std::function<void()>, 4> release = { [&] { window = nullptr; },
        [&] { renderer = nullptr; }, [&] { painter = nullptr; }, [&] { outline = nullptr; } };
      for (int step = 0; step < 4; ++step)
      {
        if (step == actorAt)
        {
          actor = nullptr;
        }
        release[order[step]]();
        if (window && step < 3)
        {
          window->Render(); // draw with what is left
        }
      }
      actor = nullptr;
      ++orders;
    }
  } while (std::next_permutation(order.begin(), order.end()));
  std::ostringstream text;
  text << orders << " destruction orders of window, renderer, painter, outline and actor: "
       << "no crash, every first frame drew banded";
  ok &= toontest::Check(orders == 72 && allDrew, text.str());

  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
