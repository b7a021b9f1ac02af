// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// The original design's demonstration: the same model near and far. With
// K / d = 36 / d the near sphere (d = 6.1) gets 6 bands and the far one
// (d = 16.3) gets 2. The numeric check counts the distinct shading levels in
// each sphere's pixels: 6 near, 2 far, and then the highlight as one more.
#include "vtkActor.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkNew.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkToonDistanceMapping.h"

#include "vtkToonTestUtilities.h"

int TestToonNearFar(int argc, char* argv[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }

  auto nearActor = toontest::MakeSphereActor(-1.3, 0.0, -6.0);
  auto farActor = toontest::MakeSphereActor(3.0, 0.0, -16.0);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->AddActor(nearActor);
  renderer->AddActor(farActor);
  toontest::LookDownZ(renderer, 0.0, 0.0, 0.0);
  auto window = toontest::MakeWindow(480, 300);
  window->AddRenderer(renderer);

  vtkNew<vtkDistanceBinnedToonPainter> painter;
  painter->GetBandMapping()->SetModeToInverseDistance();
  painter->GetBandMapping()->SetK(36.0);
  painter->SetMinimumBands(2);
  painter->SetMaximumBands(8);
  bool ok = painter->Attach(nearActor) && painter->Attach(farActor);

  toontest::Image image = toontest::Capture(window);
  const toontest::RGB white = { 255, 255, 255 };
  const auto nearRegion = toontest::ScreenRegion(renderer, nearActor->GetBounds());
  const auto farRegion = toontest::ScreenRegion(renderer, farActor->GetBounds());
  const auto nearLevels = toontest::Levels(image, nearRegion, toontest::NotBackground(white));
  const auto farLevels = toontest::Levels(image, farRegion, toontest::NotBackground(white), 4);

  std::cout << "near: distance " << painter->GetDistance(nearActor) << ", bands "
            << painter->GetBandCount(nearActor) << ", levels " << nearLevels.size() << "\n"
            << "far:  distance " << painter->GetDistance(farActor) << ", bands "
            << painter->GetBandCount(farActor) << ", levels " << farLevels.size() << "\n";

  ok &=
    toontest::Check(std::abs(painter->GetDistance(nearActor) - std::sqrt(1.69 + 36.0)) < 1e-6,
      "the near actor's distance is measured to its bounds centre");
  ok &= toontest::Check(painter->GetBandCount(nearActor) == 6, "K/d: 36 / 6.14 gives 6 bands");
  ok &= toontest::Check(painter->GetBandCount(farActor) == 2, "K/d: 36 / 16.3 gives 2 bands");
  ok &= toontest::Check(nearLevels.size() == 6, "the near sphere shows 6 shading levels");
  ok &= toontest::Check(farLevels.size() == 2, "the far sphere shows 2 shading levels");
  ok &= toontest::Check(nearLevels.size() > farLevels.size(), "near shows more levels than far");

  // Every level keeps the orange colour: red > green > blue in each band.
  bool orange = true;
  for (const auto& level : nearLevels)
  {
    orange &= level.first[0] > level.first[1] && level.first[1] > level.first[2];
  }
  ok &= toontest::Check(orange, "every band keeps the actor's colour");

  ok &= toontest::Check(toontest::CompareWithBaseline(argc, argv, window),
    "the picture matches the baseline TestToonNearFar.png");

  // The highlight is quantized on its own: one hard spot, one more level.
  nearActor->GetProperty()->SetSpecular(0.6);
  nearActor->GetProperty()->SetSpecularPower(30.0);
  image = toontest::Capture(window);
  const auto withSpot = toontest::Levels(image, nearRegion, toontest::NotBackground(white));
  ok &= toontest::Check(withSpot.size() == 7, "a hard specular spot adds exactly one level (7)");

  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
