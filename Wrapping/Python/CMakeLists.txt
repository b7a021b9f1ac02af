# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
#
# The Python package `toonvtk`: VTK's own Python wrapping of both modules, next to VTK's
# `vtkmodules`, with every public class at the package's top level:
#   from toonvtk import vtkDistanceBinnedToonPainter, vtkToonOutline, vtkToonSurfaceFilter
# Build tree: PYTHONPATH=<build>/lib/python3/dist-packages. Install: the same folder under
# the prefix (where Debian's VTK puts `vtkmodules`).
set(toonvtk_python_destination "lib/python3/dist-packages")

vtk_module_wrap_python(
  MODULES             ${toonvtk_modules}
  PYTHON_PACKAGE      toonvtk
  MODULE_DESTINATION  "${toonvtk_python_destination}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/ToonVTK"
  INSTALL_EXPORT      ToonVTKPython
  INSTALL_HEADERS     OFF
  WRAPPED_MODULES     toonvtk_python_wrapped_modules
  TARGET              ToonVTK::Python
  BUILD_STATIC        OFF)

# The package's __init__.py, in the build tree and installed beside the wrapped modules.
set(toonvtk_python_package_dir "${CMAKE_BINARY_DIR}/${toonvtk_python_destination}/toonvtk")
configure_file(toonvtk/__init__.py "${toonvtk_python_package_dir}/__init__.py" COPYONLY)
install(
  FILES       "${toonvtk_python_package_dir}/__init__.py"
  DESTINATION "${toonvtk_python_destination}/toonvtk"
  COMPONENT   python)

# Installed extension modules find the ToonVTK libraries three folders up
# (lib/python3/dist-packages/toonvtk -> lib).
foreach (toonvtk_python_module IN LISTS toonvtk_python_wrapped_modules)
  _vtk_module_get_module_property("${toonvtk_python_module}"
    PROPERTY "library_name"
    VARIABLE toonvtk_python_library_name)
  if (TARGET "${toonvtk_python_library_name}Python")
    set_property(TARGET "${toonvtk_python_library_name}Python"
      PROPERTY INSTALL_RPATH "\$ORIGIN/../../../../${CMAKE_INSTALL_LIBDIR};\$ORIGIN/../../..")
  endif ()
endforeach ()

set(TOONVTK_PYTHONPATH "${CMAKE_BINARY_DIR}/${toonvtk_python_destination}"
  CACHE INTERNAL "Where the toonvtk package is in the build tree")
