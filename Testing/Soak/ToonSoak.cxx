// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
//
// toon-soak: a long run that a viewer left open all day would make, to see that memory and
// frame time do not grow with history.
//
// Phase 1: FRAMES frames of a scene of 24 cel-shaded actors with silhouette and hull
// outlines, the camera orbiting and dollying, and every band, outline and distance setting
// changing from frame to frame. Phase 2: ACTORS actors added and removed, each with its own
// painter and outline. Resident memory is printed every 1,000 frames (every 100 actors),
// and frame time at the start and the end. Exit code 1 when resident memory grows by more
// than LIMIT percent after the first 1,000 frames (after the first 100 actors).
//
//   build/toon-run build/bin/toon-soak [--frames 10000] [--actors 1000] [--limit 5]
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTimerLog.h"
#include "vtkToonDistanceMapping.h"
#include "vtkToonDistanceReference.h"
#include "vtkToonOutline.h"
#include "vtkToonOutlineActor.h"
#include "vtkToonRenderEnvironment.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
/// Resident memory of this process, in MiB (/proc/self/statm).
double ResidentMiB()
{
  long pages = 0;
  long resident = 0;
  if (FILE* statm = std::fopen("/proc/self/statm", "r"))
  {
    if (std::fscanf(statm, "%ld %ld", &pages, &resident) != 2)
    {
      resident = 0;
    }
    std::fclose(statm);
  }
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1048576.0;
}

vtkSmartPointer<vtkActor> MakeActor(vtkSphereSource* source, double x, double y, double z)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->SetPosition(x, y, z);
  actor->GetProperty()->SetColor(0.95, 0.55, 0.2);
  actor->GetProperty()->SetSpecular(0.3);
  return actor;
}

/// Growth from `base` to `value`, in percent.
double Growth(double base, double value)
{
  return base > 0.0 ? 100.0 * (value - base) / base : 0.0;
}
}

