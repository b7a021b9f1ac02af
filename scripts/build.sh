#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# Configures and builds ToonVTK in ${TOONVTK_BUILD_DIR:-build}.
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
build=${TOONVTK_BUILD_DIR:-$top/build}
jobs=${TOONVTK_JOBS:-$(nproc 2>/dev/null || echo 2)}
cmake -S "$top" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$jobs"
