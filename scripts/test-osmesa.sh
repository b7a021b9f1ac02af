#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# Builds ToonVTK against the OSMesa VTK that scripts/osmesa-vtk.sh built into DIR and
# runs the whole ctest suite with no X server at all:
#
#   scripts/test-osmesa.sh DIR
#
# Build folder: ${TOONVTK_OSMESA_BUILD_DIR:-build-osmesa}. DISPLAY (and XAUTHORITY,
# WAYLAND_DISPLAY) are unset. As root, everything runs in private PID and mount
# namespaces (unshare) where Xvfb and xvfb-run are replaced by a stub that fails and
# leaves a mark, so no test can start an X server, /tmp/.X11-unix is empty, and the check that no Xvfb runs
# (before the build and after the tests) sees only this script's processes, not
# another user's Xvfb on the same machine. Not as root, the check is machine-wide and
# fails if any Xvfb runs. Also fails when build-osmesa/toon-run would start Xvfb, or
# toon-render links libX11. The exit status is ctest's, or 1 for a failed check.
set -eu
[ $# -eq 1 ] || { echo "usage: test-osmesa.sh DIR (the folder scripts/osmesa-vtk.sh built)" >&2; exit 2; }
dir=$(cd "$1" 2>/dev/null && pwd) || { echo "test-osmesa: no folder '$1'" >&2; exit 1; }
top=$(cd "$(dirname "$0")/.." && pwd)
build=${TOONVTK_OSMESA_BUILD_DIR:-$top/build-osmesa}
jobs=${TOONVTK_JOBS:-2}
vtk_dir="$dir/lib/cmake/vtk-9.1"
fail() { echo "test-osmesa: $*" >&2; exit 1; }

gl_header=$(ls "$dir"/include/vtk-9.1/vtkRenderingOpenGLConfigure.h 2>/dev/null || true)
if [ ! -f "$vtk_dir/vtk-config.cmake" ] || [ -z "$gl_header" ]; then
  fail "$dir holds no installed VTK (run scripts/osmesa-vtk.sh $1 first)"
fi
grep -q '^#define VTK_OPENGL_HAS_OSMESA' "$gl_header" || fail "the VTK in $dir is not built with OSMesa"

# Into private namespaces, once: the stub over the X server binaries lives there only.
if [ -z "${TOONVTK_OSMESA_INSIDE:-}" ] && [ "$(id -u)" -eq 0 ] && command -v unshare >/dev/null 2>&1; then
  export TOONVTK_OSMESA_INSIDE=1
  exec unshare --pid --fork --mount-proc --mount "$0" "$@"
fi

mark="$build/x-server-attempts.log"
mkdir -p "$build"
rm -f "$mark"
if [ -n "${TOONVTK_OSMESA_INSIDE:-}" ]; then
  stub="$build/no-x-server"
  printf '#!/bin/sh\necho "test-osmesa: refused to start an X server: $0 $*" | tee -a "%s" >&2\nexit 1\n' \
    "$mark" > "$stub"
  chmod +x "$stub"
  for x in Xvfb xvfb-run Xorg X; do
    p=$(command -v "$x" 2>/dev/null || true)
    [ -z "$p" ] || mount --bind "$stub" "$p"
  done
  # Other users' X servers' sockets are out of reach as well.
  [ ! -d /tmp/.X11-unix ] || mount -t tmpfs none /tmp/.X11-unix
  echo "test-osmesa: in private PID and mount namespaces; Xvfb and xvfb-run refuse to start here"
fi
unset DISPLAY XAUTHORITY WAYLAND_DISPLAY

no_xvfb() {
  if pgrep -x Xvfb >/dev/null; then
    pgrep -a -x Xvfb >&2
    fail "an Xvfb process runs $1"
  fi
}
no_xvfb "before the build"

# The consumer project of the installed-package test finds VTK and GLEW through this too.
export CMAKE_PREFIX_PATH="$dir${CMAKE_PREFIX_PATH:+:$CMAKE_PREFIX_PATH}"
cmake -S "$top" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DVTK_DIR="$vtk_dir" -DCMAKE_PREFIX_PATH="$dir"
# find_package(VTK) goes on to Debian's VTK when the one in DIR does not suit.
used=$(sed -n 's/^VTK_DIR:[A-Z]*=//p' "$build/CMakeCache.txt")
[ "$used" = "$vtk_dir" ] || fail "the build uses the VTK in '$used', not $vtk_dir"
grep -q '^needs_x=OFF$' "$build/toon-run" || fail "$build/toon-run would start Xvfb (needs_x is not OFF)"
nice -n "${TOONVTK_NICE:-10}" ninja -C "$build" -j"$jobs"
# X's OpenGL (libGL/libGLX) anywhere, or X in VTK's own rendering library. (libX11 itself may
# come in through Debian's libtheoradec, which links cairo: not a display connection.)
gl_lib=$(ls "$dir"/lib/libvtkRenderingOpenGL2-*.so.1 2>/dev/null | head -n 1)
if ldd "$build/bin/toon-render" | grep -E 'libGLX|libGL\.so' ||
  { [ -n "$gl_lib" ] && readelf -d "$gl_lib" | grep -E 'NEEDED.*(libX11|libGLX|libGL\.so)'; }; then
  fail "toon-render or VTK's OpenGL library links X's OpenGL"
fi

status=0
(cd "$build" && ctest --output-on-failure -j "$jobs") || status=$?
no_xvfb "after the tests"
[ ! -s "$mark" ] || fail "something tried to start an X server (see $mark)"
echo "test-osmesa: ctest exit status $status, no X server ran"
exit $status
