# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# toon-bench: the benchmark of the whole library (rendering, surface filter, toon-render).
# Not a test: scripts/bench.sh runs it (see README, Benchmarks).
add_executable(toon-bench ToonBenchmark.cxx)
target_link_libraries(toon-bench
  PRIVATE
    ToonVTK::FiltersToon
    ToonVTK::RenderingToon
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::FiltersCore
    VTK::FiltersGeometry
    VTK::FiltersHybrid
    VTK::FiltersSources
    VTK::IOXML
    VTK::RenderingCore
    VTK::RenderingOpenGL2)
target_include_directories(toon-bench
  PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Support")
vtk_module_autoinit(TARGETS toon-bench
  MODULES ToonVTK::RenderingToon VTK::RenderingOpenGL2)

# The silhouette extractors side by side (vtkPolyDataSilhouette against
# vtkToonCPUSilhouetteExtractor), with its own main: not a test, printed as ratios.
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

# toon-actor-frames: frames of many small actors for instruction counts (callgrind), the
# per-actor host cost of each rendering kind; scripts/count-actor-frames.sh runs it.
add_executable(toon-actor-frames ToonActorFrames.cxx)
target_link_libraries(toon-actor-frames
  PRIVATE
    ToonVTK::FiltersToon
    ToonVTK::RenderingToon
    VTK::CommonCore
    VTK::FiltersSources
    VTK::RenderingCore
    VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS toon-actor-frames
  MODULES ToonVTK::RenderingToon VTK::RenderingOpenGL2)

# toon-vtk-render: plain VTK drawing a .vtp (reader, vtkPolyDataNormals, mapper, one render),
# the memory baseline of toon-bench's toon-render rows.
add_executable(toon-vtk-render ToonVTKRender.cxx)
target_link_libraries(toon-vtk-render
  PRIVATE
    VTK::FiltersCore
    VTK::IOImage
    VTK::IOXML
    VTK::RenderingCore
    VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS toon-vtk-render MODULES VTK::RenderingOpenGL2)
# toon-bench runs it by the path CMake gives it, and builds with it.
target_compile_definitions(toon-bench
  PRIVATE "TOON_VTK_RENDER=\"$<TARGET_FILE:toon-vtk-render>\"")
add_dependencies(toon-bench toon-vtk-render)
