# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# find_package(ToonVTK) from an installed tree works for another project.
add_test(NAME ToonVTK-InstalledPackage
  COMMAND "${TOONVTK_TEST_LAUNCHER}" "${CMAKE_COMMAND}"
    "-DBUILD_DIR=${CMAKE_BINARY_DIR}"
    "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/InstalledPackage"
    "-DGENERATOR=${CMAKE_GENERATOR}"
    "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
    "-DC_COMPILER=${CMAKE_C_COMPILER}"
    "-DCONSUMER_FLAGS=${TOONVTK_SANITIZE_FLAGS}"
    "-DPYTHON=$<$<BOOL:${TOONVTK_WRAP_PYTHON}>:${TOONVTK_PYTHON_EXECUTABLE}>"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/TestInstalledPackage.cmake")
set_tests_properties(ToonVTK-InstalledPackage PROPERTIES
  FAIL_REGULAR_EXPRESSION "ERROR: ")
