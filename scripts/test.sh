#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# Fresh machine to green tests: installs what is missing, builds, and runs the
# whole test suite (rendering tests under Xvfb when this VTK renders through X).
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
build=${TOONVTK_BUILD_DIR:-$top/build}
"$top/scripts/setup.sh"
"$top/scripts/build.sh"
cd "$build"
# Each rendering test runs through toon-run (Xvfb where VTK needs X): plain ctest renders.
ctest --output-on-failure -j "${TOONVTK_TEST_JOBS:-2}"
# The ParaView plugin: built against ParaView 5.11's VTK 9.2 in build-paraview/,
# its tests run one at a time (each starts its own Xvfb).
"$top/scripts/build-paraview.sh"
cd "${TOONVTK_PARAVIEW_BUILD_DIR:-$top/build-paraview}"
ctest --output-on-failure
