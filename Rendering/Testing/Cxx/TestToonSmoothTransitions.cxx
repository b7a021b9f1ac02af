// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// With SmoothTransitions on, the band count is fractional and the picture
// changes gradually while the camera moves; with it off, the picture pops when
// the band count steps from 7 to 6. Measured as the largest change of mean pixel
// value between consecutive frames of the same camera path.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkNew.h"
#include "vtkRenderer.h"
#include "vtkToonDistanceMapping.h"

#include "vtkToonTestUtilities.h"

#include <cmath>

namespace
{
double Difference(const toontest::Image& a, const toontest::Image& b)
{
  double sum = 0.0;
  for (size_t i = 0; i < a.Pixels.size(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      sum += std::abs(int(a.Pixels[i][c]) - int(b.Pixels[i][c]));
    }
  }
  return sum / (3.0 * a.Pixels.size());
}
}

int TestToonSmoothTransitions(int, char*[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  auto actor = toontest::MakeSphereActor(0.0, 0.0, 0.0);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->AddActor(actor);
  toontest::UseSideLight(renderer);
  auto window = toontest::MakeWindow(200, 200);
  window->AddRenderer(renderer);
  vtkNew<vtkDistanceBinnedToonPainter> painter;
  painter->GetBandMapping()->SetK(36.0);
  bool ok = painter->Attach(actor);

  // The camera moves from 5.3 to 5.8 (36/d from 6.79 to 6.21): the rounded band
  // count steps from 7 to 6 at d = 5.54. The sphere is kept the same size on
  // screen (view angle follows) so that only the shading changes.
  auto path = [&](bool smooth, std::vector<double>& bands)
  {
    painter->SetSmoothTransitions(smooth);
    double largest = 0.0;
    toontest::Image previous;
    for (int step = 0; step <= 20; ++step)
    {
      const double d = 5.3 + 0.025 * step;
      toontest::LookDownZ(renderer, 0.0, 0.0, d);
      renderer->GetActiveCamera()->SetViewAngle(2.0 * std::atan(1.2 / d) * 180.0 / M_PI);
      renderer->ResetCameraClippingRange();
      toontest::Image image = toontest::Capture(window);
      bands.push_back(painter->GetBandCount(actor));
      if (step > 0)
      {
        largest = std::max(largest, Difference(previous, image));
      }
      previous = std::move(image);
    }
    return largest;
  };

  std::vector<double> hardBands;
  std::vector<double> smoothBands;
  const double hardJump = path(false, hardBands);
  const double smoothJump = path(true, smoothBands);
  std::cout << "largest frame-to-frame change: " << hardJump << " rounded, " << smoothJump
            << " smooth\n";

  bool integral = true;
  bool fractional = false;
  bool decreasing = true;
  for (size_t i = 0; i < hardBands.size(); ++i)
  {
    integral &= hardBands[i] == std::round(hardBands[i]);
    fractional |= smoothBands[i] != std::round(smoothBands[i]);
    decreasing &= i == 0 || smoothBands[i] < smoothBands[i - 1];
  }
  ok &= toontest::Check(integral, "without smoothing every band count is an integer");
  ok &= toontest::Check(hardBands.front() == 7 && hardBands.back() == 6,
    "without smoothing the count steps from 7 to 6");
  ok &= toontest::Check(fractional && decreasing,
    "with smoothing the count is fractional and falls steadily with distance");
  ok &= toontest::Check(smoothJump * 2.0 < hardJump,
    "with smoothing the largest frame-to-frame change is under half the pop");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
