# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.12...3.25)
# The ParaView 5.11 plugin "ToonVTK": a "Toon Surface" representation. Built
# against ParaView's bundled VTK 9.2 from the same module sources as the main
# project (../Rendering, ../Filters), which are compiled again here.
project(ToonVTKParaView VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
include(CTest)

# ParaView's VTK::Python target links Python3::Module, which its config file
# does not look for itself.
find_package(Python3 3.11 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingViews)

set(BUILD_SHARED_LIBS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  ENABLE_BY_DEFAULT ON
  PROVIDES_PLUGINS  toonvtk_plugins
  REQUIRES_MODULES  toonvtk_required_modules)

foreach (module IN LISTS toonvtk_required_modules)
  if (NOT TARGET "${module}")
    message(FATAL_ERROR "The ToonVTK plugin needs ${module}, which this ParaView lacks.")
  endif ()
endforeach ()

paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  PLUGINS_FILE_NAME "toonvtk.paraview.plugins.xml"
  PLUGINS ${toonvtk_plugins}
  INSTALL_HEADERS OFF)

if (BUILD_TESTING AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/Testing/CMakeLists.txt")
  add_subdirectory(Testing)
endif ()
