#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
#
# Builds the library, toon-render and the C++ tests with clang's AddressSanitizer and
# UndefinedBehaviorSanitizer in ${TOONVTK_ASAN_BUILD_DIR:-build-asan}, and runs them with leak
# detection on. A report from this project's code fails the run; reports from Mesa, X and
# the loader are suppressed in Testing/Sanitizers (one line of reason each). The Python
# package is left out: a sanitized extension module needs the runtime preloaded into Python.
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
build=${TOONVTK_ASAN_BUILD_DIR:-$top/build-asan}
jobs=${TOONVTK_JOBS:-$(nproc 2>/dev/null || echo 2)}
"$top/scripts/setup.sh"
CC=clang CXX=clang++ cmake -S "$top" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTOONVTK_SANITIZE=address,undefined -DTOONVTK_WRAP_PYTHON=OFF
cmake --build "$build" -j "$jobs"
supp="$top/Testing/Sanitizers"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="suppressions=$supp/ubsan.supp:print_stacktrace=1:halt_on_error=1"
cd "$build"
ctest --output-on-failure -j "${TOONVTK_TEST_JOBS:-2}"
