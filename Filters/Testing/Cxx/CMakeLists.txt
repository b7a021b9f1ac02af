# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# Tests of the data-side classes; none of them renders, all check numbers.
vtk_add_test_cxx(ToonVTKFiltersCxxTests tests
  NO_VALID
  TestOFFReader.cxx
  TestOFFReaderErrors.cxx
  TestTeapotSource.cxx
  TestToonSurfaceFilter.cxx
  TestToonSurfaceFilterComposite.cxx
  TestToonSurfaceFilterInputs.cxx
  TestToonSurfaceFilterMixedDimensions.cxx)
vtk_test_cxx_executable(ToonVTKFiltersCxxTests tests)
target_include_directories(ToonVTKFiltersCxxTests
  PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Support")
