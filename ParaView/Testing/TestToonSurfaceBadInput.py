# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch test: what Toon Surface does with bad input.

pvbatch TestToonSurfaceBadInput.py PLUGIN OUTPUT_DIR

Unknown property values, Outline Kind Screen in an ordinary render view (the screen
outline is the Toon Render View's), a points-only data set and an empty data set each give
one clear message in ParaView's output (VTK's output window, collected here), nothing crashes, and
the view still renders: a sphere shown next to them keeps its bands and outline.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import toon_picture as tp  # noqa: E402

import numpy as np  # noqa: E402

from paraview.simple import *  # noqa: E402,F401,F403
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkPoints, vtkStringOutputWindow  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter  # noqa: E402

PLUGIN, OUTPUT = sys.argv[1:3]
WHITE = (255, 255, 255)

# pvbatch sends VTK's messages and Python's output to VTK's output window: a string window
# collects them, and new_messages() passes them on to the original one.
original_window = vtkOutputWindow.GetInstance()
original_window.Register(None)
messages = vtkStringOutputWindow()
vtkOutputWindow.SetInstance(messages)


seen = 0


def new_messages():
    global seen
    text = messages.GetOutput()
    text, seen = text[seen:], len(text)
    if text:
        original_window.DisplayText(text)
    return text


def write(name, polydata):
    path = os.path.join(OUTPUT, name)
    writer = vtkXMLPolyDataWriter()
    writer.SetInputData(polydata)
    writer.SetFileName(path)
    writer.Write()
    return path


