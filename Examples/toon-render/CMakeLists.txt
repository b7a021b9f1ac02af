# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# toon-render: any dataset file to a cel-shaded picture (README.md, section toon-render).
find_package(Threads REQUIRED)
# CLI11 (Debian's libcli11-dev, header only) parses the command line.
find_package(CLI11 CONFIG REQUIRED)
# The .ogv movies of --frames; only toon-render needs this VTK module, so it is asked for
# here and not among the project's VTK components.
find_package(VTK REQUIRED COMPONENTS IOOggTheora)

add_executable(toon-render
  toon-render.cxx
  ToonRenderCameraPath.cxx
  ToonRenderCameraPath.h
  ToonRenderColorMaps.cxx
  ToonRenderColorMaps.h
  ToonRenderCrashGuard.cxx
  ToonRenderCrashGuard.h
  ToonRenderError.h
  ToonRenderFileChecks.cxx
  ToonRenderFileChecks.h
  ToonRenderFrameWriter.cxx
  ToonRenderFrameWriter.h
  ToonRenderLayout.cxx
  ToonRenderLayout.h
  ToonRenderLoader.cxx
  ToonRenderLoader.h
  ToonRenderOptionValues.cxx
  ToonRenderOptionValues.h
  ToonRenderOptions.cxx
  ToonRenderOptions.h
  ToonRenderOutput.cxx
  ToonRenderOutput.h
  ToonRenderProgress.cxx
  ToonRenderProgress.h
  ToonRenderReport.cxx
  ToonRenderReport.h
  ToonRenderScene.cxx
  ToonRenderScene.h
  vtkToonRenderOutputWindow.cxx
  vtkToonRenderOutputWindow.h)

set(toon_render_vtk_modules
  VTK::CommonColor
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  VTK::IOGeometry
  VTK::IOImage
  VTK::IOOggTheora
  VTK::IOLegacy
  VTK::IOPLY
  VTK::IOXML
  VTK::InteractionStyle
  VTK::RenderingCore
  VTK::RenderingOpenGL2
  VTK::RenderingUI
  VTK::vtksys)

target_link_libraries(toon-render
  PRIVATE
    ToonVTK::FiltersToon
    ToonVTK::RenderingToon
    ${toon_render_vtk_modules}
    CLI11::CLI11
    Threads::Threads
    ${CMAKE_DL_LIBS})

# The object factories of the rendering modules (the OpenGL render window, the X
# interactor) register only in executables that ask for them.
vtk_module_autoinit(
  TARGETS toon-render
  MODULES ${toon_render_vtk_modules})

# Installed, it finds the ToonVTK libraries next to it, in ../lib (the VTK ones are found
# as they were at build time: VTK's own install location).
file(RELATIVE_PATH toon_render_rpath
  "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(toon-render PROPERTIES
  INSTALL_RPATH "$ORIGIN/${toon_render_rpath}")

install(TARGETS toon-render
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}"
  COMPONENT runtime)
