#!/bin/sh
# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
# The ParaView GUI test: starts paraview (the plugin found through PV_PLUGIN_PATH) with a
# startup script that switches a data set to Toon Surface and saves a screenshot, then
# checks that picture with pvbatch.
#   run-gui-test.sh PARAVIEW PLUGIN_DIR TESTING_DIR OUTPUT_DIR
set -eu
paraview=$1
plugin_dir=$2
here=$3
out=$4
mkdir -p "$out"
rm -f "$out/ToonSurfaceGui.png" "$out/ToonRenderViewGui.png" "$out/gui.json"
status=0
PV_PLUGIN_PATH="$plugin_dir" TOONVTK_GUI_OUTPUT="$out" \
  timeout 300 "$paraview" --dr --script="$here/ToonSurfaceGuiStartup.py" --exit \
  >"$out/paraview.log" 2>&1 || status=$?
cat "$out/paraview.log"
if [ "$status" -ne 0 ]; then
  echo "run-gui-test: paraview exited with $status" >&2
  exit 1
fi
exec "${TOONVTK_PVBATCH:-pvbatch}" "$here/CheckToonSurfaceGui.py" "$out" "$here/Data/Baseline"
