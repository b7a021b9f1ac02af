// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// The painter works on a vtkCompositePolyDataMapper2 too: a multiblock of two
// spheres drawn by one actor; 3 bands forced. Each block shows 3 levels.
#include "vtkActor.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkToonDistanceMapping.h"

#include "vtkToonTestUtilities.h"

int TestToonCompositeMapper(int, char*[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetNumberOfBlocks(2);
  for (unsigned int b = 0; b < 2; ++b)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(b == 0 ? -1.2 : 1.2, 0.0, 0.0);
    sphere->SetThetaResolution(64);
    sphere->SetPhiResolution(64);
    sphere->Update();
    blocks->SetBlock(b, sphere->GetOutput());
  }
  vtkNew<vtkCompositePolyDataMapper2> mapper;
  mapper->SetInputDataObject(blocks);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.3, 0.8, 0.4);
  actor->GetProperty()->SetAmbient(0.0);
  actor->GetProperty()->SetSpecular(0.0);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->AddActor(actor);
  toontest::LookDownZ(renderer, 0.0, 0.0, 8.0);
  auto window = toontest::MakeWindow(300, 160);
  window->AddRenderer(renderer);

  vtkNew<vtkDistanceBinnedToonPainter> painter;
  painter->SetMinimumBands(3);
  painter->SetMaximumBands(3);
  bool ok = painter->Attach(actor);
  const toontest::Image image = toontest::Capture(window);
  const toontest::RGB white = { 255, 255, 255 };
  const auto left =
    toontest::Levels(image, toontest::Region{ 0, 0, 150, 160 }, toontest::NotBackground(white));
  const auto right =
    toontest::Levels(image, toontest::Region{ 150, 0, 300, 160 }, toontest::NotBackground(white));
  std::cout << "left block " << left.size() << " levels, right block " << right.size()
            << " levels\n";
  ok &= toontest::Check(painter->GetBandCount(actor) == 3, "the actor was drawn with 3 bands");
  ok &= toontest::Check(left.size() == 3 && right.size() == 3, "both blocks show 3 levels");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
