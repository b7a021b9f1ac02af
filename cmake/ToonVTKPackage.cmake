# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# Installs the CMake package so that other projects can
#   find_package(ToonVTK REQUIRED)
#   target_link_libraries(app PRIVATE ToonVTK::RenderingToon)
include(CMakePackageConfigHelpers)

set(toonvtk_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/ToonVTK")
configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/ToonVTKConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/ToonVTKConfig.cmake"
  INSTALL_DESTINATION "${toonvtk_cmake_destination}")
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/ToonVTKConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)
install(
  FILES
    "${CMAKE_BINARY_DIR}/ToonVTKConfig.cmake"
    "${CMAKE_BINARY_DIR}/ToonVTKConfigVersion.cmake"
  DESTINATION "${toonvtk_cmake_destination}"
  COMPONENT   development)
