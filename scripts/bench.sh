#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# The benchmark of the whole library: builds what it needs, runs build/bin/toon-bench where
# VTK can render (build/toon-run), prints one table and writes it, with the CSV and the
# plots, to ${TOONVTK_BENCH_DIR:-build/bench}.
#   ./scripts/bench.sh            the full run (8M-triangle rows included; long)
#   ./scripts/bench.sh --quick    a run of under two minutes
# Other arguments go to toon-bench (--repetitions=N, --only=frame,first,filter,toon-render).
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
build=${TOONVTK_BUILD_DIR:-$top/build}
out=${TOONVTK_BENCH_DIR:-$build/bench}
jobs=${TOONVTK_JOBS:-$(nproc 2>/dev/null || echo 2)}
if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$top" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build" -j "$jobs" --target toon-bench toon-render
mkdir -p "$out"
"$build/toon-run" "$build/bin/toon-bench" --csv="$out/bench.csv" --data="$out" \
  --toon-render="$build/bin/toon-render" "$@" | tee "$out/bench.txt"
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  /usr/bin/python3 "$top/scripts/bench-plot.py" "$out/bench.csv" "$out"
else
  echo "bench: no plots (python3-matplotlib is missing; scripts/setup.sh installs it)" >&2
fi
