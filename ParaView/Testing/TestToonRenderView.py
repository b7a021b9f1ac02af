# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch test of the Toon Render View and its screen outline.

pvbatch TestToonRenderView.py PLUGIN BASELINE_DIR OUTPUT_DIR

A sphere shown as Toon Surface with Outline Kind Screen and a box shown as plain Surface,
side by side in a Toon Render View (one process: the pass wraps the camera pass). Checks,
against a picture of the same scene without outline:
- the view's pass is on only while a visible Toon Surface asks for Screen or the view's
  Screen Outline is on (the information property ToonScreenOutlineActive, and the ink);
- the contours of both objects are inked (at least 95% of each object's contour pixels
  have ink within 2 pixels): being screen-space, the pass inks the box too;
- no ink inside the smooth sphere (farther from its contour than the widest line);
- the view's outline colour is used; selection works with the pass on; and the picture
  matches the committed baseline.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import toon_picture as tp  # noqa: E402

import numpy as np  # noqa: E402

from paraview.simple import *  # noqa: E402,F401,F403

PLUGIN, BASELINES, OUTPUT = sys.argv[1:4]
SIZE = [480, 300]
WHITE = (255, 255, 255)
BLACK = (0, 0, 0)
RED = (255, 0, 0)
ORANGE = [0.95, 0.55, 0.22]
BLUE = [0.35, 0.55, 0.9]
COVERAGE = 0.95
# The widest line (Screen Outline Maximum Width 4) reaches 2 pixels from its seed.
INTERIOR_MARGIN = 6


def screenshot(view, name):
    path = os.path.join(OUTPUT, name)
    SaveScreenshot(path, view, ImageResolution=SIZE)
    return path, tp.read_png(path)


def active(view):
    view.SMProxy.UpdatePropertyInformation()
    return view.SMProxy.GetProperty("ToonScreenOutlineActive").GetElement(0)


def main():
    LoadPlugin(PLUGIN, remote=False, ns=globals())
    view = tp.make_view(SIZE, (-1.0, 1.0, 1.5), "ToonRenderView")
    tp.check(view.ScreenOutline == 0 and view.ScreenOutlineWidthK == 5
             and view.ScreenOutlineMaximumWidth == 4,
             "Toon Render View defaults: Screen Outline off, Width K 5, widths up to 4 px")
    view.CameraPosition = [0.55, 0.6, 3.6]
    view.CameraFocalPoint = [0.55, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraViewAngle = 30

    sphere = Sphere(Radius=0.5, ThetaResolution=64, PhiResolution=64)
    srep = Show(sphere, view)
    srep.Representation = "Toon Surface"
    srep.DiffuseColor = ORANGE
    srep.OutlineKind = "None"
    box = Box(XLength=0.7, YLength=0.7, ZLength=0.7, Center=[1.3, 0.0, 0.0])
    brep = Show(box, view)
    brep.Representation = "Surface"
    brep.DiffuseColor = BLUE

    # The scene without any outline: the objects' masks.
    Render(view)
    tp.check(active(view) == 0, "no Toon Surface asks for Screen: the pass is off")
    _, plain = screenshot(view, "ToonRenderViewPlain.png")
    tp.check(tp.outline_mask(plain, BLACK, WHITE, 0.5).sum() == 0,
             "without the pass no black or grey pixel")
    objects = ~tp.background_mask(plain, WHITE)
    columns = np.arange(SIZE[0])[None, :]
    split = int(SIZE[0] * 0.55)
    sphere_mask = objects & (columns < split)
    box_mask = objects & (columns >= split)
    tp.check(sphere_mask.sum() > 5000 and box_mask.sum() > 3000,
             "both objects are in the picture (%d and %d pixels)"
             % (sphere_mask.sum(), box_mask.sum()))

    # Outline Kind Screen on the sphere's Toon Surface turns the view's pass on.
    srep.OutlineKind = "Screen"
    Render(view)
    tp.check(active(view) == 1, "a visible Toon Surface asks for Screen: the pass is on")
    path, pixels = screenshot(view, "ToonRenderViewScreen.png")
    tp.compare_with_baseline(path, BASELINES, OUTPUT)
    # ParaView's FXAA (on by default) smooths the lines after the pass: ink is black or
    # black blended with what is beside it.
    ink = tp.outline_mask(pixels, BLACK, WHITE, 0.5)
    for name, mask in (("sphere (Toon Surface)", sphere_mask), ("box (Surface)", box_mask)):
        covered, contour = tp.contour_coverage(mask, ink)
        tp.check(covered >= COVERAGE * contour,
                 "%s: %d of its %d contour pixels inked (%.1f%%, at least %.0f%%)"
                 % (name, covered, contour, 100.0 * covered / max(1, contour), 100 * COVERAGE))
    interior = sphere_mask & ~tp.dilate(~sphere_mask, INTERIOR_MARGIN)
    inside_ink = int((ink & interior).sum())
    tp.check(interior.sum() > 3000 and inside_ink == 0,
             "no ink inside the smooth sphere (%d ink pixels in its %d interior pixels)"
             % (inside_ink, interior.sum()))

    # Selection in the view with the pass on (ParaView takes the image-processing pass out
    # while it renders the ids, and the view leaves it out until the selection is done).
    SetActiveView(view)
    SetActiveSource(sphere)
    SelectSurfaceCells(Rectangle=[150, 100, 200, 200], View=view)
    extract = ExtractSelection(Input=sphere)
    extract.UpdatePipeline()
    cells = extract.GetDataInformation().GetNumberOfCells()
    Render(view)
    tp.check(cells > 0 and active(view) == 1,
             "surface cell selection in the Toon Render View picks %d cells, and the pass is "
             "on again after it" % cells)
    ClearSelection(sphere)

    # The view's colour.
    view.ScreenOutlineColor = [1.0, 0.0, 0.0]
    Render(view)
    _, red = screenshot(view, "ToonRenderViewRed.png")
    reds, blacks = tp.ink_mask(red, RED).sum(), tp.ink_mask(red, BLACK).sum()
    tp.check(reds >= 0.9 * tp.ink_mask(pixels, BLACK).sum() and blacks == 0,
             "Screen Outline Color red: %d red pixels where there were black ones, no black one"
             % reds)
    view.ScreenOutlineColor = [0.0, 0.0, 0.0]

    # Hidden, the Toon Surface asks for nothing; the view's own switch turns the pass on.
    Hide(sphere, view)
    Render(view)
    tp.check(active(view) == 0, "the Toon Surface asking for Screen hidden: the pass is off")
    view.ScreenOutline = 1
    Render(view)
    _, boxed = screenshot(view, "ToonRenderViewSwitch.png")
    covered, contour = tp.contour_coverage(box_mask, tp.outline_mask(boxed, BLACK, WHITE, 0.5))
    tp.check(active(view) == 1 and covered >= COVERAGE * contour,
             "Screen Outline on: the pass inks the box alone (%d of %d contour pixels)"
             % (covered, contour))
    Delete(brep)
    Delete(srep)
    Delete(view)


tp.run(main)
