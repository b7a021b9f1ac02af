#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# Configures and builds the ParaView 5.11 plugin (ParaView/) in
# ${TOONVTK_PARAVIEW_BUILD_DIR:-build-paraview}, against Debian's paraview-dev.
#
# find_package(ParaView) checks that python3-paraview's files exist, and that
# package cannot be installed next to python3-vtk9 (both own the system
# Python's vtkmodules). So python3-paraview is unpacked into the build folder
# (apt-get download + dpkg -x; pvbatch's tests use it too, through PYTHONPATH),
# and the configure and build run in a private mount namespace where overlay
# mounts lay its files over /usr/lib/python3/dist-packages, /usr/bin and the
# wrapping hierarchy files (/usr/lib/x86_64-linux-gnu/vtk/hierarchy). Nothing
# outside that namespace changes. Needs root (unshare, mount).
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
build=${TOONVTK_PARAVIEW_BUILD_DIR:-$top/build-paraview}
jobs=${TOONVTK_JOBS:-$(nproc 2>/dev/null || echo 2)}
pvpython="$build/python3-paraview"

if [ ! -d "$pvpython/usr/lib/python3/dist-packages/paraview" ]; then
  mkdir -p "$build/deb"
  rm -f "$build"/deb/python3-paraview_*.deb
  (cd "$build/deb" && apt-get download python3-paraview 2>&1 | grep -v "^W: Download is performed unsandboxed" || true)
  deb=$(ls "$build"/deb/python3-paraview_*.deb 2>/dev/null | head -n 1)
  if [ -z "$deb" ]; then
    echo "build-paraview: could not download python3-paraview (apt-get download python3-paraview)" >&2
    exit 1
  fi
  rm -rf "$pvpython.tmp"
  dpkg -x "$deb" "$pvpython.tmp"
  mv "$pvpython.tmp" "$pvpython"
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "build-paraview: needs root for the private mount namespace (unshare --mount)" >&2
  exit 1
fi

export TOONVTK_TOP="$top" TOONVTK_BUILD="$build" TOONVTK_PVPYTHON="$pvpython" TOONVTK_JOBS_N="$jobs"
unshare --mount sh -eu -c '
  mount --make-rprivate /
  mount -t overlay overlay \
    -o "lowerdir=$TOONVTK_PVPYTHON/usr/lib/python3/dist-packages:/usr/lib/python3/dist-packages" \
    /usr/lib/python3/dist-packages
  mount -t overlay overlay -o "lowerdir=$TOONVTK_PVPYTHON/usr/bin:/usr/bin" /usr/bin
  mount -t overlay overlay \
    -o "lowerdir=$TOONVTK_PVPYTHON/usr/lib/x86_64-linux-gnu/vtk/hierarchy:/usr/lib/x86_64-linux-gnu/vtk/hierarchy" \
    /usr/lib/x86_64-linux-gnu/vtk/hierarchy
  cmake -S "$TOONVTK_TOP/ParaView" -B "$TOONVTK_BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release
  cmake --build "$TOONVTK_BUILD" -j "$TOONVTK_JOBS_N"
'
