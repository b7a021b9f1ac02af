# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
"""Cel shading from Python, rendered offscreen and checked by numbers and against a baseline:
a near and a far sphere with silhouettes, the shade levels counted in each equal to the band
count the painter reports; outline pixels present, thicker near; colour by a cell array keeps
its hues.

Arguments: BASELINE.png TEMPORARY_FOLDER
"""
import sys

import numpy
from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkFiltersCore import vtkElevationFilter
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkLight,
    vtkPolyDataMapper,
    vtkRenderWindow,
    vtkRenderer,
)

from toonvtk import vtkDistanceBinnedToonPainter, vtkToonOutline

import toontest

toontest.require_rendering()
baseline, temporary = sys.argv[1], sys.argv[2]
check = toontest.Checks()


def sphere_actor(x, z):
    sphere = vtkSphereSource()
    sphere.SetCenter(x, 0.0, z)
    sphere.SetThetaResolution(96)
    sphere.SetPhiResolution(96)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(sphere.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    prop = actor.GetProperty()
    prop.SetColor(0.95, 0.55, 0.2)
    prop.SetAmbient(0.0)
    prop.SetDiffuse(1.0)
    prop.SetSpecular(0.0)
    return actor


near, far = sphere_actor(-1.3, -6.0), sphere_actor(3.0, -16.0)
renderer = vtkRenderer()
renderer.SetBackground(1.0, 1.0, 1.0)
light = vtkLight()  # from the upper left: every band shows along the terminator
light.SetLightTypeToCameraLight()
light.SetPosition(-1.0, 1.0, 0.8)
light.SetFocalPoint(0.0, 0.0, 0.0)
renderer.AutomaticLightCreationOff()
renderer.AddLight(light)
camera = renderer.GetActiveCamera()
camera.SetPosition(0.0, 0.0, 0.0)
camera.SetFocalPoint(0.0, 0.0, -1.0)
camera.SetViewAngle(30.0)

painter = vtkDistanceBinnedToonPainter()
painter.GetBandMapping().SetK(36.0)
painter.SetMinimumBands(2)
painter.SetMaximumBands(8)
outlines = {}
for name, actor in (("near", near), ("far", far)):
    renderer.AddActor(actor)
    check(painter.Attach(actor), f"the {name} sphere is attached")
    outline = vtkToonOutline.AddOutline(renderer, actor, vtkToonOutline.Silhouette)
    outline.SetDistanceReference(painter.GetDistanceReference())
    outline.GetWidthMapping().SetK(24.0)
    outline.SetMaximumWidth(6.0)
    outlines[name] = outline
renderer.ResetCameraClippingRange()

window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetMultiSamples(0)
window.SetSize(480, 300)
window.AddRenderer(renderer)
pixels = toontest.capture(window)
height, width, _ = pixels.shape
background = numpy.array([255, 255, 255])


def region(actor, margin=3):
    """A mask of the screen rectangle of the actor's bounds."""
    b = actor.GetBounds()
    xs, ys = [], []
    for corner in range(8):
        renderer.SetWorldPoint(b[corner & 1], b[2 + ((corner >> 1) & 1)], b[4 + ((corner >> 2) & 1)], 1.0)
        renderer.WorldToDisplay()
        x, y, _ = renderer.GetDisplayPoint()
        xs.append(x)
        ys.append(y)
    mask = numpy.zeros((height, width), dtype=bool)
    mask[max(0, int(min(ys)) - margin):int(max(ys)) + margin + 1,
         max(0, int(min(xs)) - margin):int(max(xs)) + margin + 1] = True
    return mask


ink = numpy.all(pixels < 40, axis=2)  # the outline is black; the darkest band is not
shaded = ~toontest.near(~toontest.not_background(pixels) | ink)
for name, actor in (("near", near), ("far", far)):
    bands = painter.GetBandCount(actor, renderer)
    found = toontest.levels(pixels, region(actor) & shaded)
    lines = int(numpy.count_nonzero(region(actor) & ink))
    width_px = outlines[name].GetLastWidth(renderer)
    print(f"{name}: distance {painter.GetDistance(actor, renderer):.3f}, bands {bands:g}, "
          f"levels {len(found)}, line width {width_px:.2f} px, {lines} outline pixels")
    check(len(found) == bands, f"the {name} sphere shows as many shade levels as its band count")
    check(lines > 0, f"the {name} sphere has outline pixels")
    outlines[name].lines = lines
check(painter.GetBandCount(near, renderer) == 6 and painter.GetBandCount(far, renderer) == 2,
      "K/d = 36/d: 6 bands near, 2 far")
check(outlines["near"].GetLastWidth(renderer) > 2.5 * outlines["far"].GetLastWidth(renderer),
      "the near line is much wider than the far one")
check(toontest.compare_with_baseline(window, baseline, temporary),
      "the picture matches the baseline " + baseline)

# Colour by a point array through a two-colour table: every band keeps one of its hues.
elevation = vtkElevationFilter()
elevation.SetInputConnection(near.GetMapper().GetInputConnection(0, 0))
elevation.SetLowPoint(-2.3, 0.0, 0.0)
elevation.SetHighPoint(-0.3, 0.0, 0.0)
table = vtkLookupTable()
table.SetNumberOfTableValues(2)
table.SetTableValue(0, 0.9, 0.1, 0.1, 1.0)
table.SetTableValue(1, 0.1, 0.2, 0.9, 1.0)
table.SetTableRange(0.0, 1.0)
table.Build()
mapper = near.GetMapper()
mapper.SetInputConnection(elevation.GetOutputPort())
mapper.SetLookupTable(table)
mapper.SetScalarRange(0.0, 1.0)
mapper.SetColorModeToMapScalars()
mapper.InterpolateScalarsBeforeMappingOn()
mapper.ScalarVisibilityOn()
pixels = toontest.capture(window)
ink = numpy.all(pixels < 40, axis=2)
found = toontest.levels(pixels, region(near) & ~toontest.near(~toontest.not_background(pixels) | ink))
reds = [c for c in found if c[0] > 2 * c[1] and c[0] > 2 * c[2]]
blues = [c for c in found if c[2] > 2 * c[0] and c[2] > 2 * c[1]]
print(f"coloured by elevation: {len(reds)} red levels, {len(blues)} blue levels, "
      f"{len(found) - len(reds) - len(blues)} others")
check(len(reds) >= 2 and len(blues) >= 2, "both hues show several bands")
check(len(reds) + len(blues) == len(found), "every level keeps one of the two hues")

check.exit()
