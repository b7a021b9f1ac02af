#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# Builds into DIR a VTK 9.1 that renders through OSMesa with no X at all
# (VTK_OPENGL_HAS_OSMESA=ON, VTK_USE_X=OFF, VTK_DEFAULT_RENDER_WINDOW_OFFSCREEN=ON),
# with only the modules ToonVTK uses, for scripts/test-osmesa.sh:
#
#   scripts/osmesa-vtk.sh DIR
#
# Sources are Debian's own: `apt-get source vtk9 glew` (a deb-src entry for the
# mirrors and suites of the existing deb entries is added to /etc/apt/sources.list.d when
# there is none), OSMesa is Debian's libosmesa6-dev, and scripts/patches/vtk-9.1-*.patch
# are applied to VTK's source (a VTK bug on OSMesa that one actor in two windows meets).
# Debian's VTK source has its bundled GLEW removed and Debian's libGLEW is built for GLX
# only, while VTK 9.1 calls glewInit() on every context; so GLEW is built from its Debian
# source with `make SYSTEM=linux-osmesa` and installed into DIR next to VTK (same soname as
# Debian's libGLEW.so.2.2, found first through VTK's RUNPATH $ORIGIN).
#
# DIR afterwards: src/ (the sources), build/ (VTK's build tree, build.log),
# lib/cmake/vtk-9.1 (VTK_DIR), lib/libGLEW.so, include/GL. Steps already done
# are skipped, so a second run resumes. No Python wrapping: it would add a
# wrapper per class to an hour's build, so the project's Python tests are left
# out on this VTK (CMake says so). Takes about an hour on two idle cores; set
# TOONVTK_JOBS (default 2) and TOONVTK_NICE (default 19) to change how hard it
# uses the machine. Needs root (or sudo) for apt.
set -eu

