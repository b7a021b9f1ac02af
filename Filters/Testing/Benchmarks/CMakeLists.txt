# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# The surface filter's time against plain VTK's on the same input, as a ratio. Built only when
# Google Benchmark is found; run by hand (bin/BenchmarkToonSurfaceFilter), never as a test.
find_package(benchmark QUIET)
if (NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: BenchmarkToonSurfaceFilter is not built.")
  return()
endif ()

add_executable(BenchmarkToonSurfaceFilter BenchmarkToonSurfaceFilter.cxx)
target_link_libraries(BenchmarkToonSurfaceFilter
  PRIVATE
    ToonVTK::FiltersToon
    VTK::CommonDataModel
    VTK::FiltersCore
    VTK::FiltersGeometry
    VTK::FiltersSources
    benchmark::benchmark)
target_include_directories(BenchmarkToonSurfaceFilter
  PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Support")
