// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Parts of a vtkAssembly are cel shaded too. VTK hands an assembly's property
// keys to its parts before drawing them, so the painter puts its pass on the
// assembly as well, and finds the renderer through the assembly. Two parts, one
// attached: the attached one shows 4 levels, the other plain shading.
#include "vtkActor.h"
#include "vtkAssembly.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkNew.h"
#include "vtkRenderer.h"
#include "vtkToonDistanceMapping.h"

#include "vtkToonTestUtilities.h"

int TestToonAssembly(int, char*[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  auto banded = toontest::MakeSphereActor(-1.2, 0.0, 0.0);
  auto plain = toontest::MakeSphereActor(1.2, 0.0, 0.0);
  vtkNew<vtkAssembly> assembly;
  assembly->AddPart(banded);
  assembly->AddPart(plain);
  assembly->SetPosition(0.0, 0.5, 0.0);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->AddActor(assembly);
  toontest::UseSideLight(renderer, 0.0, 1.0, 0.8);
  toontest::LookDownZ(renderer, 0.0, 0.5, 8.0);
  auto window = toontest::MakeWindow(300, 160);
  window->AddRenderer(renderer);

  vtkNew<vtkDistanceBinnedToonPainter> painter;
  painter->SetMinimumBands(4);
  painter->SetMaximumBands(4);
  bool ok = painter->Attach(banded);
  const toontest::Image image = toontest::Capture(window);
  const toontest::RGB white = { 255, 255, 255 };
  const auto left =
    toontest::Levels(image, toontest::Region{ 0, 0, 150, 160 }, toontest::NotBackground(white));
  const auto right =
    toontest::Levels(image, toontest::Region{ 150, 0, 300, 160 }, toontest::NotBackground(white));
  std::cout << "attached part: " << left.size() << " levels, distance "
            << painter->GetDistance(banded) << "; other part: " << right.size() << " levels\n";
  ok &= toontest::Check(painter->GetBandCount(banded) == 4, "the attached part was drawn");
  ok &= toontest::Check(std::abs(painter->GetDistance(banded) - std::sqrt(1.44 + 64.0)) < 1e-6,
    "its distance is measured to where the assembly puts it");
  ok &= toontest::Check(left.size() == 4, "the attached part shows 4 levels");
  ok &= toontest::Check(right.size() > 10, "the other part keeps VTK's smooth shading");

  painter->Detach(banded);
  const toontest::Image after = toontest::Capture(window);
  const auto detached =
    toontest::Levels(after, toontest::Region{ 0, 0, 150, 160 }, toontest::NotBackground(white));
  ok &= toontest::Check(detached.size() > 10, "after Detach the part is smooth again");

  // The other order: attached first, then put in an assembly, then in the renderer.
  auto early = toontest::MakeSphereActor(-1.2, 0.0, 0.0);
  vtkNew<vtkDistanceBinnedToonPainter> first;
  first->SetMinimumBands(4);
  first->SetMaximumBands(4);
  ok &= first->Attach(early);
  vtkNew<vtkAssembly> later;
  later->AddPart(early);
  later->SetPosition(0.0, 0.5, 0.0);
  renderer->RemoveActor(assembly);
  renderer->AddActor(later);
  const toontest::Image third = toontest::Capture(window);
  const auto earlyLevels =
    toontest::Levels(third, toontest::Region{ 0, 0, 150, 160 }, toontest::NotBackground(white));
  std::cout << "attached before joining an assembly: " << earlyLevels.size() << " levels, "
            << first->GetBandCount(early) << " bands, " << first->GetShaderBuildCount()
            << " shader builds\n";
  ok &= toontest::Check(earlyLevels.size() == 4 && first->GetBandCount(early) == 4,
    "a part attached before it joined its assembly is shaded on the first frame");
  ok &= toontest::Check(first->GetShaderBuildCount() == 1,
    "and its pass sits once on the shared keys: one shader build");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
