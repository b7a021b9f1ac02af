# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# Project-wide tests: the Python package, the installed package, the command-line tool.
if (TOONVTK_WRAP_PYTHON)
  add_subdirectory(Python)
elseif (NOT toonvtk_can_wrap_python)
  message(STATUS "ToonVTK: the Python tests are left out: this VTK has no Python wrapping")
else ()
  message(STATUS "ToonVTK: the Python tests are left out: TOONVTK_WRAP_PYTHON is OFF")
endif ()
add_subdirectory(Install)
add_subdirectory(Benchmarks)
if (TARGET toon-render)
  add_subdirectory(toon-render)
endif ()
if (TOONVTK_BUILD_FUZZERS)
  add_subdirectory(Fuzz)
endif ()
add_subdirectory(Soak)
