#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# Installs the Debian 12 packages ToonVTK needs, only those that are missing.
# Runs apt-get as root (directly, or through sudo when not root).
set -eu

packages="
  cmake
  ninja-build
  g++
  libvtk9-dev
  libglm-dev
  libgtest-dev
  libcli11-dev
  ffmpeg
  python3-matplotlib
  valgrind
  time
  xvfb
  xauth
  libgl1-mesa-dri
  libosmesa6-dev
  python3-vtk9
  paraview
  paraview-dev
  python3-dev
  clang
  libclang-rt-14-dev
  python3-numpy
  openmpi-bin
"

missing=""
for p in $packages; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done

if [ -z "$missing" ]; then
  echo "setup: all packages present"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  as_root=""
elif command -v sudo >/dev/null 2>&1; then
  as_root="sudo"
else
  echo "setup: missing packages:$missing; run this script as root or install sudo" >&2
  exit 1
fi

echo "setup: installing$missing"
export DEBIAN_FRONTEND=noninteractive
$as_root apt-get update -qq
# shellcheck disable=SC2086
$as_root apt-get install -y -qq --no-install-recommends $missing
