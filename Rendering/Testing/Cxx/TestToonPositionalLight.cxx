// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Banding works with VTK's positional-light shader (lighting complexity 3): a
// spot light and a point light beside the sphere. Plain shading shows many
// brightness levels; banded shading at most 4 (the forced band count).
#include "vtkActor.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkToonDistanceMapping.h"

#include "vtkToonTestUtilities.h"

#include <set>

namespace
{
size_t Shades(vtkRenderWindow* window)
{
  const toontest::Image image = toontest::Capture(window);
  const toontest::RGB black = { 0, 0, 0 };
  return toontest::Levels(
    image, toontest::Region{ 0, 0, image.Width, image.Height }, toontest::NotBackground(black))
    .size();
}
}

int TestToonPositionalLight(int, char*[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  auto actor = toontest::MakeSphereActor(0.0, 0.0, 0.0);
  actor->GetProperty()->SetColor(1.0, 1.0, 1.0);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> spot;
  spot->SetPositional(true);
  spot->SetPosition(2.0, 2.0, 3.0);
  spot->SetFocalPoint(0.0, 0.0, 0.0);
  spot->SetConeAngle(30.0);
  spot->SetAttenuationValues(1.0, 0.0, 0.0);
  renderer->AddLight(spot);
  vtkNew<vtkLight> point;
  point->SetPositional(true);
  point->SetPosition(-3.0, 0.0, 2.0);
  point->SetConeAngle(180.0);
  point->SetIntensity(0.5);
  renderer->AddLight(point);
  toontest::LookDownZ(renderer, 0.0, 0.0, 6.0);
  auto window = toontest::MakeWindow(200, 200);
  window->AddRenderer(renderer);

  const size_t plainShades = Shades(window);
  vtkNew<vtkDistanceBinnedToonPainter> painter;
  painter->SetMinimumBands(4);
  painter->SetMaximumBands(4);
  bool ok = painter->Attach(actor);
  const size_t toonShades = Shades(window);
  std::cout << "positional lights: " << plainShades << " shades plain, " << toonShades
            << " banded\n";
  ok &= toontest::Check(plainShades > 20, "plain shading under positional lights is smooth");
  ok &= toontest::Check(toonShades >= 2 && toonShades <= 4,
    "banded shading under a spot and a point light shows 2 to 4 shades");
  ok &=
    toontest::Check(painter->GetShaderBuildCount() > 0, "the positional-light shader was built");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
