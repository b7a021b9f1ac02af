// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
//
// toon-soak: a long run that a viewer left open all day would make, to see that memory and
// frame time do not grow with history.
//
// Phase 1: FRAMES frames of a scene of 24 cel-shaded actors with silhouette and hull
// outlines, the camera orbiting and dollying, and every band, outline and distance setting
// changing from frame to frame, on a path that repeats every 1,000 frames. Phase 2: ACTORS
// actors added and removed, each with its own painter and outline.
//
// Printed: resident memory every 1,000 frames (every 100 actors), with the median frame time
// of the first 100 frames of each 1,000 (the same poses and settings every time); the frame
// time of frames 1001-1100 against that of the last 1,000's first 100 frames (frames 1-100
// are printed too, but they hold the first frame's shader builds and uploads), and the CPU
// time per frame of the same frames (all threads), which waits for no other process.
//
// The control: every frame, a second window draws the same 24 spheres with plain VTK (no
// painter, no outline) from the same camera, timed on its own. VTK 9.1 on Mesa's llvmpipe
// slowed down with the number of frames drawn in one earlier measurement (plain VTK alone:
// 6.4 ms over its first 50 frames, 17.0 ms over frames 1001-1050 of the same camera path), and
// a shared machine's load comes and goes, so ToonVTK's own growth is measured against the
// control: each timed frame gives the ratio of our frame to the control's frame drawn right
// after it, each cycle the median of its 100 ratios, and the bound is on the median of the
// last three cycles' ratios against that of the first three from frame 1000 (as for memory).
// Exit code 1 when it grows by more than TIME-LIMIT percent (--time-limit none: printed only,
// as ctest runs it: no timed tests).
//
// What the bound is on: the middle of resident memory. Exit code 1 when the median of the
// last three samples exceeds the median of the first three samples from frame 1000 (from
// actor 100) by more than LIMIT percent. A leak raises every sample, the median with them;
// what llvmpipe allocates while it draws a frame comes and goes from one sample to the next
// (up to +-4 MB on a 160 MB process with this scene, with no trend: valgrind's massif puts
// every byte that varies inside Mesa, under vtkOpenGLPolyDataMapper::RenderPieceDraw's draw
// calls), so the largest single sample is printed but not bounded. The counters that must stay
// constant over frames (observers, OpenGL objects) are checked by TestToonOutlineSteadyState.
//
//   build/toon-run build/bin/toon-soak [--frames 10000] [--actors 1000] [--limit 5]
//                                      [--time-limit 25|none]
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

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <ctime>
#include <unistd.h>
#include <utility>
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

/// CPU time of this process (all its threads: VTK's and llvmpipe's), in ms. On a loaded
/// machine wall time waits for the cores; this counts only the work done.
double ProcessCpuMs()
{
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return 1000.0 * static_cast<double>(now.tv_sec) + 1e-6 * static_cast<double>(now.tv_nsec);
}

/// Growth from `base` to `value`, in percent.
double Growth(double base, double value)
{
  return base > 0.0 ? 100.0 * (value - base) / base : 0.0;
}

/// The median of `values` (which it sorts).
double Median(std::vector<double>& values)
{
  if (values.empty())
  {
    return 0.0;
  }
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

/// The medians of the first three and of the last three samples (of the first and the last
/// when there are fewer than six); {0, 0} for none.
std::pair<double, double> EndMedians(const std::vector<double>& samples)
{
  if (samples.empty())
  {
    return { 0.0, 0.0 };
  }
  const size_t k = std::max<size_t>(1, std::min<size_t>(3, samples.size() / 2));
  std::vector<double> first(samples.begin(), samples.begin() + k);
  std::vector<double> last(samples.end() - k, samples.end());
  return { Median(first), Median(last) };
}

/// Growth of the middle: the median of the last three samples against the median of the
/// first three (EndMedians()), in percent.
double MedianGrowth(const std::vector<double>& samples)
{
  const std::pair<double, double> ends = EndMedians(samples);
  return Growth(ends.first, ends.second);
}
}

