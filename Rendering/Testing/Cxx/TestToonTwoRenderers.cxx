// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// The same actor in two renderers whose cameras stand at different distances
// gets its own band count in each: 36 / 5 gives 7 bands on the left, 36 / 15
// gives 2 on the right. The numeric check counts the levels in each viewport.
#include "vtkActor.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkNew.h"
#include "vtkRenderer.h"
#include "vtkToonDistanceMapping.h"

#include "vtkToonTestUtilities.h"

int TestToonTwoRenderers(int argc, char* argv[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  auto actor = toontest::MakeSphereActor(0.0, 0.0, 0.0);

  vtkNew<vtkRenderer> nearRenderer;
  nearRenderer->SetViewport(0.0, 0.0, 0.5, 1.0);
  vtkNew<vtkRenderer> farRenderer;
  farRenderer->SetViewport(0.5, 0.0, 1.0, 1.0);
  for (vtkRenderer* renderer : { nearRenderer.Get(), farRenderer.Get() })
  {
    renderer->SetBackground(1.0, 1.0, 1.0);
    renderer->AddActor(actor);
    toontest::UseSideLight(renderer);
  }
  toontest::LookDownZ(nearRenderer, 0.0, 0.0, 5.0);
  toontest::LookDownZ(farRenderer, 0.0, 0.0, 15.0);

  auto window = toontest::MakeWindow(500, 250);
  window->AddRenderer(nearRenderer);
  window->AddRenderer(farRenderer);

  vtkNew<vtkDistanceBinnedToonPainter> painter;
  painter->GetBandMapping()->SetK(36.0);
  bool ok = painter->Attach(actor);

  const toontest::Image image = toontest::Capture(window);
  const toontest::RGB white = { 255, 255, 255 };
  const auto nearLevels = toontest::Levels(image,
    toontest::ScreenRegion(nearRenderer, actor->GetBounds()),
    toontest::NotBackground(white));
  const auto farLevels = toontest::Levels(image,
    toontest::ScreenRegion(farRenderer, actor->GetBounds()),
    toontest::NotBackground(white),
    4);
  const double nearBands = painter->GetBandCount(actor, nearRenderer);
  const double farBands = painter->GetBandCount(actor, farRenderer);
  std::cout << "near renderer: " << nearBands << " bands, " << nearLevels.size() << " levels\n"
            << "far renderer:  " << farBands << " bands, " << farLevels.size() << " levels\n";

  ok &= toontest::Check(painter->GetDistance(actor, nearRenderer) == 5.0 &&
      painter->GetDistance(actor, farRenderer) == 15.0,
    "each renderer measures the distance from its own camera (5 and 15)");
  ok &= toontest::Check(nearBands == 7 && farBands == 2, "36/5 gives 7 bands, 36/15 gives 2");
  ok &= toontest::Check(nearLevels.size() == 7, "the near view shows 7 levels");
  ok &= toontest::Check(farLevels.size() == 2, "the far view shows 2 levels");
  ok &= toontest::Check(toontest::CompareWithBaseline(argc, argv, window),
    "the picture matches the baseline TestToonTwoRenderers.png");

  // The very first frame is right too, whatever order the actor was added to
  // the renderers in and whether the painter knew them at Attach: a fresh
  // actor, attached before it is in any renderer, added to the far one first.
  auto other = toontest::MakeSphereActor(0.0, 0.0, 0.0);
  vtkNew<vtkDistanceBinnedToonPainter> fresh;
  fresh->GetBandMapping()->SetK(36.0);
  ok &= fresh->Attach(other);
  nearRenderer->RemoveActor(actor);
  farRenderer->RemoveActor(actor);
  farRenderer->AddActor(other);
  nearRenderer->AddActor(other);
  window->Render();
  std::cout << "first frame, added far first: near " << fresh->GetBandCount(other, nearRenderer)
            << " bands, far " << fresh->GetBandCount(other, farRenderer) << " bands\n";
  ok &= toontest::Check(fresh->GetBandCount(other, nearRenderer) == 7 &&
      fresh->GetBandCount(other, farRenderer) == 2,
    "on the first frame each renderer already uses its own camera (7 and 2 bands)");

  // One renderer, then two, then one again: while one renderer holds the actor the painter
  // computes its band count per draw, while two do the shader does; each change rebuilds the
  // actor's shaders once, in the other form, before its next draw, and the picture keeps
  // each camera's band count.
  nearRenderer->RemoveActor(other);
  farRenderer->RemoveActor(other);
  auto third = toontest::MakeSphereActor(0.0, 0.0, 0.0);
  vtkNew<vtkDistanceBinnedToonPainter> switching;
  switching->GetBandMapping()->SetK(36.0);
  ok &= switching->Attach(third);
  const auto levelsIn = [&](const toontest::Image& picture, vtkRenderer* renderer)
  {
    return toontest::Levels(picture,
      toontest::ScreenRegion(renderer, third->GetBounds()),
      toontest::NotBackground(white),
      4)
      .size();
  };
  nearRenderer->AddActor(third);
  const toontest::Image one = toontest::Capture(window);
  const int oneBuilds = switching->GetShaderBuildCount();
  farRenderer->AddActor(third);
  const toontest::Image two = toontest::Capture(window);
  const int twoBuilds = switching->GetShaderBuildCount();
  farRenderer->RemoveActor(third);
  const toontest::Image back = toontest::Capture(window);
  const int backBuilds = switching->GetShaderBuildCount();
  std::cout << "one renderer: " << levelsIn(one, nearRenderer) << " levels, " << oneBuilds
            << " builds; two: " << levelsIn(two, nearRenderer) << " and "
            << levelsIn(two, farRenderer) << " levels, " << twoBuilds
            << " builds; one again: " << levelsIn(back, nearRenderer) << " levels, "
            << backBuilds << " builds\n";
  ok &= toontest::Check(levelsIn(one, nearRenderer) == 7 && levelsIn(two, nearRenderer) == 7 &&
      levelsIn(two, farRenderer) == 2 && levelsIn(back, nearRenderer) == 7,
    "7 levels near and 2 far, in one renderer, in two and in one again");
  ok &= toontest::Check(oneBuilds == 1 && twoBuilds == 2 && backBuilds == 3,
    "one shader build, then one more at each change of the renderers holding the actor");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
