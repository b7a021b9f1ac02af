#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# Fresh machine to picture: installs what is missing, builds, and renders the
# built-in scene (the same teapot near and far) to toon-demo.png.
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
build=${TOONVTK_BUILD_DIR:-$top/build}
"$top/scripts/setup.sh"
"$top/scripts/build.sh"
"$build/toon-run" "$build/bin/toon-render" -o "${1:-$top/toon-demo.png}"
echo "demo: wrote ${1:-$top/toon-demo.png}"
