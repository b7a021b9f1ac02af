#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# Compiles every library and tool source (syntax only) against VTK 9.2, the VTK
# that ParaView 5.11 bundles, without installing ParaView: python3-paraview and
# python3-vtk9 (which libvtk9-dev needs) cannot be installed together. Downloads
# paraview-dev's .deb with apt-get download and reads its headers.
# Needs a configured build tree (for the generated module headers): build/ or
# ${TOONVTK_BUILD_DIR}.
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
build=${TOONVTK_BUILD_DIR:-$top/build}
work=${TMPDIR:-/tmp}/toonvtk-vtk92
headers="$work/x/usr/include/paraview-5.11"
if [ ! -d "$headers" ]; then
  mkdir -p "$work"
  (cd "$work" && apt-get download paraview-dev >/dev/null 2>&1 && dpkg -x paraview-dev_*.deb x)
fi
[ -d "$build/Rendering" ] || { echo "check-vtk92: configure a build first (scripts/build.sh)" >&2; exit 1; }
failed=0
count=0
for f in "$top"/Rendering/*.cxx "$top"/Filters/*.cxx "$top"/Examples/toon-render/*.cxx; do
  count=$((count + 1))
  if ! g++ -std=c++17 -fsyntax-only -I"$headers" -I"$build/Rendering" -I"$build/Filters" \
      -I"$top/Rendering" -I"$top/Filters" -I"$top/Examples/toon-render" "$f"; then
    failed=$((failed + 1))
    echo "check-vtk92: $f does not compile against VTK 9.2" >&2
  fi
done
echo "check-vtk92: $count files, $failed failed"
[ "$failed" -eq 0 ]