[ $# -eq 1 ] || { echo "usage: osmesa-vtk.sh DIR" >&2; exit 2; }
dir=$1
jobs=${TOONVTK_JOBS:-2}
nice_n=${TOONVTK_NICE:-19}
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
say() { echo "osmesa-vtk: $*"; }

if [ "$(id -u)" -eq 0 ]; then as_root=""; else as_root="sudo"; fi
export DEBIAN_FRONTEND=noninteractive

# 1. A deb-src entry, and the packages to build with.
if ! grep -rqsE '^(deb-src|Types:.*deb-src)' /etc/apt/sources.list /etc/apt/sources.list.d/; then
  say "adding deb-src entries for the mirrors and suites of the deb entries"
  if [ -f /etc/apt/sources.list.d/debian.sources ]; then
    sed 's/^Types: deb$/Types: deb-src/' /etc/apt/sources.list.d/debian.sources |
      $as_root tee /etc/apt/sources.list.d/toonvtk-deb-src.sources >/dev/null
  fi
  if grep -qs '^deb ' /etc/apt/sources.list; then
    sed -n 's/^deb /deb-src /p' /etc/apt/sources.list |
      $as_root tee /etc/apt/sources.list.d/toonvtk-deb-src.list >/dev/null
  fi
  $as_root apt-get update -qq
fi
# The libraries VTK's enabled modules use from the system, as Debian's own build does
# (TBB too: Debian's amd64 VTK runs vtkSMPTools on TBB, and so does this one).
packages="dpkg-dev build-essential patch cmake ninja-build libosmesa6-dev
  libdouble-conversion-dev libeigen3-dev libexpat1-dev libfreetype-dev libjpeg-dev
  libjsoncpp-dev liblz4-dev liblzma-dev libogg-dev libpng-dev libtheora-dev libtiff-dev
  libutfcpp-dev zlib1g-dev libtbb-dev"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  say "installing$missing"
  # shellcheck disable=SC2086
  $as_root apt-get install -y -qq --no-install-recommends $missing
fi

# 2. Debian's sources of VTK 9.1 and GLEW.
mkdir -p "$dir/src"
vtk_src=$(ls -d "$dir"/src/vtk9-9.1.0* 2>/dev/null | head -n 1 || true)
glew_src=$(ls -d "$dir"/src/glew-2.* 2>/dev/null | head -n 1 || true)
if [ -z "$vtk_src" ] || [ -z "$glew_src" ]; then
  say "apt-get source vtk9 glew"
  (cd "$dir/src" && apt-get source -qq vtk9 glew 2>&1 | grep -v "^W: Download is performed unsandboxed" || true)
  vtk_src=$(ls -d "$dir"/src/vtk9-9.1.0* 2>/dev/null | head -n 1 || true)
  glew_src=$(ls -d "$dir"/src/glew-2.* 2>/dev/null | head -n 1 || true)
  if [ -z "$vtk_src" ] || [ -z "$glew_src" ]; then
    echo "osmesa-vtk: apt-get source vtk9 glew gave no sources in $dir/src" >&2
    exit 1
  fi
fi

# VTK's own fixes this project needs on that VTK, each described at the top of its file
# (applied once; a second run finds them applied).
here=$(cd "$(dirname "$0")" && pwd)
for p in "$here"/patches/vtk-9.1-*.patch; do
  if patch -d "$vtk_src" -p1 -R -s -f --dry-run < "$p" > /dev/null 2>&1; then
    continue
  fi
  say "applying $(basename "$p")"
  patch -d "$vtk_src" -p1 -N -s < "$p" || { echo "osmesa-vtk: $p does not apply to $vtk_src" >&2; exit 1; }
done

# 3. GLEW for OSMesa: glewInit() through OSMesaGetProcAddress, no GLX.
if [ ! -e "$dir/lib/libGLEW.so" ]; then
  say "building GLEW with SYSTEM=linux-osmesa"
  rm -rf "$dir/src/glew-osmesa"
  cp -a "$glew_src" "$dir/src/glew-osmesa"
  (cd "$dir/src/glew-osmesa" &&
    nice -n "$nice_n" make -j"$jobs" SYSTEM=linux-osmesa GLEW_DEST="$dir" LIBDIR="$dir/lib" glew.lib.shared &&
    make SYSTEM=linux-osmesa GLEW_DEST="$dir" LIBDIR="$dir/lib" install.lib install.include) \
    > "$dir/glew.log" 2>&1 || { tail -n 20 "$dir/glew.log" >&2; echo "osmesa-vtk: GLEW build failed ($dir/glew.log)" >&2; exit 1; }
fi
if ! ldd "$dir/lib/libGLEW.so" | grep -q OSMesa; then
  echo "osmesa-vtk: $dir/lib/libGLEW.so does not link libOSMesa" >&2
  exit 1
fi
# What VTK's vtkOSOpenGLRenderWindow does first: an OSMesa 3.2 core context, then
# glewInit(). Debian's GLX-only libGLEW answers "Missing GL version" here.
cat > "$dir/src/glew-osmesa-check.c" <<'CHECK'
#include <GL/glew.h>
#ifndef GLAPI
#define GLAPI extern
#endif
#ifndef GLAPIENTRY
#define GLAPIENTRY
#endif
#include <GL/osmesa.h>
#include <stdio.h>
int main(void)
{
  const int attribs[] = { OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE,
    OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 2, 0 };
  static unsigned char pixels[16 * 16 * 4];
  OSMesaContext context = OSMesaCreateContextAttribs(attribs, NULL);
  if (!context || !OSMesaMakeCurrent(context, pixels, GL_UNSIGNED_BYTE, 16, 16))
  {
    fprintf(stderr, "no OSMesa OpenGL 3.2 core context\n");
    return 1;
  }
  GLenum status = glewInit();
  if (status != GLEW_OK)
  {
    fprintf(stderr, "glewInit: %s\n", (const char*)glewGetErrorString(status));
    return 1;
  }
  printf("glewInit on OSMesa: %s, OpenGL %s\n", (const char*)glGetString(GL_RENDERER),
    (const char*)glGetString(GL_VERSION));
  OSMesaDestroyContext(context);
  return 0;
}
CHECK
cc "$dir/src/glew-osmesa-check.c" -I"$dir/include" -L"$dir/lib" -Wl,-rpath,"$dir/lib" -lGLEW -lOSMesa \
  -o "$dir/src/glew-osmesa-check"
check=$(unset DISPLAY; "$dir/src/glew-osmesa-check") ||
  { echo "osmesa-vtk: the GLEW in $dir/lib cannot initialise on an OSMesa context" >&2; exit 1; }
say "$check"

# 4. VTK: only ToonVTK's modules (the top CMakeLists.txt's find_package(VTK) list,
# IOOggTheora for toon-render's --movie, and their dependencies).
modules="CommonColor CommonCore CommonDataModel CommonExecutionModel CommonMath CommonMisc
  CommonSystem CommonTransforms
  FiltersCore FiltersExtraction FiltersGeneral FiltersGeometry FiltersHybrid FiltersModeling
  FiltersParallel FiltersSources
  ImagingCore ImagingSources
  IOCore IOGeometry IOImage IOLegacy IOOggTheora IOPLY IOXML
  InteractionStyle
  RenderingCore RenderingOpenGL2 RenderingUI
  TestingCore TestingRendering"
enable=""
for m in $modules; do enable="$enable -DVTK_MODULE_ENABLE_VTK_$m=YES"; done
# Debian's own choice of system libraries (debian/rules), for the modules enabled here.
external=""
for m in doubleconversion eigen expat freetype glew jpeg jsoncpp lz4 lzma ogg png theora tiff utf8 zlib; do
  external="$external -DVTK_MODULE_USE_EXTERNAL_VTK_$m=ON"
done
groups=""
for g in Imaging MPI Qt Rendering StandAlone Views Web; do groups="$groups -DVTK_GROUP_ENABLE_$g=DONT_WANT"; done

if [ ! -f "$dir/build/build.ninja" ]; then
  say "configuring VTK in $dir/build"
  # shellcheck disable=SC2086
  cmake -S "$vtk_src" -B "$dir/build" -G Ninja \
    -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_INSTALL_PREFIX="$dir" \
    -DCMAKE_INSTALL_LIBDIR=lib \
    -DCMAKE_INSTALL_RPATH='$ORIGIN' \
    -DBUILD_SHARED_LIBS=ON \
    -DVTK_BUILD_ALL_MODULES=OFF \
    -DVTK_BUILD_TESTING=OFF \
    -DVTK_BUILD_EXAMPLES=OFF \
    -DVTK_BUILD_DOCUMENTATION=OFF \
    -DVTK_ENABLE_REMOTE_MODULES=OFF \
    -DVTK_USE_MPI=OFF \
    -DVTK_SMP_IMPLEMENTATION_TYPE=TBB \
    -DVTK_WRAP_JAVA=OFF \
    -DVTK_WRAP_PYTHON=OFF \
    -DVTK_USE_X=OFF \
    -DVTK_OPENGL_HAS_OSMESA=ON \
    -DVTK_OPENGL_HAS_EGL=OFF \
    -DVTK_DEFAULT_RENDER_WINDOW_OFFSCREEN=ON \
    -DGLEW_INCLUDE_DIR="$dir/include" \
    -DGLEW_LIBRARY="$dir/lib/libGLEW.so" \
    $groups $enable $external \
    > "$dir/configure.log" 2>&1 || { tail -n 30 "$dir/configure.log" >&2; echo "osmesa-vtk: VTK configure failed ($dir/configure.log)" >&2; exit 1; }
fi
grep -q '^#define VTK_OPENGL_HAS_OSMESA' "$dir/build/Rendering/OpenGL2/vtkRenderingOpenGLConfigure.h" || {
  echo "osmesa-vtk: the configured VTK does not have VTK_OPENGL_HAS_OSMESA" >&2; exit 1; }

# The CPU time of the compilers (user + system, from the shell's `times`), which a busy
# machine does not stretch as it stretches the wall time: on N idle cores the build takes
# about CPU / N.
# (`times` runs in this shell, not in a $(...) subshell, which has no children of its own.)
children_cpu_s() {
  awk 'NR == 2 { n = split($1 " " $2, t, " "); s = 0;
    for (i = 1; i <= n; i++) { split(t[i], p, /[ms]/); s += 60 * p[1] + p[2] } printf "%d", s }' "$1"
}
say "building VTK (log: $dir/build/build.log)"
start=$(date +%s)
times > "$dir/build/times-before.txt"
nice -n "$nice_n" ninja -C "$dir/build" -j"$jobs" > "$dir/build/build.log" 2>&1 ||
  { tail -n 30 "$dir/build/build.log" >&2; echo "osmesa-vtk: VTK build failed ($dir/build/build.log)" >&2; exit 1; }
times > "$dir/build/times-after.txt"
cpu=$(( $(children_cpu_s "$dir/build/times-after.txt") - $(children_cpu_s "$dir/build/times-before.txt") ))
ninja -C "$dir/build" install > "$dir/build/install.log" 2>&1 ||
  { tail -n 30 "$dir/build/install.log" >&2; echo "osmesa-vtk: VTK install failed ($dir/build/install.log)" >&2; exit 1; }
say "built in $(( ($(date +%s) - start) / 60 )) min wall, $(( cpu / 60 )) min CPU ($jobs jobs); VTK_DIR=$dir/lib/cmake/vtk-9.1"
