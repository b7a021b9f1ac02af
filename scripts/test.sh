#!/bin/sh
# Fresh machine to green tests: installs what is missing, builds, and runs the
# whole test suite (rendering tests under Xvfb when this VTK renders through X).
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
build=${TOONVTK_BUILD_DIR:-$top/build}
"$top/scripts/setup.sh"
"$top/scripts/build.sh"
cd "$build"
"$build/toon-run" ctest --output-on-failure -j "${TOONVTK_TEST_JOBS:-2}"
