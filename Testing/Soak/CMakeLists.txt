# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
#
# toon-soak: memory and frame time over a long run (README, Tests). The full run is by hand
# (build/toon-run build/bin/toon-soak); the test is a shorter one with a bound on memory
# growth, not a timing: 10% between its two samples (with two, the median is each sample
# itself), where resident memory moves by up to 5% from one sample to the next without a
# trend on this machine.
add_executable(toon-soak ToonSoak.cxx)
target_link_libraries(toon-soak
  PRIVATE
    ToonVTK::RenderingToon
    VTK::CommonCore
    VTK::CommonSystem
    VTK::FiltersSources
    VTK::RenderingCore
    VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS toon-soak MODULES ToonVTK::RenderingToon VTK::RenderingOpenGL2)

add_test(NAME ToonVTK-Soak
  COMMAND "${TOONVTK_TEST_LAUNCHER}" $<TARGET_FILE:toon-soak> --frames 2000 --actors 300
    --limit 10 --time-limit none)
set_tests_properties(ToonVTK-Soak PROPERTIES LABELS "ToonVTK::Soak")
