# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# Reads callgrind_annotate's per-function listing and prints the instructions of the host
# (everything but the OpenGL driver: Mesa's swrast_dri.so, its JIT code "???", the GL
# dispatch, and libc's memcpy/memmove/memset, which the driver's buffer uploads and the
# final picture copy call) and of ToonVTK's own libraries, per frame per actor.
/^ *[0-9,]+ .*\[[^]]*\]$/ {
  n = $1
  gsub(",", "", n)
  match($0, /\[[^]]*\]$/)
  o = substr($0, RSTART + 1, RLENGTH - 2)
  sub(/.*\//, "", o)
  if (o !~ /swrast_dri|^\?\?\?$|libglapi|libGLdispatch|libGLX|libLLVM/ &&
    $0 !~ /__mem(cpy|move|set)/) host += n
  if (o ~ /ToonVTK|toon-actor-frames/) ours += n
}
END { printf "%10.0f %10.0f\n", host / frames / actors, ours / frames / actors }
