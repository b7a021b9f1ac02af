# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# Each test runs through toon-run, which opens a display where VTK needs one: VTK's own
# hook for a command before the test (it puts mpiexec there in MPI builds).
set(_vtk_test_cxx_pre_args "${TOONVTK_TEST_LAUNCHER}")
vtk_add_test_cxx(ToonVTKRenderingCxxTests tests
  TestToonDistanceMapping.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonNearFar.cxx,NO_DATA
  TestToonTwoRenderers.cxx,NO_DATA
  TestToonScalarColors.cxx,NO_DATA
  TestToonLighting.cxx,NO_DATA
  TestToonNoRecompile.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonSmoothTransitions.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonCompositeMapper.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonBadInput.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonAssembly.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonShaderDistance.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonLifetimes.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonPositionalLight.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonOutlineSilhouette.cxx,NO_DATA
  TestToonOutlineGPUSilhouette.cxx,NO_DATA
  TestToonOutlineHull.cxx,NO_DATA
  TestToonOutlineHullBorders.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonOutlineWidth.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonOutlineSilhouetteWidth.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonOutlineLineAngles.cxx,NO_DATA
  TestToonOutlineHiddenEdges.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonOutlineNoRebuild.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonOutlineSteadyState.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonOutlineBadInput.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonOutlineTwoRenderers.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonOutlineTeapot.cxx,NO_DATA
  TestToonOutlineSmooth.cxx,NO_DATA
  TestToonOutlineScreen.cxx,NO_DATA
  TestToonOutlineScreenLines.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonOutlineScreenRestrict.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonOutlineScreenWidth.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonMixedDimensionGrids.cxx,NO_DATA
  TestToonCoarseShellShading.cxx,NO_DATA
  TestToonCPUSilhouetteExtractor.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonSmoothSilhouettes.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonEdgeSegments.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonEdgeTableWidths.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonSilhouetteStrategy.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  )
vtk_test_cxx_executable(ToonVTKRenderingCxxTests tests RENDERING_FACTORY)
target_include_directories(ToonVTKRenderingCxxTests
  PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Support")
