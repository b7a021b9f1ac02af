// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Banding works with every light set-up and interpolation: a white sphere under
// a vtkLightKit (several lights of different colours), drawn flat, Gouraud and
// Phong side by side, 4 bands forced. Plain VTK shading shows hundreds of grey
// levels; banded shading shows at most 4 brightness levels (the brightest
// channel of a white object is its band level times the light).
#include "vtkActor.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkLightKit.h"
#include "vtkNew.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkToonDistanceMapping.h"

#include "vtkToonTestUtilities.h"

#include <set>

namespace
{
// Distinct values of the brightest channel covering at least 20 pixels.
size_t BrightnessLevels(const toontest::Image& image, const toontest::Region& region)
{
  std::map<int, int> counts;
  for (int y = region.Y0; y < region.Y1; ++y)
  {
    for (int x = region.X0; x < region.X1; ++x)
    {
      const toontest::RGB& p = image.At(x, y);
      if (p != toontest::RGB{ 0, 0, 0 })
      {
        ++counts[std::max(p[0], std::max(p[1], p[2])) / 3]; // 3 grey values a bin
      }
    }
  }
  size_t levels = 0;
  for (const auto& c : counts)
  {
    levels += c.second >= 20 ? 1 : 0;
  }
  return levels;
}
}

int TestToonLighting(int argc, char* argv[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  vtkNew<vtkLightKit> lightKit;
  lightKit->AddLightsToRenderer(renderer);

  const char* names[] = { "flat", "Gouraud", "Phong" };
  vtkSmartPointer<vtkActor> actors[3];
  vtkNew<vtkDistanceBinnedToonPainter> painter;
  painter->SetMinimumBands(4);
  painter->SetMaximumBands(4);
  bool ok = true;
  for (int i = 0; i < 3; ++i)
  {
    actors[i] = toontest::MakeSphereActor(-2.4 + 2.4 * i, 0.0, 0.0, 1.0, 48);
    actors[i]->GetProperty()->SetColor(1.0, 1.0, 1.0);
    actors[i]->GetProperty()->SetInterpolation(i); // VTK_FLAT, VTK_GOURAUD, VTK_PHONG
    renderer->AddActor(actors[i]);
    ok &= painter->Attach(actors[i]);
  }
  toontest::LookDownZ(renderer, 0.0, 0.0, 12.0);
  auto window = toontest::MakeWindow(480, 200);
  window->AddRenderer(renderer);

  // Plain shading first, to show what the check tells apart.
  painter->DetachAll();
  toontest::Image image = toontest::Capture(window);
  const size_t plainLevels =
    BrightnessLevels(image, toontest::ScreenRegion(renderer, actors[1]->GetBounds()));
  for (auto& actor : actors)
  {
    painter->Attach(actor);
  }
  image = toontest::Capture(window);
  std::cout << "plain Gouraud sphere: " << plainLevels << " brightness levels\n";
  ok &= toontest::Check(plainLevels > 20, "plain VTK shading shows many brightness levels");
  for (int i = 0; i < 3; ++i)
  {
    const size_t levels =
      BrightnessLevels(image, toontest::ScreenRegion(renderer, actors[i]->GetBounds()));
    std::cout << names[i] << ": " << levels << " brightness levels\n";
    ok &= toontest::Check(levels >= 2 && levels <= 4,
      std::string(names[i]) + " interpolation under a light kit shows 2 to 4 levels");
  }
  ok &= toontest::Check(toontest::CompareWithBaseline(argc, argv, window),
    "the picture matches the baseline TestToonLighting.png");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
