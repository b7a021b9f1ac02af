# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# The plugin wraps three modules: its representation (Representation/) and the
# two ToonVTK modules, built here from their unchanged sources. Only the
# representation is client-server wrapped; the others are its dependencies.
set(toonvtk_top "${CMAKE_CURRENT_SOURCE_DIR}/../..")
paraview_add_plugin(ToonVTK
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  VERSION       "${PROJECT_VERSION}"
  MODULES       ToonVTK::ParaViewToon
  MODULE_FILES
    "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
    "${toonvtk_top}/Rendering/vtk.module"
    "${toonvtk_top}/Filters/vtk.module"
  # The modules' own tests run in the main project, against Debian's VTK.
  MODULE_ARGS   TEST_DIRECTORY_NAME NONE
  XML_DOCUMENTATION OFF)
