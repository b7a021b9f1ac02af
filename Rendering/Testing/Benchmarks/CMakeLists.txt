# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# Speed of cel shading against plain VTK shading, measured in the same run.
# Not a test: run it by hand (see the README's Benchmarks section).
# Silhouette extraction and frames with silhouettes; its own main, printed as ratios.
add_executable(BenchmarkToonSilhouette BenchmarkToonSilhouette.cxx)
target_link_libraries(BenchmarkToonSilhouette
  PRIVATE
    ToonVTK::RenderingToon
    ToonVTK::FiltersToon
    VTK::FiltersHybrid
    VTK::FiltersSources
    VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS BenchmarkToonSilhouette
  MODULES ToonVTK::RenderingToon VTK::RenderingOpenGL2)

find_package(benchmark QUIET)
if (NOT benchmark_FOUND)
  message(STATUS "ToonVTK: Google Benchmark not found; rendering benchmarks not built")
  return ()
endif ()

add_executable(BenchmarkToonPainter BenchmarkToonPainter.cxx)
target_link_libraries(BenchmarkToonPainter
  PRIVATE
    ToonVTK::RenderingToon
    VTK::FiltersSources
    VTK::RenderingOpenGL2
    benchmark::benchmark)
vtk_module_autoinit(TARGETS BenchmarkToonPainter
  MODULES ToonVTK::RenderingToon VTK::RenderingOpenGL2)

