// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkToonSurfaceFilter against what plain VTK does for one shading surface
// (vtkDataSetSurfaceFilter + vtkPolyDataNormals) on the same sphere, and their ratio.
//
// Usage: BenchmarkToonSurfaceFilter [--resolution=N] [Google Benchmark options]
// N (default 1000) is the sphere's theta and phi resolution: about 2 N^2 triangles.

#include "vtkToonSurfaceFilter.h"

#include "vtkDataSetSurfaceFilter.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSphereSource.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace
{
vtkNew<vtkPolyData> Input;

void BM_ToonSurfaceFilter(benchmark::State& state)
{
  for (auto _ : state)
  {
    vtkNew<vtkToonSurfaceFilter> filter;
    filter->SetInputData(Input);
    filter->Update();
    benchmark::DoNotOptimize(filter->GetTopologySurface()->GetNumberOfPoints());
  }
  state.counters["triangles"] = static_cast<double>(Input->GetNumberOfPolys());
}

void BM_PlainVTK(benchmark::State& state)
{
  for (auto _ : state)
  {
    vtkNew<vtkDataSetSurfaceFilter> surface;
    surface->SetInputData(Input);
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputConnection(surface->GetOutputPort());
    normals->Update();
    benchmark::DoNotOptimize(normals->GetOutput()->GetNumberOfPoints());
  }
  state.counters["triangles"] = static_cast<double>(Input->GetNumberOfPolys());
}

BENCHMARK(BM_ToonSurfaceFilter)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PlainVTK)->Unit(benchmark::kMillisecond)->UseRealTime();

/**
 * The console reporter, also keeping each benchmark's real time for the ratio.
 */
class RatioReporter : public benchmark::ConsoleReporter
{
public:
  void ReportRuns(const std::vector<Run>& runs) override
  {
    for (const auto& run : runs)
    {
      // "BM_PlainVTK/real_time" is kept as "BM_PlainVTK".
      const std::string name = run.benchmark_name();
      this->RealTimes[name.substr(0, name.find('/'))] = run.GetAdjustedRealTime();
    }
    benchmark::ConsoleReporter::ReportRuns(runs);
  }

  std::map<std::string, double> RealTimes;
};
}

int main(int argc, char** argv)
{
  int resolution = 1000;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i)
  {
    if (std::strncmp(argv[i], "--resolution=", 13) == 0)
    {
      resolution = std::atoi(argv[i] + 13);
      continue;
    }
    args.push_back(argv[i]);
  }
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());

  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->Update();
  Input->ShallowCopy(sphere->GetOutput());

  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const auto toon = reporter.RealTimes.find("BM_ToonSurfaceFilter");
  const auto plain = reporter.RealTimes.find("BM_PlainVTK");
  if (toon != reporter.RealTimes.end() && plain != reporter.RealTimes.end() && plain->second > 0)
  {
    std::cout << "vtkToonSurfaceFilter / (vtkDataSetSurfaceFilter + vtkPolyDataNormals) on "
              << Input->GetNumberOfPolys() << " triangles: " << toon->second / plain->second
              << std::endl;
  }
  benchmark::Shutdown();
  return EXIT_SUCCESS;
}
