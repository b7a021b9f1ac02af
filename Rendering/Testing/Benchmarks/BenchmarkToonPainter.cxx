// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Frame time of a cel-shaded actor against the same actor with plain VTK
// shading, in one run, printed as a table and as ratios (toon / plain); and the
// screen outline's rows (see "Screen outline rows" below).
//
//   build/toon-run build/bin/BenchmarkToonPainter
//   build/toon-run build/bin/BenchmarkToonPainter --benchmark_filter=RenderScreenFrames
//
// Each frame rotates the camera (so the painter recomputes distance and band
// count for every draw) and waits for the GPU to finish.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkToonOutline.h"
#include "vtkToonRenderEnvironment.h"
#include "vtkToonScreenOutlinePass.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>

namespace
{
enum class Shading
{
  Plain,
  Toon
};

void RenderFrames(benchmark::State& state, Shading shading)
{
  const int resolution = static_cast<int>(state.range(0));
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->Update();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(800, 600);
  window->AddRenderer(renderer);
  vtkNew<vtkDistanceBinnedToonPainter> painter;
  if (shading == Shading::Toon)
  {
    painter->Attach(actor);
  }
  renderer->ResetCamera();
  window->Render(); // build shaders and buffers outside the timed loop
  for (auto _ : state)
  {
    renderer->GetActiveCamera()->Azimuth(1.0);
    window->Render();
    window->WaitForCompletion();
  }
  state.counters["triangles"] = static_cast<double>(sphere->GetOutput()->GetNumberOfPolys());
}

// Collects the mean real time of each run so that ratios can be printed.
class RatioReporter : public benchmark::ConsoleReporter
{
public:
  RatioReporter()
    : ConsoleReporter(OO_Tabular)
  {
  }
  std::map<std::string, double> Times;
  std::map<std::string, std::map<std::string, double>> Counters;
  void ReportRuns(const std::vector<Run>& runs) override
  {
    for (const Run& run : runs)
    {
      const std::string name = run.run_name.function_name + "/" + run.run_name.args;
      this->Times[name] = run.GetAdjustedRealTime();
      for (const auto& counter : run.counters)
      {
        this->Counters[name][counter.first] = counter.second.value;
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
};
}

// Sphere resolutions 64, 256 and 1024: 8k, 130k and 2.1M triangles. Real time,
// since llvmpipe or a GPU does the work outside this thread.
BENCHMARK_CAPTURE(RenderFrames, plain, Shading::Plain)
  ->Arg(64)
  ->Arg(256)
  ->Arg(1024)
  ->UseRealTime()
  ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(RenderFrames, toon, Shading::Toon)
  ->Arg(64)
  ->Arg(256)
  ->Arg(1024)
  ->UseRealTime()
  ->Unit(benchmark::kMillisecond);

//------------------------------------------------------------------------------
// Screen outline rows, self-contained (from here to "End of the screen outline rows", and
// the ScreenOutlineTable() call in main()): the painter's frame with and without
// vtkToonScreenOutlinePass, 800x600. Sphere resolutions 224, 1024 and 2048: 100k, 2.1M and
// 8.4M triangles. Targets: with the pass, at most 1.1 times the painter's frame at 2M and
// 8M triangles; the pass's own cost changes by less than 20% from 100k to 8M triangles.
//
// How, on a machine others load too: each iteration renders the same view twice, once
// without the pass and once with it, so both are measured in the same seconds and their
// ratio is not the load's. The pass's own cost is not the difference of the two frames:
// the scene's passes run inside SceneMark, which waits for them to finish and notes the
// time, so each frame splits into the scene and what comes after it (the pass's stages,
// and the window's blit in both); the pass's own cost is the difference of the after-scene
// times.
namespace
{
class SceneMark : public vtkRenderPass
{
public:
  static SceneMark* New();
  vtkTypeMacro(SceneMark, vtkRenderPass);
  vtkNew<vtkRenderStepsPass> Scene;
  std::chrono::steady_clock::time_point Done;

  void Render(const vtkRenderState* s) override
  {
    this->Scene->Render(s);
    this->NumberOfRenderedProps = this->Scene->GetNumberOfRenderedProps();
    s->GetRenderer()->GetRenderWindow()->WaitForCompletion();
    this->Done = std::chrono::steady_clock::now();
  }
  void ReleaseGraphicsResources(vtkWindow* w) override { this->Scene->ReleaseGraphicsResources(w); }
};
vtkStandardNewMacro(SceneMark);

void RenderScreenFrames(benchmark::State& state)
{
  const int resolution = static_cast<int>(state.range(0));
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->Update();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(800, 600);
  // Single-sampled, as the pass draws its delegate (a multisampled window makes the
  // painter's frame the slower one on llvmpipe, for a reason of its own).
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  vtkNew<vtkDistanceBinnedToonPainter> painter;
  painter->Attach(actor);
  vtkNew<SceneMark> mark;
  renderer->SetPass(mark);
  vtkSmartPointer<vtkRenderPass> screen = vtkToonOutline::AddScreenOutline(renderer);
  renderer->ResetCamera();
  using Clock = std::chrono::steady_clock;
  const auto ms = [](Clock::duration d)
  { return std::chrono::duration<double, std::milli>(d).count(); };
  // Frame time and after-scene time, without [0] and with [1] the pass.
  double frame[2] = { 0.0, 0.0 };
  double after[2] = { 0.0, 0.0 };
  const auto render = [&](int with, bool timed)
  {
    renderer->SetPass(with ? screen.Get() : static_cast<vtkRenderPass*>(mark));
    const Clock::time_point start = Clock::now();
    window->Render();
    window->WaitForCompletion();
    const Clock::time_point end = Clock::now();
    if (timed)
    {
      frame[with] += ms(end - start);
      after[with] += ms(end - mark->Done);
    }
  };
  render(0, false); // build shaders and buffers outside the timed loop
  render(1, false);
  for (auto _ : state)
  {
    renderer->GetActiveCamera()->Azimuth(1.0);
    render(0, true);
    render(1, true);
  }
  const auto average = benchmark::Counter::kAvgIterations;
  state.counters["triangles"] = static_cast<double>(sphere->GetOutput()->GetNumberOfPolys());
  state.counters["painter_ms"] = benchmark::Counter(frame[0], average);
  state.counters["screen_ms"] = benchmark::Counter(frame[1], average);
  state.counters["pass_ms"] = benchmark::Counter(after[1] - after[0], average);
}

void ScreenOutlineTable(const std::map<std::string, std::map<std::string, double>>& counters)
{
  std::map<std::string, double> cost;
  std::printf("\n%-12s %12s %12s %12s %14s\n",
    "sphere res",
    "painter ms",
    "screen ms",
    "screen/paint",
    "pass's own ms");
  for (const char* res : { "224", "1024", "2048" })
  {
    const auto row = counters.find(std::string("RenderScreenFrames/") + res);
    if (row != counters.end())
    {
      const std::map<std::string, double>& c = row->second;
      cost[res] = c.at("pass_ms");
      std::printf("%-12s %12.3f %12.3f %12.3f %14.3f\n",
        res,
        c.at("painter_ms"),
        c.at("screen_ms"),
        c.at("screen_ms") / c.at("painter_ms"),
        cost[res]);
    }
  }
  if (cost.count("224") && cost.count("2048") && cost["224"] > 0.0)
  {
    std::printf("pass's own cost, 8.4M / 100k triangles: %.3f\n", cost["2048"] / cost["224"]);
  }
}
}

// At least 6 s a row: a pair of 8M-triangle frames takes about 1.5 s on llvmpipe.
BENCHMARK(RenderScreenFrames)
  ->Arg(224)
  ->Arg(1024)
  ->Arg(2048)
  ->MinTime(6.0)
  ->UseRealTime()
  ->Unit(benchmark::kMillisecond);
// End of the screen outline rows.

int main(int argc, char** argv)
{
  if (!vtkToonRenderEnvironment::CanRender())
  {
    std::cerr << "BenchmarkToonPainter: " << vtkToonRenderEnvironment::GetCannotRenderReason()
              << std::endl;
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\n%-12s %14s %14s %10s\n", "sphere res", "plain ms", "toon ms", "toon/plain");
  for (const char* res : { "64", "256", "1024" })
  {
    const std::string plain = std::string("RenderFrames/plain/") + res;
    const std::string toon = std::string("RenderFrames/toon/") + res;
    if (reporter.Times.count(plain) && reporter.Times.count(toon))
    {
      std::printf("%-12s %14.3f %14.3f %10.3f\n",
        res,
        reporter.Times[plain],
        reporter.Times[toon],
        reporter.Times[toon] / reporter.Times[plain]);
    }
  }
  ScreenOutlineTable(reporter.Counters);
  return 0;
}
