// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkToonSurfaceFilter against what plain VTK does for one shading surface
// (vtkDataSetSurfaceFilter + vtkPolyDataNormals) on the same input, and their ratio.
//
// Usage: BenchmarkToonSurfaceFilter [--resolution=N | --volume=M] [Google Benchmark options]
// N (default 1000) is the sphere's theta and phi resolution: about 2 N^2 triangles.
// --volume=M takes a pure-volume unstructured grid instead: M x M x M hexahedra (the
// finite-element path's cost on grids that need none of it).

#include "vtkToonFiniteElementGrids.h"
#include "vtkToonSurfaceFilter.h"

#include "vtkDataSet.h"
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
vtkSmartPointer<vtkDataSet> Input;

void BM_ToonSurfaceFilter(benchmark::State& state)
{
  for (auto _ : state)
  {
    vtkNew<vtkToonSurfaceFilter> filter;
    filter->SetInputData(Input);
    filter->Update();
    benchmark::DoNotOptimize(filter->GetTopologySurface()->GetNumberOfPoints());
  }
  state.counters["cells"] = static_cast<double>(Input->GetNumberOfCells());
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
  state.counters["cells"] = static_cast<double>(Input->GetNumberOfCells());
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
  int volume = 0;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i)
  {
    if (std::strncmp(argv[i], "--resolution=", 13) == 0)
    {
      resolution = std::atoi(argv[i] + 13);
      continue;
    }
    if (std::strncmp(argv[i], "--volume=", 9) == 0)
    {
      volume = std::atoi(argv[i] + 9);
      continue;
    }
    args.push_back(argv[i]);
  }
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());

  if (volume > 0)
  {
    toonfem::Block block;
    block.Nx = block.Ny = block.Nz = volume;
    Input = toonfem::MakeBlock(toonfem::Cells::Hexahedra, block);
  }
  else
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(resolution);
    sphere->SetPhiResolution(resolution);
    sphere->Update();
    Input = sphere->GetOutput();
  }

  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const auto toon = reporter.RealTimes.find("BM_ToonSurfaceFilter");
  const auto plain = reporter.RealTimes.find("BM_PlainVTK");
  if (toon != reporter.RealTimes.end() && plain != reporter.RealTimes.end() && plain->second > 0)
  {
    std::cout << "vtkToonSurfaceFilter / (vtkDataSetSurfaceFilter + vtkPolyDataNormals) on "
              << Input->GetNumberOfCells() << " " << (volume > 0 ? "hexahedra" : "triangles")
              << ": " << toon->second / plain->second << std::endl;
  }
  benchmark::Shutdown();
  return EXIT_SUCCESS;
}
