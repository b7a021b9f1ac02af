#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# Instructions per frame per actor of each rendering kind, counted by valgrind's callgrind
# (a count a shared machine's load does not change): build/bin/toon-actor-frames draws
# FRAMES frames of ACTORS small actors (toon-bench's actor rows) in a window of
# ${TOONVTK_COUNT_SIZE:-160x120} pixels (few pixels: the host's work per actor is what is
# counted), and only the frames are counted (--toggle-collect=ToonDrawFrames). llvmpipe
# renders in this thread (LP_NUM_THREADS=0), so its work is counted too, nearly the same for
# every kind.
#   ./scripts/count-actor-frames.sh [ACTORS [FRAMES [KIND...]]]
# TOONVTK_COUNT_ONLY=1 prints the table again from the files a run left.
# Writes callgrind.out.KIND files to ${TOONVTK_COUNT_DIR:-build/count} for callgrind_annotate.
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
build=${TOONVTK_BUILD_DIR:-$top/build}
out=${TOONVTK_COUNT_DIR:-$build/count}
actors=${1:-1000}
frames=${2:-3}
[ $# -gt 0 ] && shift
[ $# -gt 0 ] && shift
kinds=${*:-plain painter painter+silhouette painter+gpu-silhouette}
size=${TOONVTK_COUNT_SIZE:-160x120}
command -v valgrind >/dev/null 2>&1 ||
  { echo "count-actor-frames: valgrind is missing (scripts/setup.sh installs it)" >&2; exit 1; }
mkdir -p "$out"
echo "instructions per frame per actor; host: all but the OpenGL driver; ours: ToonVTK's libraries"
printf '%-24s %12s %10s %10s\n' kind all host ours
for kind in $kinds; do
  file="$out/callgrind.out.$kind"
  [ "${TOONVTK_COUNT_ONLY:-0}" = 1 ] ||
  LP_NUM_THREADS=0 "$build/toon-run" valgrind --tool=callgrind --toggle-collect=ToonDrawFrames \
    --callgrind-out-file="$file" "$build/bin/toon-actor-frames" --kind="$kind" \
    --actors="$actors" --frames="$frames" --width="${size%x*}" --height="${size#*x}" >"$out/$kind.log" 2>&1 ||
    { echo "count-actor-frames: $kind failed, see $out/$kind.log" >&2; exit 1; }
  total=$(sed -n 's/^summary: *\([0-9]*\).*/\1/p' "$file")
  split=$(callgrind_annotate --threshold=100 "$file" |
    awk -v frames="$frames" -v actors="$actors" -f "$top/scripts/count-summary.awk")
  awk -v k="$kind" -v t="$total" -v f="$frames" -v a="$actors" -v s="$split" \
    'BEGIN { printf "%-24s %12.0f %s\n", k, t / f / a, s }'
done
