# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
#
# libFuzzer targets (clang, TOONVTK_BUILD_FUZZERS=ON; scripts/test-sanitizers.sh builds them
# with AddressSanitizer and UndefinedBehaviorSanitizer):
#   FuzzOFFReader             vtkOFFReader
#   FuzzToonRenderFileChecks  toon-render's PLY and STL checks
#   FuzzToonRenderOptions     toon-render's command line
# Each runs as a test for TOONVTK_FUZZ_SECONDS from the committed seeds in seeds/<kind>
# (new inputs go to a corpus folder in the build tree, the seeds stay as they are), and
# every input in regressions/<target>/ (a crash or hang once found) is a test of its own.
set(TOONVTK_FUZZ_SECONDS 60 CACHE STRING "How long each fuzz target runs as a test")

set(toonvtk_fuzz_targets
  "FuzzOFFReader|off|ToonVTK::FiltersToon"
  "FuzzToonRenderFileChecks|filechecks|toon-render-core"
  "FuzzToonRenderOptions|options|toon-render-core")

foreach (entry IN LISTS toonvtk_fuzz_targets)
  string(REPLACE "|" ";" entry "${entry}")
  list(GET entry 0 target)
  list(GET entry 1 seeds)
  list(GET entry 2 library)
  add_executable(${target} ${target}.cxx ToonFuzzSupport.h)
  target_link_libraries(${target} PRIVATE ${library} VTK::CommonCore)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)

  set(corpus "${CMAKE_CURRENT_BINARY_DIR}/corpus/${target}")
  file(MAKE_DIRECTORY "${corpus}")
  add_test(NAME ${target}
    COMMAND ${target} -max_total_time=${TOONVTK_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
      -print_final_stats=1 "${corpus}" "${CMAKE_CURRENT_SOURCE_DIR}/seeds/${seeds}")
  set_tests_properties(${target} PROPERTIES LABELS "ToonVTK::Fuzz"
    TIMEOUT "${TOONVTK_FUZZ_SECONDS}0")

  file(GLOB regressions "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}/*")
  foreach (input IN LISTS regressions)
    get_filename_component(name "${input}" NAME)
    add_test(NAME ${target}-regression-${name} COMMAND ${target} -timeout=10 "${input}")
    set_tests_properties(${target}-regression-${name} PROPERTIES LABELS "ToonVTK::Fuzz")
  endforeach ()
endforeach ()
