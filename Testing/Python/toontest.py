# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
"""Checks shared by the Python tests: picture capture, shade levels, baseline comparison.

The same measures as Testing/Support/vtkToonTestUtilities.h, in Python.
"""
import os
import sys

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
from vtkmodules.vtkTestingRendering import vtkTesting

SKIP = 125  # ctest's SKIP_RETURN_CODE for the rendering tests


def require_rendering():
    """Returns when this process can render. Otherwise: with TOONVTK_ALLOW_SKIP=1, prints
    "Skipped: <why>" and exits with SKIP; without it, fails saying how to get a display
    (ctest runs every rendering test through build/toon-run, which starts Xvfb)."""
    from toonvtk import vtkToonRenderEnvironment

    if vtkToonRenderEnvironment.CanRender():
        return
    reason = vtkToonRenderEnvironment.GetCannotRenderReason()
    if os.environ.get("TOONVTK_ALLOW_SKIP") == "1":
        print("Skipped:", reason)
        sys.exit(SKIP)
    print("FAILED: this rendering test cannot render: " + reason + "\nRun it through "
          "build/toon-run (ctest does), install Xvfb (scripts/setup.sh installs it), or set "
          "TOONVTK_ALLOW_SKIP=1 to skip the rendering tests.")
    sys.exit(1)


def capture(window):
    """The window's pixels as an (height, width, 3) uint8 array, bottom row first."""
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    image = grab.GetOutput()
    width, height, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())
    return pixels.reshape(height, width, 3)


def levels(pixels, keep, min_pixels=12, tolerance=2):
    """Distinct colours among the pixels `keep` (a boolean mask) selects, colours within
    `tolerance` per channel of a more frequent one merged into it, and only those covering
    at least `min_pixels` pixels: band interiors count, band edges do not. Returns a dict
    colour -> pixel count."""
    colours, counts = numpy.unique(pixels[keep].reshape(-1, 3), axis=0, return_counts=True)
    clusters = []
    for index in numpy.argsort(-counts, kind="stable"):
        colour = colours[index].astype(int)
        for cluster in clusters:
            if numpy.all(numpy.abs(cluster[0] - colour) <= tolerance):
                cluster[1] += int(counts[index])
                break
        else:
            clusters.append([colour, int(counts[index])])
    return {tuple(c): n for c, n in clusters if n >= min_pixels}


def near(mask, reach=2):
    """The pixels within `reach` pixels (in x and y) of one that `mask` selects. The outline's
    lines cover partial pixels at their edges, blending the ink with what lies under it; a
    count of band levels leaves out the pixels near ink and background (as
    toontest::WithoutPixelsNear does in C++)."""
    grown = mask.copy()
    height, width = mask.shape
    for dy in range(-reach, reach + 1):
        for dx in range(-reach, reach + 1):
            shifted = numpy.zeros_like(mask)
            shifted[max(0, dy):height + min(0, dy), max(0, dx):width + min(0, dx)] = \
                mask[max(0, -dy):height + min(0, -dy), max(0, -dx):width + min(0, -dx)]
            grown |= shifted
    return grown


def not_background(pixels, background=(255, 255, 255)):
    return numpy.any(pixels != numpy.array(background, dtype=pixels.dtype), axis=2)


def compare_with_baseline(window, baseline, temporary, threshold=0.05):
    """vtkTesting's image comparison against a committed PNG; True when they match. A missing
    baseline fails (vtkTesting would write the picture there and pass)."""
    if not os.path.isfile(baseline):
        print("no baseline image " + baseline, file=sys.stderr)
        return False
    testing = vtkTesting()
    for argument in ("-V", baseline, "-T", temporary):
        testing.AddArgument(argument)
    testing.SetRenderWindow(window)
    return testing.RegressionTest(threshold) == vtkTesting.PASSED


class Checks:
    """Prints each check's outcome in words; ok stays True while all pass."""

    def __init__(self):
        self.ok = True

    def __call__(self, passed, what):
        print(("  ok: " if passed else "  FAILED: ") + what, flush=True)
        self.ok = self.ok and bool(passed)
        return passed

    def exit(self):
        sys.exit(0 if self.ok else 1)