int main(int argc, char* argv[])
{
  int frames = 10000;
  int actorsToCycle = 1000;
  double limit = 5.0;
  double timeLimit = 25.0; // <= 0: printed, not bounded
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
    else if (option == "--time-limit")
    {
      const std::string value = argv[i + 1];
      timeLimit = value == "none" ? 0.0 : std::atof(value.c_str());
      if (value != "none" && !(timeLimit > 0.0))
      {
        std::cerr << "toon-soak: --time-limit must be a percentage > 0 or none\n";
        return 2;
      }
    }
    else
    {
      std::cerr << "toon-soak: unknown option " << option << "\n";
      return 2;
    }
  }
  if (argc % 2 == 0)
  {
    std::cerr << "toon-soak: " << argv[argc - 1] << " needs a value\n";
    return 2;
  }
  if (frames < 2000 || actorsToCycle < 100 || !(limit > 0.0))
  {
    std::cerr << "toon-soak: --frames must be >= 2000, --actors >= 100, --limit > 0\n";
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
  // The control: the same spheres, plain VTK, the same camera, in a window of its own.
  vtkNew<vtkRenderer> plainRenderer;
  plainRenderer->SetBackground(1.0, 1.0, 1.0);
  plainRenderer->SetActiveCamera(renderer->GetActiveCamera());
  vtkNew<vtkRenderWindow> plainWindow;
  plainWindow->SetOffScreenRendering(1);
  plainWindow->SetMultiSamples(0);
  plainWindow->SetSize(200, 200);
  plainWindow->AddRenderer(plainRenderer);
  for (const auto& actor : actors)
  {
    const double* position = actor->GetPosition();
    plainRenderer->AddActor(MakeActor(sphere, position[0], position[1], position[2]));
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkToonDistanceMapping* bands = painter->GetBandMapping();
  vtkToonDistanceReference* reference = painter->GetDistanceReference();

  std::cout << "phase 1: " << frames << " frames, " << actors.size()
            << " actors with outlines, every setting changing\n";
  vtkNew<vtkTimerLog> timer;
  double baseline = 0.0;
  double worst = 0.0;
  std::vector<double> samples;
  // Median frame time of the first 100 frames of each cycle: the median, as one frame in
  // which another process took the cores must not move it.
  std::vector<double> cycleMs;
  std::vector<double> frameMs;
  // The same for the plain control window, and the median of the per-frame ratios.
  std::vector<double> plainCycleMs;
  std::vector<double> plainFrameMs;
  std::vector<double> cycleRatios;
  std::vector<double> frameRatios;
  // CPU time per frame over the same frames.
  std::vector<double> cycleCpuMs;
  double cpuStart = 0.0;
  // The camera path and every setting repeat every Cycle frames, so the samples taken once
  // a cycle (memory) and the first 100 frames of each cycle (frame time) compare the same
  // pictures: only history differs.
  constexpr int Cycle = 1000;
  constexpr int TimedFrames = 100;
  for (int frame = 0; frame < frames; ++frame)
  {
    const int phase = frame % Cycle;
    const double t = 2.0 * 3.14159265358979 * phase / Cycle;
    camera->SetPosition(
      18.0 * std::sin(t), 3.0 * std::sin(3.0 * t), 18.0 * std::cos(t) + 6.0 * std::sin(2.0 * t));
    camera->SetFocalPoint(0.0, 0.0, -4.0);
    renderer->ResetCameraClippingRange();
    plainRenderer->ResetCameraClippingRange();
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
    if (phase == 0)
    {
      cpuStart = ProcessCpuMs();
    }
    const double start = timer->GetUniversalTime();
    window->Render();
    const double middle = timer->GetUniversalTime();
    const double cpuMiddle = ProcessCpuMs();
    plainWindow->Render();
    const double end = timer->GetUniversalTime();
    if (phase < TimedFrames)
    {
      frameMs.push_back(1000.0 * (middle - start));
      plainFrameMs.push_back(1000.0 * (end - middle));
      frameRatios.push_back((middle - start) / std::max(end - middle, 1e-9));
      // CPU time of ours only: the control's frame is taken out.
      cpuStart += ProcessCpuMs() - cpuMiddle;
      if (phase == TimedFrames - 1)
      {
        cycleMs.push_back(Median(frameMs));
        plainCycleMs.push_back(Median(plainFrameMs));
        cycleRatios.push_back(Median(frameRatios));
        frameRatios.clear();
        cycleCpuMs.push_back((ProcessCpuMs() - cpuStart) / TimedFrames);
        frameMs.clear();
        plainFrameMs.clear();
      }
    }
    if ((frame + 1) % Cycle == 0)
    {
      const double rss = ResidentMiB();
      if (frame + 1 == Cycle)
      {
        baseline = rss;
      }
      samples.push_back(rss);
      worst = std::max(worst, Growth(baseline, rss));
      std::printf("  frame %6d: resident %8.1f MiB (%+.1f%% since frame 1000), frame time "
                  "%.2f ms, CPU %.2f ms, plain VTK %.2f ms, ours / plain %.2f (frames %d-%d)\n",
        frame + 1, rss, Growth(baseline, rss), cycleMs.back(), cycleCpuMs.back(),
        plainCycleMs.back(), cycleRatios.back(), frame + 2 - Cycle,
        frame + 1 - Cycle + TimedFrames);
      std::fflush(stdout);
    }
  }
  const double startMs = cycleMs.size() > 1 ? cycleMs[1] : cycleMs.front();
  const double endMs = cycleMs.back();
  const int lastCycleStart = static_cast<int>(cycleMs.size() - 1) * Cycle;
  std::printf("  frame time: %.2f ms over frames 1-100 (first frame's shader builds included), "
              "%.2f ms over frames 1001-1100, %.2f ms over frames %d-%d (medians; the same "
              "camera and settings; ratio end / 1001-1100 %.2f)\n",
    cycleMs.front(), startMs, endMs, lastCycleStart + 1, lastCycleStart + TimedFrames,
    startMs > 0.0 ? endMs / startMs : 0.0);
  const double startCpuMs = cycleCpuMs.size() > 1 ? cycleCpuMs[1] : cycleCpuMs.front();
  std::printf("  CPU time per frame: %.2f ms over frames 1001-1100, %.2f ms over frames %d-%d "
              "(ratio %.2f)\n",
    startCpuMs, cycleCpuMs.back(), lastCycleStart + 1, lastCycleStart + TimedFrames,
    startCpuMs > 0.0 ? cycleCpuMs.back() / startCpuMs : 0.0);
  // Ours over the control's: the median of the last three cycles' ratios against the first
  // three's from frame 1000 (cycle 1-100 holds the first frame's builds).
  const double plainStartMs = plainCycleMs[1];
  const double plainEndMs = plainCycleMs.back();
  const std::vector<double> laterRatios(cycleRatios.begin() + 1, cycleRatios.end());
  const std::pair<double, double> ratios = EndMedians(laterRatios);
  const double startRatio = ratios.first;
  const double endRatio = ratios.second;
  const double ratioGrowth = Growth(startRatio, endRatio);
  const bool timeOk = timeLimit <= 0.0 || ratioGrowth <= timeLimit;
  std::printf("  plain VTK control: %.2f ms over frames 1001-1100, %.2f ms over frames %d-%d "
              "(ratio %.2f); ours / plain (per-frame pairs), median of the first three cycles "
              "from frame 1000 %.2f, of the last three %.2f: %+.1f%% (%s)\n",
    plainStartMs, plainEndMs, lastCycleStart + 1, lastCycleStart + TimedFrames,
    plainEndMs / plainStartMs, startRatio, endRatio, ratioGrowth,
    timeLimit <= 0.0 ? "not bounded"
                     : (std::string("limit ") + std::to_string(static_cast<int>(timeLimit)) +
                         "%: " + (timeOk ? "ok" : "FAILED"))
                         .c_str());
  const double middleGrowth = MedianGrowth(samples);
  const bool framesOk = middleGrowth <= limit && timeOk;
  std::printf("  resident median, last three samples against first three: %+.1f%% (limit %.1f%%): %s; "
              "largest single sample %+.1f%% (not bounded)\n",
    middleGrowth, limit, middleGrowth <= limit ? "ok" : "FAILED", worst);

  std::cout << "phase 2: " << actorsToCycle << " actors added and removed, each with a painter "
                                              "and an outline\n";
  double actorBaseline = 0.0;
  double actorWorst = 0.0;
  std::vector<double> actorSamples;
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
      actorSamples.push_back(rss);
      actorWorst = std::max(actorWorst, Growth(actorBaseline, rss));
      std::printf("  actor %5d: resident %8.1f MiB (%+.1f%% since actor 100)\n", i + 1, rss,
        Growth(actorBaseline, rss));
      std::fflush(stdout);
    }
  }
  const double actorMiddleGrowth = MedianGrowth(actorSamples);
  const bool actorsOk = actorMiddleGrowth <= limit;
  std::printf("  resident median, last three samples against first three: %+.1f%% (limit %.1f%%): %s; "
              "largest single sample %+.1f%% (not bounded)\n",
    actorMiddleGrowth, limit, actorsOk ? "ok" : "FAILED", actorWorst);
  return framesOk && actorsOk ? EXIT_SUCCESS : EXIT_FAILURE;
}
