# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# The plugin's tests: pvbatch scripts, and the ParaView GUI with a startup script, all under
# Xvfb when no display is open. They use the python3-paraview files that
# scripts/build-paraview.sh unpacks into the build folder (through PYTHONPATH).
find_program(TOONVTK_PVBATCH pvbatch REQUIRED)
find_program(TOONVTK_PARAVIEW_GUI paraview)

set(toonvtk_pv_python "${CMAKE_BINARY_DIR}/python3-paraview/usr/lib/python3/dist-packages")
set(toonvtk_run_x "${CMAKE_CURRENT_SOURCE_DIR}/run-x.sh")
set(toonvtk_baselines "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline")
set(toonvtk_test_output "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
file(MAKE_DIRECTORY "${toonvtk_test_output}")

function (toonvtk_plugin_test name)
  add_test(NAME "${name}" COMMAND ${ARGN})
  # Each starts its own Xvfb (xvfb-run -a): one at a time.
  set_tests_properties("${name}" PROPERTIES
    ENVIRONMENT "PYTHONPATH=${toonvtk_pv_python};TOONVTK_PVBATCH=${TOONVTK_PVBATCH}"
    RUN_SERIAL ON
    TIMEOUT 600)
endfunction ()

toonvtk_plugin_test(ToonVTK.pvbatch
  "${toonvtk_run_x}" "${TOONVTK_PVBATCH}"
  "${CMAKE_CURRENT_SOURCE_DIR}/TestToonSurface.py"
  "$<TARGET_FILE:ToonVTK>" "${toonvtk_baselines}" "${toonvtk_test_output}")

toonvtk_plugin_test(ToonVTK.pvbatch.BadInput
  "${toonvtk_run_x}" "${TOONVTK_PVBATCH}"
  "${CMAKE_CURRENT_SOURCE_DIR}/TestToonSurfaceBadInput.py"
  "$<TARGET_FILE:ToonVTK>" "${toonvtk_test_output}")

if (TOONVTK_PARAVIEW_GUI)
  toonvtk_plugin_test(ToonVTK.gui
    "${toonvtk_run_x}" "${CMAKE_CURRENT_SOURCE_DIR}/run-gui-test.sh"
    "${TOONVTK_PARAVIEW_GUI}" "$<TARGET_FILE_DIR:ToonVTK>"
    "${CMAKE_CURRENT_SOURCE_DIR}" "${toonvtk_test_output}/gui")
endif ()
