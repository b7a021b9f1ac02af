# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# Tests of toon-render: every input format, the options, the report and the bad inputs.
#
# ToonRenderMakeTestData writes the input files (a fixture every test needs);
# ToonRenderTestDriver runs toon-render once and checks its exit code, its stderr, its
# --report json values and measurements of its picture, and compares the picture with a
# baseline in Testing/Data/Baseline (vtkTesting). Tests that render run through toon-run;
# where no OpenGL context can be had at all they fail, or report themselves skipped (exit
# code 125) with TOONVTK_ALLOW_SKIP=1.

add_executable(ToonRenderMakeTestData ToonRenderMakeTestData.cxx)
target_link_libraries(ToonRenderMakeTestData
  PRIVATE
    ToonVTK::FiltersToon
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::FiltersCore
    VTK::FiltersGeneral
    VTK::FiltersModeling
    VTK::FiltersSources
    VTK::IOGeometry
    VTK::IOLegacy
    VTK::IOPLY
    VTK::IOXML
    VTK::vtksys)
target_include_directories(ToonRenderMakeTestData
  PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Support")

add_executable(ToonRenderTestDriver ToonRenderTestDriver.cxx)
target_link_libraries(ToonRenderTestDriver
  PRIVATE
    ToonVTK::RenderingToon
    VTK::CommonCore
    VTK::IOImage
    VTK::RenderingCore
    VTK::TestingRendering
    VTK::jsoncpp
    VTK::vtksys)
target_include_directories(ToonRenderTestDriver
  PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Support")

set(toon_render_data "${CMAKE_CURRENT_BINARY_DIR}/data")
set(toon_render_out "${CMAKE_CURRENT_BINARY_DIR}/out")
set(toon_render_baselines "${PROJECT_SOURCE_DIR}/Testing/Data/Baseline")
file(MAKE_DIRECTORY "${toon_render_out}")
# ffprobe (Debian's ffmpeg) checks the movies; without it the movie test is left out.
find_program(TOONVTK_FFPROBE ffprobe)

add_test(NAME toon-render-make-data
  COMMAND ToonRenderMakeTestData "${toon_render_data}")
set_tests_properties(toon-render-make-data PROPERTIES FIXTURES_SETUP toon-render-data)

#[==[
toon_render_test(<name>
  [RENDER] [BASELINE] [FRAMES <n>] [MOVIE] [SAVE] [LOAD <test>] [SAME_AS <test>]
  [ERROR <text>] [EXIT <code>]
  [ARGS <toon-render arguments>...]
  [CHECKS <expression> <words> ...]
  [STDOUT <text>...] [STDERR <text>...]
  [ENVIRONMENT <VAR=value>...])

Adds the test toon-render-<name>. In every argument @OUT@ stands for its picture,
out/<name>.png, and @DATA@ for the folder of the generated input files. When ARGS
name @OUT@, the picture is checked: written on success, absent on an error.
RENDER: the test renders and is skipped without OpenGL. BASELINE: compare with
Testing/Data/Baseline/toon-render-<name>.png. ERROR: the run must fail with one
error line containing <text>. EXIT: the exit code it must end with.
FRAMES: the run writes <n> frames, and @OUT@ stands for out/<name>-%04d.png (the
frame-to-frame changes are measured); with MOVIE, for the movie out/<name>.ogv,
which ffprobe reads. SAVE: keep the report, with its measurements, for LOAD <test>
in a later test, whose checks then see it under <test> (the test runs after it).
SAME_AS <test>: LOAD <test>, and the picture must match that test's picture.
#]==]
function (toon_render_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "RENDER;BASELINE;MOVIE;SAVE" "ERROR;EXIT;FRAMES;LOAD;SAME_AS"
    "ARGS;CHECKS;STDOUT;STDERR;ENVIRONMENT")
  set(output "${toon_render_out}/${name}.png")
  if (arg_MOVIE)
    set(output "${toon_render_out}/${name}.ogv")
  elseif (DEFINED arg_FRAMES)
    set(output "${toon_render_out}/${name}-%04d.png")
  endif ()
  # @OUT@ and @DATA@ stand for the picture and the data folder in every argument.
  foreach (list IN ITEMS ERROR ARGS CHECKS STDOUT STDERR)
    if (DEFINED arg_${list})
      string(REPLACE "@OUT@" "${output}" arg_${list} "${arg_${list}}")
      string(REPLACE "@DATA@" "${toon_render_data}" arg_${list} "${arg_${list}}")
    endif ()
  endforeach ()
  set(driver_args --toon-render "$<TARGET_FILE:toon-render>" --temp "${toon_render_out}")
  if (arg_ARGS MATCHES "${output}")
    list(APPEND driver_args --output "${output}")
  endif ()
  if (arg_RENDER)
    list(APPEND driver_args --render)
  endif ()
  if (DEFINED arg_FRAMES)
    list(APPEND driver_args --frames "${arg_FRAMES}")
  endif ()
  if (arg_MOVIE)
    list(APPEND driver_args --ffprobe "${TOONVTK_FFPROBE}")
  endif ()
  if (arg_SAVE)
    list(APPEND driver_args --save-report "${toon_render_out}/${name}.json")
  endif ()
  if (DEFINED arg_SAME_AS)
    set(arg_LOAD "${arg_SAME_AS}")
    list(APPEND driver_args --baseline "${toon_render_out}/${arg_SAME_AS}.png" --max-differing 0)
  endif ()
  if (DEFINED arg_LOAD)
    list(APPEND driver_args --load-report "${arg_LOAD}" "${toon_render_out}/${arg_LOAD}.json")
  endif ()
  if (arg_BASELINE)
    list(APPEND driver_args --baseline "${toon_render_baselines}/toon-render-${name}.png")
  endif ()
  if (DEFINED arg_ERROR)
    list(APPEND driver_args --expect-error "${arg_ERROR}")
  endif ()
  if (DEFINED arg_EXIT)
    list(APPEND driver_args --expect-exit "${arg_EXIT}")
  endif ()
  list(LENGTH arg_CHECKS count)
  math(EXPR odd "${count} % 2")
  if (odd)
    message(FATAL_ERROR "toon_render_test(${name}): CHECKS come in pairs: expression, words")
  endif ()
  if (count GREATER 0)
    math(EXPR last "${count} - 1")
    foreach (i RANGE 0 ${last} 2)
      math(EXPR j "${i} + 1")
      list(GET arg_CHECKS ${i} expression)
      list(GET arg_CHECKS ${j} words)
      list(APPEND driver_args --check "${expression}" "${words}")
    endforeach ()
  endif ()
  foreach (text IN LISTS arg_STDOUT)
    list(APPEND driver_args --stdout-has "${text}")
  endforeach ()
  foreach (text IN LISTS arg_STDERR)
    list(APPEND driver_args --stderr-has "${text}")
  endforeach ()
  # Through toon-run, which opens a display where VTK needs one; not the tests that check
  # what happens without a display (ENVIRONMENT DISPLAY=).
  set(launcher "${TOONVTK_TEST_LAUNCHER}")
  if ("DISPLAY=" IN_LIST arg_ENVIRONMENT)
    set(launcher)
  endif ()
  add_test(NAME toon-render-${name}
    COMMAND ${launcher} $<TARGET_FILE:ToonRenderTestDriver> ${driver_args} -- ${arg_ARGS})
  set_tests_properties(toon-render-${name} PROPERTIES
    FIXTURES_REQUIRED toon-render-data
    SKIP_RETURN_CODE 125
    LABELS toon-render)
  if (arg_SAVE)
    set_tests_properties(toon-render-${name} PROPERTIES
      FIXTURES_SETUP toon-render-${name}-report)
  endif ()
  if (DEFINED arg_LOAD)
    set_tests_properties(toon-render-${name} PROPERTIES
      FIXTURES_REQUIRED "toon-render-data;toon-render-${arg_LOAD}-report")
  endif ()
  # An error test counts stderr's lines: no progress line may slip in on a slow machine
  # (toon-render prints progress for steps over a second) unless the test asks for them.
  if (arg_ERROR AND NOT arg_ENVIRONMENT MATCHES "TOON_RENDER_PROGRESS_DELAY")
    list(APPEND arg_ENVIRONMENT "TOON_RENDER_PROGRESS_DELAY=3600")
  endif ()
  if (arg_ENVIRONMENT)
    set_tests_properties(toon-render-${name} PROPERTIES ENVIRONMENT "${arg_ENVIRONMENT}")
  endif ()
endfunction ()

include(ToonRenderTests.cmake)
