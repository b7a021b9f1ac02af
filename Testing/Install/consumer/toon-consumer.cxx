// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// The README's minimal pipeline, built against the installed ToonVTK.
#include <vtkActor.h>
#include <vtkDistanceBinnedToonPainter.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkToonDistanceMapping.h>
#include <vtkToonRenderEnvironment.h>

#include <cstdlib>
#include <iostream>

int main()
{
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);

  vtkNew<vtkDistanceBinnedToonPainter> painter;
  painter->GetBandMapping()->SetK(20.0); // 20 / distance bands, clamped to [2, 8]
  if (!painter->Attach(actor))
  {
    return EXIT_FAILURE;
  }
  if (!vtkToonRenderEnvironment::CanRender())
  {
    std::cout << "attached; not rendering: " << vtkToonRenderEnvironment::GetCannotRenderReason()
              << "\n";
    return EXIT_SUCCESS;
  }
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->AddRenderer(renderer);
  window->Render();
  const double bands = painter->GetBandCount(actor);
  std::cout << "distance " << painter->GetDistance(actor) << ", bands " << bands << "\n";
  return bands >= 2 && bands <= 8 ? EXIT_SUCCESS : EXIT_FAILURE;
}
