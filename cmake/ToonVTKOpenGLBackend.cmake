# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
#[==[.md
# ToonVTKOpenGLBackend

Finds out how the VTK in use opens an OpenGL context, from its
`vtkRenderingOpenGLConfigure.h`:

- `TOONVTK_OPENGL_BACKEND`: `OSMesa`, `EGL` or `X` (GLX, the Debian build).
- `TOONVTK_NEEDS_X_DISPLAY`: `ON` when offscreen rendering still needs an
  X server (the `X` backend).

It also writes `${CMAKE_BINARY_DIR}/toon-run`, a launcher that runs a command
where it can render: as is when VTK renders without X or a display is open,
under `xvfb-run -a` otherwise. The README's commands use it, and every rendering test's
command starts with it (`TOONVTK_TEST_LAUNCHER`), so plain `ctest` renders too.
#]==]

set(_toonvtk_gl_header "")
foreach (_toonvtk_dir IN LISTS VTK_PREFIX_PATH CMAKE_PREFIX_PATH)
  foreach (_toonvtk_sub IN ITEMS "include/vtk-${VTK_MAJOR_VERSION}.${VTK_MINOR_VERSION}" "include/vtk" "include")
    if (EXISTS "${_toonvtk_dir}/${_toonvtk_sub}/vtkRenderingOpenGLConfigure.h")
      set(_toonvtk_gl_header "${_toonvtk_dir}/${_toonvtk_sub}/vtkRenderingOpenGLConfigure.h")
      break ()
    endif ()
  endforeach ()
  if (_toonvtk_gl_header)
    break ()
  endif ()
endforeach ()
if (NOT _toonvtk_gl_header)
  get_target_property(_toonvtk_gl_includes VTK::RenderingOpenGL2 INTERFACE_INCLUDE_DIRECTORIES)
  find_file(_toonvtk_gl_header_found vtkRenderingOpenGLConfigure.h
    PATHS ${_toonvtk_gl_includes} NO_DEFAULT_PATH)
  if (_toonvtk_gl_header_found)
    set(_toonvtk_gl_header "${_toonvtk_gl_header_found}")
  endif ()
endif ()

set(TOONVTK_OPENGL_BACKEND "X")
if (_toonvtk_gl_header)
  file(STRINGS "${_toonvtk_gl_header}" _toonvtk_gl_defines REGEX "^#define VTK_OPENGL_HAS_(OSMESA|EGL)")
  if (_toonvtk_gl_defines MATCHES "OSMESA")
    set(TOONVTK_OPENGL_BACKEND "OSMesa")
  elseif (_toonvtk_gl_defines MATCHES "EGL")
    set(TOONVTK_OPENGL_BACKEND "EGL")
  endif ()
else ()
  message(WARNING "vtkRenderingOpenGLConfigure.h not found; assuming VTK renders through X.")
endif ()

if (TOONVTK_OPENGL_BACKEND STREQUAL "X")
  set(TOONVTK_NEEDS_X_DISPLAY ON)
else ()
  set(TOONVTK_NEEDS_X_DISPLAY OFF)
endif ()
message(STATUS "ToonVTK: VTK renders through ${TOONVTK_OPENGL_BACKEND} (needs an X display: ${TOONVTK_NEEDS_X_DISPLAY})")

# Every rendering test runs through it (TOONVTK_TEST_LAUNCHER), so plain `ctest` renders.
set(TOONVTK_TEST_LAUNCHER "${CMAKE_BINARY_DIR}/toon-run")
configure_file("${CMAKE_CURRENT_LIST_DIR}/toon-run.in" "${CMAKE_BINARY_DIR}/toon-run"
  @ONLY FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
