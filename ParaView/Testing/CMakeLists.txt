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

toonvtk_plugin_test(ToonVTK.pvbatch.ToonRenderView
  "${toonvtk_run_x}" "${TOONVTK_PVBATCH}"
  "${CMAKE_CURRENT_SOURCE_DIR}/TestToonRenderView.py"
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

# Toon Surface on several MPI ranks (pvbatch under mpirun, and pvserver with a Python
# client): the pictures of 2 and 3 ranks against the 1-rank picture, and two controls that
# switch each parallel rule off and must see the difference.
find_program(TOONVTK_MPIRUN mpirun)
find_program(TOONVTK_PVSERVER pvserver)
find_program(TOONVTK_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if (TOONVTK_MPIRUN)
  set(toonvtk_mpi_script "${CMAKE_CURRENT_SOURCE_DIR}/TestToonSurfaceMPI.py")
  set(toonvtk_mpi_output "${toonvtk_test_output}/mpi")
  file(MAKE_DIRECTORY "${toonvtk_mpi_output}")
  set(toonvtk_mpi_reference "${toonvtk_mpi_output}/ToonSurfaceMPI.png")
  function (toonvtk_mpi_test name ranks picture)
    toonvtk_plugin_test("ToonVTK.mpi.${name}"
      "${toonvtk_run_x}" "${TOONVTK_MPIRUN}" --allow-run-as-root --oversubscribe
      -np "${ranks}" -x PYTHONPATH "${TOONVTK_PVBATCH}" "${toonvtk_mpi_script}"
      "$<TARGET_FILE:ToonVTK>" "${toonvtk_mpi_output}" "${picture}" ${ARGN})
    set_tests_properties("ToonVTK.mpi.${name}" PROPERTIES TIMEOUT 120)
  endfunction ()
  toonvtk_mpi_test(1rank 1 ToonSurfaceMPI --baseline "${toonvtk_baselines}")
  set_tests_properties(ToonVTK.mpi.1rank PROPERTIES FIXTURES_SETUP toonvtk_mpi_reference)
  toonvtk_mpi_test(2ranks 2 mpi-2 --reference "${toonvtk_mpi_reference}")
  toonvtk_mpi_test(3ranks 3 mpi-3 --reference "${toonvtk_mpi_reference}")
  toonvtk_mpi_test(control.PerPieceDistances 2 mpi-2-per-piece-distances
    --reference "${toonvtk_mpi_reference}" --no-global --expect-seams)
  toonvtk_mpi_test(control.NoGhostCells 2 mpi-2-no-ghost-cells
    --reference "${toonvtk_mpi_reference}" --no-ghosts --expect-lines)
  # The Toon Render View's screen outline (Outline Kind Screen), which ParaView runs on the
  # composited picture: 2 and 3 ranks against the 1-rank picture, no ink along the cuts;
  # the control inks each rank's picture before compositing and must find ink there.
  set(toonvtk_mpi_screen_reference "${toonvtk_mpi_output}/ToonRenderViewMPI.png")
  toonvtk_mpi_test(screen.1rank 1 ToonRenderViewMPI --screen --baseline "${toonvtk_baselines}")
  set_tests_properties(ToonVTK.mpi.screen.1rank PROPERTIES
    FIXTURES_SETUP toonvtk_mpi_screen_reference)
  toonvtk_mpi_test(screen.2ranks 2 mpi-screen-2 --screen
    --reference "${toonvtk_mpi_screen_reference}")
  toonvtk_mpi_test(screen.3ranks 3 mpi-screen-3 --screen
    --reference "${toonvtk_mpi_screen_reference}")
  toonvtk_mpi_test(screen.control.PerRankPass 2 mpi-screen-2-per-rank --screen
    --per-rank-screen --reference "${toonvtk_mpi_screen_reference}" --expect-lines)
  set_tests_properties(ToonVTK.mpi.screen.2ranks ToonVTK.mpi.screen.3ranks
    ToonVTK.mpi.screen.control.PerRankPass PROPERTIES
    FIXTURES_REQUIRED toonvtk_mpi_screen_reference)
  set(toonvtk_mpi_tests ToonVTK.mpi.2ranks ToonVTK.mpi.3ranks
    ToonVTK.mpi.control.PerPieceDistances ToonVTK.mpi.control.NoGhostCells)
  if (TOONVTK_PVSERVER AND TOONVTK_PYTHON3)
    # The client is the system Python with ParaView's modules (PYTHONPATH): the pvpython
    # unpacked from python3-paraview crashes on import paraview.simple outside the mount
    # namespace that scripts/build-paraview.sh builds in.
    toonvtk_plugin_test(ToonVTK.mpi.pvserver2ranks
      "${toonvtk_run_x}" "${CMAKE_CURRENT_SOURCE_DIR}/run-pvserver-test.sh"
      "${TOONVTK_MPIRUN}" "${TOONVTK_PVSERVER}" "${TOONVTK_PYTHON3}" 2
      "${toonvtk_mpi_script}" "$<TARGET_FILE:ToonVTK>" "${toonvtk_mpi_output}" pvserver-2
      --reference "${toonvtk_mpi_reference}")
    set_tests_properties(ToonVTK.mpi.pvserver2ranks PROPERTIES TIMEOUT 300)
    list(APPEND toonvtk_mpi_tests ToonVTK.mpi.pvserver2ranks)
  endif ()
  set_tests_properties(${toonvtk_mpi_tests} PROPERTIES FIXTURES_REQUIRED toonvtk_mpi_reference)
else ()
  message(STATUS "ToonVTK: mpirun not found (Debian package openmpi-bin); no MPI tests")
endif ()