def points_only(n=100):
    points = vtkPoints()
    verts = vtkCellArray()
    for i in range(n):
        points.InsertNextPoint(i % 10 * 0.1, i // 10 * 0.1, 0.0)
        verts.InsertNextCell(1)
        verts.InsertCellPoint(i)
    data = vtkPolyData()
    data.SetPoints(points)
    data.SetVerts(verts)
    return data


def info(rep, name):
    rep.SMProxy.UpdatePropertyInformation()
    return rep.SMProxy.GetProperty(name).GetElement(0)


def main():
    LoadPlugin(PLUGIN, remote=False, ns=globals())
    view = CreateRenderView()
    view.ViewSize = [400, 300]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]

    sphere = Sphere(ThetaResolution=32, PhiResolution=32)
    rep = Show(sphere, view)
    rep.Representation = "Toon Surface"
    view.ResetCamera()
    Render(view)
    new_messages()

    # Unknown values. An enumeration's unknown name is refused by ParaView's Python.
    try:
        rep.BandMapping = "Spiral"
        refused = False
    except ValueError as error:
        refused = True
        print("ParaView says: %s" % error)
    tp.check(refused and rep.BandMapping == "K/d",
             "BandMapping = 'Spiral' is refused and the mapping stays K/d")
    # An unknown number set on the property itself reaches the representation, which refuses it.
    rep.GetProperty("BandMapping").SetData(7)
    rep.GetProperty("OutlineKind").SetData(9)
    rep.BandK = -1.0
    rep.MinimumBands = 100
    rep.UpdateVTKObjects()
    Render(view)
    text = new_messages()
    tp.check("unknown band mapping 7; use 0 (K/d), 1 (linear) or 2 (log)" in text,
             "band mapping 7: the message names the valid values")
    tp.check("unknown outline kind 9; use 0 (none), 1 (silhouette), 2 (hull) or 3 (screen)" in text,
             "outline kind 9: the message names the valid values")
    tp.check("Band K must be a positive number, not -1" in text, "Band K -1 is refused by name")
    tp.check("Minimum Bands 100 is outside [1, 64]; using 64" in text,
             "Minimum Bands 100 is clamped, with a message")
    # Screen, chosen from the menu in an ordinary render view: the pass is the Toon Render
    # View's, so no outline is drawn, with one warning naming that view, and nothing else
    # breaks.
    rep.OutlineKind = "None"
    Render(view)
    path = os.path.join(OUTPUT, "ToonSurfaceNoOutline.png")
    SaveScreenshot(path, view, ImageResolution=[400, 300])
    no_outline = tp.read_png(path)
    new_messages()
    rep.OutlineKind = "Screen"
    Render(view)
    Render(view)
    text = new_messages()
    warnings = [line for line in text.splitlines() if "Outline Kind Screen" in line]
    tp.check(len(warnings) == 1 and "Toon Render View" in warnings[0],
             "Screen in an ordinary render view: one warning naming the Toon Render View (%d)"
             % len(warnings))
    tp.check(info(rep, "ToonOutlineWidth") == 0, "Screen in an ordinary render view: no outline")
    path = os.path.join(OUTPUT, "ToonSurfaceScreenInRenderView.png")
    SaveScreenshot(path, view, ImageResolution=[400, 300])
    pixels = tp.read_png(path)
    changed = int(np.any(pixels != no_outline, axis=2).sum())
    tp.check(changed == 0, "Screen in an ordinary render view: the picture is Outline Kind "
             "None's (%d pixels differ)" % changed)
    tp.check(info(rep, "ToonBandCount") >= 2, "Screen in an ordinary render view: still banded")
    rep.OutlineKind = "Silhouette"

    # The Toon Render View's own settings, set out of range from Python.
    toon_view = CreateView("ToonRenderView")
    toon_view.ViewSize = [200, 150]
    toon_view.ScreenOutlineWidthK = -1.0
    toon_view.ScreenOutlineMaximumWidth = 100.0
    toon_view.GetProperty("ScreenOutlineWidthMapping").SetData(5)
    toon_view.UpdateVTKObjects()
    Show(sphere, toon_view)
    Render(toon_view)
    text = new_messages()
    tp.check("Toon Render View: Screen Outline Width K must be a positive number, not -1" in text,
             "Toon Render View: Width K -1 is refused by name")
    tp.check("Toon Render View: Screen Outline Maximum Width 100 is outside [1, 64]; using 64"
             in text, "Toon Render View: Maximum Width 100 is clamped, with a message")
    tp.check("unknown screen outline width mapping 5; use 0 (K/d), 1 (linear) or 2 (log)" in text,
             "Toon Render View: width mapping 5: the message names the valid values")
    Delete(toon_view)
    SetActiveView(view)
    rep.MinimumBands = 2
    rep.BandK = 10.5
    Render(view)
    bands = info(rep, "ToonBandCount")
    tp.check(bands == 5, "after the bad values the sphere still gets its 5 bands (%g)" % bands)
    new_messages()

    # A data set with points only.
    points = XMLPolyDataReader(FileName=[write("points.vtp", points_only())])
    prep = Show(points, view)
    prep.Representation = "Toon Surface"
    prep.PointSize = 3
    Render(view)
    text = new_messages()
    tp.check("Toon Surface: the data has no polygons (100 points, 100 vertex or line cells)" in text,
             "points only: the message says there are no polygons")

    # An empty data set: a threshold that keeps nothing, as happens in real pipelines.
    elevation = Elevation(Input=sphere)
    empty = Threshold(Input=elevation, Scalars=["POINTS", "Elevation"])
    empty.LowerThreshold = 5.0
    empty.UpperThreshold = 6.0
    erep = Show(empty, view)
    erep.Representation = "Toon Surface"
    Render(view)
    text = new_messages()
    tp.check("Toon Surface: the data set is empty (no points)" in text,
             "empty: the message says the data set is empty")

    # The view still renders: the sphere with bands and outline, the points beside it.
    view.ResetCamera()
    Render(view)
    path = os.path.join(OUTPUT, "ToonSurfaceBadInput.png")
    SaveScreenshot(path, view, ImageResolution=[400, 300])
    pixels = tp.read_png(path)
    drawn = (~tp.background_mask(pixels, WHITE)).mean()
    tp.check(drawn > 0.05, "the view still renders: %.1f%% of the picture is drawn" % (100 * drawn))
    bands = info(rep, "ToonBandCount")
    tp.check(bands >= 2, "the sphere is still banded (%g bands)" % bands)
    text = new_messages()
    tp.check("ERROR:" not in text and "Error:" not in text, "no error message on the way")


try:
    tp.run(main)
finally:
    new_messages()
    vtkOutputWindow.SetInstance(original_window)