int main(int argc, char* argv[])
{
  int frames = 10000;
  int actorsToCycle = 1000;
  double limit = 5.0;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const std::string option = argv[i];
    if (option == "--frames")
    {
      frames = std::atoi(argv[i + 1]);
    }
    else if (option == "--actors")
    {
      actorsToCycle = std::atoi(argv[i + 1]);
    }
    else if (option == "--limit")
    {
      limit = std::atof(argv[i + 1]);
    }
    else
    {
      std::cerr << "toon-soak: unknown option " << option << "\n";
      return 2;
    }
  }
  if (frames < 1000 || actorsToCycle < 100 || !(limit > 0.0))
  {
    std::cerr << "toon-soak: --frames must be >= 1000, --actors >= 100, --limit > 0\n";
    return 2;
  }
  if (!vtkToonRenderEnvironment::CanRender())
  {
    std::cerr << "toon-soak: cannot render: " << vtkToonRenderEnvironment::GetCannotRenderReason()
              << "\n";
    return 1;
  }

  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(32);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(200, 200);
  window->AddRenderer(renderer);

  vtkNew<vtkDistanceBinnedToonPainter> painter;
  std::vector<vtkSmartPointer<vtkActor>> actors;
  std::vector<vtkSmartPointer<vtkToonOutlineActor>> outlines;
  for (int i = 0; i < 24; ++i)
  {
    auto actor = MakeActor(sphere, (i % 6) * 2.5 - 6.0, (i / 6) * 2.5 - 4.0, -(i % 4) * 3.0);
    renderer->AddActor(actor);
    painter->Attach(actor);
    const int kind = i % 2 ? vtkToonOutline::Hull : vtkToonOutline::Silhouette;
    vtkSmartPointer<vtkToonOutlineActor> outline =
      vtkToonOutline::AddOutline(renderer, actor, kind);
    outline->SetDistanceReference(painter->GetDistanceReference());
    actors.push_back(actor);
    outlines.push_back(outline);
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkToonDistanceMapping* bands = painter->GetBandMapping();
  vtkToonDistanceReference* reference = painter->GetDistanceReference();

  std::cout << "phase 1: " << frames << " frames, " << actors.size()
            << " actors with outlines, every setting changing\n";
  vtkNew<vtkTimerLog> timer;
  double baseline = 0.0;
  double worst = 0.0;
  double firstFrameMs = 0.0;
  double lastFrameMs = 0.0;
  double windowStart = 0.0;
  // The camera path and every setting repeat every Cycle frames, so the samples taken once
  // a cycle (memory) and the first 100 frames of the first and the last cycle (frame time)
  // compare the same pictures: only history differs.
  constexpr int Cycle = 1000;
  const int lastCycleStart = (frames / Cycle - 1) * Cycle;
  for (int frame = 0; frame < frames; ++frame)
  {
    const int phase = frame % Cycle;
    const double t = 2.0 * 3.14159265358979 * phase / Cycle;
    camera->SetPosition(
      18.0 * std::sin(t), 3.0 * std::sin(3.0 * t), 18.0 * std::cos(t) + 6.0 * std::sin(2.0 * t));
    camera->SetFocalPoint(0.0, 0.0, -4.0);
    renderer->ResetCameraClippingRange();
    bands->SetMode(phase % 3);
    bands->SetK(20.0 + 10.0 * std::sin(5.0 * t));
    bands->SetNearDistance(2.0 + (phase % 30) * 0.1);
    bands->SetFarDistance(30.0 + (phase % 100) * 0.1);
    bands->SetRange(1 + phase % 3, 4 + phase % 5);
    painter->SetSmoothTransitions(phase % 2 == 0);
    painter->SetQuantizeSpecular(phase % 5 != 0);
    painter->SetSpecularBands(1 + phase % 4);
    if (phase % 100 == 0)
    {
      const int step = phase / 100;
      reference->SetUnit(step % 2 == 0 ? vtkToonDistanceReference::WorldUnits
                                       : vtkToonDistanceReference::SceneSizeUnits);
      reference->SetSceneSize(step % 5 == 0 ? 0.0 : 10.0);
      if (step % 4 == 0)
      {
        reference->SetBounds(-8.0, 8.0, -5.0, 5.0, -10.0, 1.0);
      }
      else
      {
        reference->ClearBounds();
      }
    }
    for (auto& outline : outlines)
    {
      outline->GetWidthMapping()->SetK(8.0 + 4.0 * std::cos(7.0 * t));
      outline->SetMaximumWidth(2.0 + phase % 4);
      outline->SetOutlineColor(0.1 * (phase % 3), 0.0, 0.0);
    }
    if (frame % 100 == 0)
    {
      windowStart = timer->GetUniversalTime();
    }
    window->Render();
    if (frame % 100 == 99)
    {
      const double ms = 1000.0 * (timer->GetUniversalTime() - windowStart) / 100.0;
      if (frame == 99)
      {
        firstFrameMs = ms;
      }
      if (frame == lastCycleStart + 99)
      {
        lastFrameMs = ms;
      }
    }
    if ((frame + 1) % 1000 == 0)
    {
      const double rss = ResidentMiB();
      if (frame + 1 == 1000)
      {
        baseline = rss;
      }
      worst = std::max(worst, Growth(baseline, rss));
      std::printf("  frame %6d: resident %8.1f MiB (%+.1f%% since frame 1000)\n", frame + 1, rss,
        Growth(baseline, rss));
      std::fflush(stdout);
    }
  }
  std::printf("  frame time: %.2f ms over frames 1-100, %.2f ms over frames %d-%d (the same "
              "camera and settings; ratio %.2f)\n",
    firstFrameMs, lastFrameMs, lastCycleStart + 1, lastCycleStart + 100,
    firstFrameMs > 0.0 ? lastFrameMs / firstFrameMs : 0.0);
  const bool framesOk = worst <= limit;
  std::printf("  largest growth after frame 1000: %.1f%% (limit %.1f%%): %s\n", worst, limit,
    framesOk ? "ok" : "FAILED");

  std::cout << "phase 2: " << actorsToCycle << " actors added and removed, each with a painter "
                                              "and an outline\n";
  double actorBaseline = 0.0;
  double actorWorst = 0.0;
  for (int i = 0; i < actorsToCycle; ++i)
  {
    auto actor = MakeActor(sphere, 0.0, 0.0, -2.0);
    vtkNew<vtkDistanceBinnedToonPainter> own;
    own->Attach(actor);
    renderer->AddActor(actor);
    vtkToonOutlineActor* outline = vtkToonOutline::AddOutline(
      renderer, actor, i % 2 ? vtkToonOutline::Hull : vtkToonOutline::Silhouette);
    window->Render();
    renderer->RemoveActor(outline);
    renderer->RemoveActor(actor);
    if ((i + 1) % 100 == 0)
    {
      const double rss = ResidentMiB();
      if (i + 1 == 100)
      {
        actorBaseline = rss;
      }
      actorWorst = std::max(actorWorst, Growth(actorBaseline, rss));
      std::printf("  actor %5d: resident %8.1f MiB (%+.1f%% since actor 100)\n", i + 1, rss,
        Growth(actorBaseline, rss));
      std::fflush(stdout);
    }
  }
  const bool actorsOk = actorWorst <= limit;
  std::printf("  largest growth after actor 100: %.1f%% (limit %.1f%%): %s\n", actorWorst, limit,
    actorsOk ? "ok" : "FAILED");
  return framesOk && actorsOk ? EXIT_SUCCESS : EXIT_FAILURE;
}
