# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
#
# Python tests of the toonvtk package, run with the interpreter VTK's own Python modules
# belong to (Debian's /usr/bin/python3: a python3 earlier on PATH, such as a pyenv one,
# has no vtkmodules).
set(toonvtk_default_python "/usr/bin/python3")
if (NOT EXISTS "${toonvtk_default_python}")
  find_program(toonvtk_default_python NAMES python3)
endif ()
set(TOONVTK_PYTHON_EXECUTABLE "${toonvtk_default_python}" CACHE FILEPATH
  "The Python interpreter that runs the Python tests (it must import vtkmodules)")
execute_process(
  COMMAND "${TOONVTK_PYTHON_EXECUTABLE}" -c "import vtkmodules.vtkCommonCore, numpy"
  RESULT_VARIABLE toonvtk_python_ok OUTPUT_QUIET ERROR_QUIET)
if (NOT toonvtk_python_ok EQUAL 0)
  message(WARNING "${TOONVTK_PYTHON_EXECUTABLE} cannot import vtkmodules and numpy: "
    "the Python tests are left out (install python3-vtk9 and python3-numpy).")
  return ()
endif ()

set(toonvtk_python_test_env
  "PYTHONPATH=${TOONVTK_PYTHONPATH}:${CMAKE_CURRENT_SOURCE_DIR}"
  "PYTHONDONTWRITEBYTECODE=1")
set(toonvtk_python_baselines "${PROJECT_SOURCE_DIR}/Testing/Data/Baseline")
set(toonvtk_python_temp "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
file(MAKE_DIRECTORY "${toonvtk_python_temp}")

# name, script, arguments...
function (toonvtk_add_python_test name script)
  add_test(NAME "ToonVTK-Python-${name}"
    COMMAND "${TOONVTK_TEST_LAUNCHER}" "${TOONVTK_PYTHON_EXECUTABLE}" "${script}" ${ARGN}
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties("ToonVTK-Python-${name}" PROPERTIES
    ENVIRONMENT "${toonvtk_python_test_env}"
    SKIP_RETURN_CODE 125
    LABELS "ToonVTK::Python")
endfunction ()

toonvtk_add_python_test(API "${CMAKE_CURRENT_SOURCE_DIR}/TestToonPythonAPI.py")
toonvtk_add_python_test(Render "${CMAKE_CURRENT_SOURCE_DIR}/TestToonPythonRender.py"
  "${toonvtk_python_baselines}/TestToonPythonRender.png" "${toonvtk_python_temp}")
# The example in Examples/Python writes its picture and prints each sphere's bands.
toonvtk_add_python_test(Example "${PROJECT_SOURCE_DIR}/Examples/Python/toon_pipeline.py"
  -o "${toonvtk_python_temp}/toon-python.png")
set_tests_properties(ToonVTK-Python-Example PROPERTIES
  PASS_REGULAR_EXPRESSION "near: distance [0-9.]+, bands [2-8], .*far: distance [0-9.]+, bands 2,.*wrote ")
