# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.12...3.25)
# C is enabled as well: VTK's exported VTK::mpi target needs it (see README).
project(ToonVTK VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(BUILD_SHARED_LIBS "Build shared libraries" ON)

# Sanitizers for the library, toon-render and the tests, e.g. -DTOONVTK_SANITIZE=address,undefined
# (scripts/test-sanitizers.sh; suppressions in Testing/Sanitizers).
set(TOONVTK_SANITIZE "" CACHE STRING "Sanitizers to build with (-fsanitize=...), empty for none")
if (TOONVTK_SANITIZE)
  set(TOONVTK_SANITIZE_FLAGS -fsanitize=${TOONVTK_SANITIZE} -fno-omit-frame-pointer)
  if (TOONVTK_SANITIZE MATCHES "undefined")
    list(APPEND TOONVTK_SANITIZE_FLAGS -fno-sanitize-recover=undefined)
  endif ()
  add_compile_options(${TOONVTK_SANITIZE_FLAGS})
  add_link_options(${TOONVTK_SANITIZE_FLAGS})
endif ()

include(GNUInstallDirs)
include(CTest)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

# 9.1 is Debian 12's VTK; 9.2 is the one ParaView 5.11 bundles. Only API that
# both have is used.
# Only the components used are named: a bare find_package(VTK) would also
# look for Qt, Java and Tk, which Debian's libvtk9-dev does not pull in.
set(toonvtk_vtk_components
  CommonColor CommonCore CommonDataModel CommonExecutionModel CommonMath CommonMisc
  CommonSystem CommonTransforms
  FiltersCore FiltersExtraction FiltersGeneral FiltersGeometry FiltersHybrid FiltersModeling
  FiltersSources
  ImagingCore ImagingSources
  IOCore IOGeometry IOImage IOLegacy IOPLY IOXML
  InteractionStyle
  RenderingCore RenderingOpenGL2 RenderingUI
  TestingCore TestingRendering)
# Python and WrappingPythonCore: for the toonvtk package (VTK's find of Python comes with
# them).
find_package(VTK 9.1 REQUIRED
  COMPONENTS          ${toonvtk_vtk_components}
  OPTIONAL_COMPONENTS Python WrappingPythonCore)
include(ToonVTKOpenGLBackend)

option(TOONVTK_BUILD_EXAMPLES "Build toon-render and the other examples" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# The installed libraries find each other wherever the prefix lies: RenderingToon links
# FiltersToon privately, and a consumer's RUNPATH does not serve its libraries' dependencies.
if (NOT APPLE AND NOT WIN32 AND NOT DEFINED CMAKE_INSTALL_RPATH)
  set(CMAKE_INSTALL_RPATH "$ORIGIN")
endif ()

vtk_module_find_modules(toonvtk_module_files "${CMAKE_CURRENT_SOURCE_DIR}")
vtk_module_scan(
  MODULE_FILES      ${toonvtk_module_files}
  REQUEST_MODULES   ToonVTK::FiltersToon ToonVTK::RenderingToon
  PROVIDES_MODULES  toonvtk_modules
  ENABLE_TESTS      "${BUILD_TESTING}")

vtk_module_build(
  MODULES             ${toonvtk_modules}
  INSTALL_EXPORT      ToonVTK
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/ToonVTK"
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "0"
  TEST_DATA_TARGET    ToonVTK-data)

if (BUILD_TESTING)
  # Baselines are plain PNG files in each module's Testing/Data/Baseline;
  # ExternalData resolves them in place, nothing is downloaded.
  include(ExternalData)
  set(ExternalData_OBJECT_STORES "${CMAKE_BINARY_DIR}/ExternalData/Objects")
  set(ExternalData_URL_TEMPLATES "")
  ExternalData_Add_Target(ToonVTK-data)
endif ()

include(ToonVTKPackage)

# Python: VTK's wrapping of both modules, as the package `toonvtk` (Wrapping/Python).
if (VTK_WRAP_PYTHON AND TARGET VTK::Python)
  set(toonvtk_can_wrap_python ON)
else ()
  set(toonvtk_can_wrap_python OFF)
endif ()
option(TOONVTK_WRAP_PYTHON "Build the toonvtk Python package" "${toonvtk_can_wrap_python}")
if (TOONVTK_WRAP_PYTHON)
  if (NOT toonvtk_can_wrap_python)
    message(FATAL_ERROR "TOONVTK_WRAP_PYTHON needs a VTK built with Python wrapping.")
  endif ()
  add_subdirectory(Wrapping/Python)
endif ()

if (TOONVTK_BUILD_EXAMPLES)
  add_subdirectory(Examples)
endif ()

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
