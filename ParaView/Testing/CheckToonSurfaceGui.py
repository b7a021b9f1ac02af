# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
"""Checks what the ParaView GUI test wrote (pvbatch CheckToonSurfaceGui.py OUTPUT BASELINES)."""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import toon_picture as tp  # noqa: E402

OUTPUT, BASELINES = sys.argv[1:3]
WHITE = (255, 255, 255)


def main():
    path = os.path.join(OUTPUT, "ToonSurfaceGui.png")
    result_path = os.path.join(OUTPUT, "gui.json")
    tp.check(os.path.exists(path) and os.path.exists(result_path),
             "the GUI's startup script wrote its picture and its numbers")
    with open(result_path) as f:
        result = json.load(f)
    tp.check("Toon Surface" in result["representations"],
             "the GUI lists 'Toon Surface' among %s" % result["representations"])
    tp.compare_with_baseline(path, BASELINES, OUTPUT)
    pixels = tp.read_png(path)
    levels = tp.shade_levels(pixels, tp.object_mask(pixels, WHITE))
    tp.check(len(levels) == result["bands"] == 5,
             "GUI: %d shade levels counted, %g bands reported (5 expected)"
             % (len(levels), result["bands"]))
    boundary, ringed = tp.silhouette_counts(pixels, WHITE)
    tp.check(result["outlineWidth"] >= 1 and ringed >= 0.98 * boundary,
             "GUI: outline %.2f px wide, %d of %d edge pixels are outline"
             % (result["outlineWidth"], ringed, boundary))

    # The Toon Render View made in the GUI, with Outline Kind Screen.
    screen = tp.read_png(os.path.join(OUTPUT, "ToonRenderViewGui.png"))
    sphere = ~tp.background_mask(screen, WHITE)
    covered, contour = tp.contour_coverage(sphere, tp.outline_mask(screen, (0, 0, 0), WHITE, 0.5))
    tp.check(result["screenOutlineActive"] == 1 and covered >= 0.95 * contour,
             "GUI Toon Render View: the screen outline inks %d of the sphere's %d contour "
             "pixels" % (covered, contour))


tp.run(main)
