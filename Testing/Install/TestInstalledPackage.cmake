# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# Installs this build into a scratch prefix, then configures, builds and runs
# a separate project that finds it with find_package(ToonVTK).
# With -DPYTHON=..., also imports the installed toonvtk package (from its dist-packages
# folder under the prefix, with no library path set: the modules find the libraries by RPATH).
# Arguments: -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DGENERATOR=... -DCXX_COMPILER=...
# -DC_COMPILER=... [-DCONSUMER_FLAGS=...] [-DPYTHON=...]
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function (run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}")
  if (NOT result EQUAL 0)
    message(FATAL_ERROR "failed (${result}): ${ARGN}\n${err}")
  endif ()
  set(run_output "${out}" PARENT_SCOPE)
endfunction ()

run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix")
# The consumer is built as this build was: same compilers, and its sanitizer flags (a
# sanitized library does not link into an unsanitized program).
string(REPLACE ";" " " consumer_flags "${CONSUMER_FLAGS}")
run("${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/build" -G "${GENERATOR}"
  "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" -DCMAKE_BUILD_TYPE=Release
  "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}" "-DCMAKE_C_COMPILER=${C_COMPILER}"
  "-DCMAKE_CXX_FLAGS=${consumer_flags}" "-DCMAKE_EXE_LINKER_FLAGS=${consumer_flags}")
run("${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/toon-consumer")
# The consumer renders where it can (the test runs through toon-run); not rendering is a
# failure unless rendering tests may skip.
if (NOT run_output MATCHES "bands [0-9]" AND NOT "$ENV{TOONVTK_ALLOW_SKIP}" STREQUAL "1")
  message(FATAL_ERROR "the installed consumer did not render: ${run_output}")
endif ()

if (PYTHON)
  run("${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH
    "PYTHONPATH=${WORK_DIR}/prefix/lib/python3/dist-packages"
    "${PYTHON}" -c
    "import toonvtk\nprint('installed toonvtk:', toonvtk.__file__, toonvtk.vtkDistanceBinnedToonPainter().GetClassName())")
endif ()
