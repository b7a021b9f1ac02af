# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
"""Picture checks shared by the plugin's tests (run inside pvbatch or pvpython).

Pictures are read with VTK's PNG reader and handled as numpy arrays of shape
(height, width, 3), top row first.
"""
import colorsys
import os
import shutil

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

# A pixel differs from the baseline when one of its channels differs by more than this.
CHANNEL_TOLERANCE = 24
# At most this fraction of the pixels may differ (0.5%).
DIFFERING_FRACTION = 0.005
# A colour is a shade level when it covers at least this fraction of the object's pixels.
LEVEL_FRACTION = 0.004


class CheckFailed(Exception):
    pass


def make_view(size, light_position, view_type="RenderView"):
    """A render view of `size` on white, without orientation axes, lit by one light fixed to
    the camera at `light_position` instead of ParaView's light kit: a sphere then shows its
    whole light range, so every band is in the picture. `view_type` is the view proxy's name
    (the plugin's "ToonRenderView" is a render view too)."""
    from paraview.simple import AddLight, CreateView

    view = CreateView(view_type)
    view.ViewSize = size
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    view.UseLight = 0
    light = AddLight(view=view)
    light.Coords = "Camera"
    light.Position = list(light_position)
    light.FocalPoint = [0.0, 0.0, 0.0]
    return view


def check(condition, message):
    print(("ok: " if condition else "FAILED: ") + message, flush=True)
    if not condition:
        raise CheckFailed(message)


def read_png(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    pixels = vtk_to_numpy(scalars).reshape(height, width, scalars.GetNumberOfComponents())
    return np.ascontiguousarray(pixels[::-1, :, :3]).astype(np.int32)


def compare_with_baseline(picture_path, baseline_dir, output_dir):
    """The picture against the committed baseline of the same name: at most 0.5% of the
    pixels may differ by more than CHANNEL_TOLERANCE in a channel."""
    name = os.path.basename(picture_path)
    baseline = os.path.join(baseline_dir, name)
    if not os.path.exists(baseline):
        shutil.copy(picture_path, os.path.join(output_dir, "new-" + name))
        check(False, "%s: no baseline %s (the picture is in %s)" % (name, baseline, output_dir))
    a = read_png(picture_path)
    b = read_png(baseline)
    check(a.shape == b.shape, "%s: size %s matches the baseline's %s" % (name, a.shape, b.shape))
    differing = np.any(np.abs(a - b) > CHANNEL_TOLERANCE, axis=2)
    fraction = differing.mean()
    if fraction > DIFFERING_FRACTION:
        diff = (differing * 255).astype(np.uint8)
        np.save(os.path.join(output_dir, "diff-" + name + ".npy"), diff)
    check(fraction <= DIFFERING_FRACTION,
          "%s: %.3f%% of the pixels differ from the baseline (at most %.1f%%)"
          % (name, 100 * fraction, 100 * DIFFERING_FRACTION))


def background_mask(pixels, background):
    return np.all(np.abs(pixels - np.array(background)) <= 2, axis=2)


def outline_mask(pixels, outline_color, background=(255, 255, 255), coverage=0.25):
    """Pixels of the outline colour, or of the outline colour blended with the background
    (the lines are antialiased) by at least `coverage` of outline."""
    o = np.array(outline_color, dtype=float)
    b = np.array(background, dtype=float)
    ob = o - b
    rel = pixels - b
    t = (rel @ ob) / float(ob @ ob)
    residual = np.linalg.norm(rel - t[..., None] * ob, axis=2)
    return (t >= coverage) & (residual <= 12.0)


def object_mask(pixels, background, outline_color=(0, 0, 0)):
    return ~background_mask(pixels, background) & ~outline_mask(
        pixels, outline_color, background, coverage=0.02)


def shade_levels(pixels, mask, tolerance=6):
    """The shade levels of a surface of one colour: its pixels' colours, grouped (colours
    within `tolerance` in every channel of a more frequent one join it: rasterization leaves
    a few values off by one), keeping the groups that cover at least LEVEL_FRACTION of the
    masked pixels. Returns the groups' colours, most frequent first."""
    colours = pixels[mask]
    if len(colours) == 0:
        return []
    values, counts = np.unique(colours, axis=0, return_counts=True)
    order = np.argsort(-counts)
    centres = []
    sizes = []
    for i in order:
        for j, centre in enumerate(centres):
            if np.max(np.abs(values[i] - centre)) <= tolerance:
                sizes[j] += counts[i]
                break
        else:
            centres.append(values[i])
            sizes.append(counts[i])
    return [tuple(int(x) for x in c) for c, n in zip(centres, sizes)
            if n >= LEVEL_FRACTION * len(colours)]


def ink_mask(pixels, colour):
    """Pixels of exactly one colour (within 2 in every channel): the screen outline's lines,
    which are opaque and not antialiased."""
    return np.all(np.abs(pixels - np.array(colour)) <= 2, axis=2)


def dilate(mask, steps):
    """The mask grown by `steps` pixels (4-neighbours, once per step)."""
    for _ in range(steps):
        mask = mask | _touching(mask)
    return mask


def contour_coverage(object_mask, ink, radius=2):
    """(covered, contour): how many of the object's pixels next to a pixel outside it have an
    ink pixel at most `radius` pixels away, and how many there are (the C++ outline tests'
    Coverage() check)."""
    contour = object_mask & _touching(~object_mask)
    covered = contour & dilate(ink, radius)
    return int(covered.sum()), int(contour.sum())


def _touching(mask):
    near = np.zeros_like(mask)
    near[1:, :] |= mask[:-1, :]
    near[:-1, :] |= mask[1:, :]
    near[:, 1:] |= mask[:, :-1]
    near[:, :-1] |= mask[:, 1:]
    return near


def silhouette_counts(pixels, background, outline_color=(0, 0, 0)):
    """(boundary, ringed): how many non-background pixels touch the background, and how many
    of those are outline pixels or have one next to them. With an outline all around the
    object, ringed equals boundary: no pixel of the object's own colour touches the
    background."""
    bg = background_mask(pixels, background)
    outline = outline_mask(pixels, outline_color, background, coverage=0.1)
    boundary = ~bg & _touching(bg)
    ringed = boundary & (outline | _touching(outline))
    return int(boundary.sum()), int(ringed.sum())


def hues(pixels, mask, min_value=0.15):
    """Hue (0 to 1) of the masked pixels bright and saturated enough to have one."""
    rgb = pixels[mask] / 255.0
    out = []
    for r, g, b in rgb:
        h, s, v = colorsys.rgb_to_hsv(r, g, b)
        if v >= min_value and s >= 0.2:
            out.append(h)
    return np.array(out)


def hue_distance(a, b):
    d = np.abs(a - b)
    return np.minimum(d, 1.0 - d)


def run(main):
    """Runs a test's main(). A failed check ends the script with an exception, which makes
    pvbatch exit with 1 (sys.exit() inside pvbatch breaks its teardown of the render
    window under X)."""
    main()
