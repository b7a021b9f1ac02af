// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Frame time of a cel-shaded actor against the same actor with plain VTK
// shading, in one run, printed as a table and as ratios (toon / plain).
//
//   build/toon-run build/bin/BenchmarkToonPainter
//
// Each frame rotates the camera (so the painter recomputes distance and band
// count for every draw) and waits for the GPU to finish.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkToonRenderEnvironment.h"

#include <benchmark/benchmark.h>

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
  void ReportRuns(const std::vector<Run>& runs) override
  {
    for (const Run& run : runs)
    {
      this->Times[run.run_name.function_name + "/" + run.run_name.args] = run.GetAdjustedRealTime();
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
  return 0;
}
