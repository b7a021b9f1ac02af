# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch test of the Toon Surface representation.

pvbatch TestToonSurface.py PLUGIN BASELINE_DIR OUTPUT_DIR

Writes a sphere (with an Elevation point array) as .vtp and .vtu files, opens them with
ParaView's readers, shows them as "Toon Surface", and checks the pictures against the
baselines and by numbers: the shade levels counted in the picture equal the band count the
representation reports, the outline is there (or not, with Outline Kind None), colouring
by an array keeps the colour map's hues, and the band count does not change when the data
is scaled by 1000 or 1/1000 (distances in scene sizes). Also LOD and selection.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import toon_picture as tp  # noqa: E402

from paraview.simple import *  # noqa: E402,F401,F403
from vtkmodules.vtkFiltersCore import vtkElevationFilter  # noqa: E402
from vtkmodules.vtkFiltersSources import vtkSphereSource  # noqa: E402
from vtkmodules.vtkFiltersCore import vtkAppendFilter  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter, vtkXMLUnstructuredGridWriter  # noqa: E402

PLUGIN, BASELINES, OUTPUT = sys.argv[1:4]
SIZE = [400, 300]
WHITE = (255, 255, 255)
ORANGE = [0.95, 0.55, 0.22]


def write_data():
    sphere = vtkSphereSource()
    sphere.SetThetaResolution(64)
    sphere.SetPhiResolution(64)
    elevation = vtkElevationFilter()
    elevation.SetInputConnection(sphere.GetOutputPort())
    elevation.SetLowPoint(0, -0.5, 0)
    elevation.SetHighPoint(0, 0.5, 0)
    vtp = os.path.join(OUTPUT, "sphere.vtp")
    writer = vtkXMLPolyDataWriter()
    writer.SetInputConnection(elevation.GetOutputPort())
    writer.SetFileName(vtp)
    writer.Write()
    append = vtkAppendFilter()
    append.SetInputConnection(elevation.GetOutputPort())
    vtu = os.path.join(OUTPUT, "sphere.vtu")
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetInputConnection(append.GetOutputPort())
    writer.SetFileName(vtu)
    writer.Write()
    return vtp, vtu


def make_view():
    # The light from the upper left, beside the camera.
    return tp.make_view(SIZE, (-1.0, 1.0, 0.4))


def info(rep, name):
    rep.SMProxy.UpdatePropertyInformation()
    return rep.SMProxy.GetProperty(name).GetElement(0)


def screenshot(view, name):
    path = os.path.join(OUTPUT, name)
    SaveScreenshot(path, view, ImageResolution=SIZE)
    return path, tp.read_png(path)


def check_levels(name, pixels, bands):
    levels = tp.shade_levels(pixels, tp.object_mask(pixels, WHITE))
    tp.check(len(levels) == bands,
             "%s: %d shade levels counted in the picture, the representation reports %g bands"
             % (name, len(levels), bands))


def test_solid(vtp):
    """A .vtp read by ParaView's XML reader, one colour, default settings."""
    view = make_view()
    reader = XMLPolyDataReader(FileName=[vtp])
    rep = Show(reader, view)
    tp.check("Toon Surface" in rep.GetProperty("Representation").Available,
             "'Toon Surface' is in the representation list of a .vtp source")
    rep.Representation = "Toon Surface"
    ColorBy(rep, None)
    rep.DiffuseColor = ORANGE
    tp.check(rep.BandMapping == "K/d" and rep.BandK == 10.5 and rep.MinimumBands == 2
             and rep.MaximumBands == 8 and rep.OutlineKind == "Silhouette",
             "defaults: K/d, K 10.5, bands 2 to 8, silhouette outline")
    view.ResetCamera()
    Render(view)
    bands = info(rep, "ToonBandCount")
    scene = info(rep, "ToonSceneSize")
    width = info(rep, "ToonOutlineWidth")
    tp.check(abs(scene - 3 ** 0.5) < 0.01, "scene size %.4f is the bounds diagonal (1.732)" % scene)
    tp.check(bands == 5, "default mapping: %g bands for the sphere framed by Reset Camera" % bands)
    tp.check(1.0 <= width <= 4.0, "outline width %.2f px, within [1, 4]" % width)
    path, pixels = screenshot(view, "ToonSurfaceSolid.png")
    tp.compare_with_baseline(path, BASELINES, OUTPUT)
    check_levels("solid", pixels, bands)
    boundary, ringed = tp.silhouette_counts(pixels, WHITE)
    tp.check(ringed >= 0.98 * boundary,
             "silhouette outline: %d of the %d pixels along the sphere's edge are outline"
             % (ringed, boundary))

    # Fixed bands, no outline.
    rep.FixedBands = 3
    rep.OutlineKind = "None"
    Render(view)
    bands = info(rep, "ToonBandCount")
    tp.check(bands == 3, "Fixed Bands 3: the representation reports %g bands" % bands)
    tp.check(info(rep, "ToonOutlineWidth") == 0, "Outline Kind None: no outline width")
    path, pixels = screenshot(view, "ToonSurfaceFixed3.png")
    tp.compare_with_baseline(path, BASELINES, OUTPUT)
    check_levels("fixed 3", pixels, bands)
    tp.check(tp.outline_mask(pixels, (0, 0, 0), WHITE, 0.5).sum() == 0,
             "Outline Kind None: no black or grey pixel")

    # Linear mapping: nearer than Band Near gives Maximum Bands.
    rep.FixedBands = 0
    rep.BandMapping = "Linear"
    rep.BandNear = 3.0
    rep.BandFar = 6.0
    rep.MaximumBands = 6
    Render(view)
    bands = info(rep, "ToonBandCount")
    tp.check(bands == 6, "Linear, near 3 scene sizes: Maximum Bands (6), reported %g" % bands)
    _, pixels = screenshot(view, "ToonSurfaceLinear.png")
    check_levels("linear", pixels, bands)

    # LOD while interacting: the LOD geometry is banded as well.
    rep.BandMapping = "K/d"
    rep.MaximumBands = 8
    view.LODThreshold = 0.0
    view.SMProxy.InteractiveRender()
    bands = info(rep, "ToonBandCount")
    tp.check(bands == 5, "interactive (LOD) render: %g bands" % bands)
    Delete(rep)
    Delete(reader)
    Delete(view)


def test_colored(vtu):
    """A .vtu (UnstructuredGridRepresentation), coloured by a point array."""
    view = make_view()
    reader = XMLUnstructuredGridReader(FileName=[vtu])
    rep = Show(reader, view)
    tp.check("Toon Surface" in rep.GetProperty("Representation").Available,
             "'Toon Surface' is in the representation list of a .vtu source")
    ColorBy(rep, ("POINTS", "Elevation"))
    lut = GetColorTransferFunction("Elevation")
    lut.ApplyPreset("Cool to Warm", True)
    rep.SetScalarBarVisibility(view, False)
    view.ResetCamera()
    rep.Representation = "Surface"
    Render(view)
    _, plain = screenshot(view, "SurfaceElevation.png")
    rep.Representation = "Toon Surface"
    rep.OutlineKind = "Hull"
    rep.FixedBands = 4
    Render(view)
    path, pixels = screenshot(view, "ToonSurfaceElevation.png")
    tp.compare_with_baseline(path, BASELINES, OUTPUT)
    mask = tp.object_mask(pixels, WHITE) & tp.object_mask(plain, WHITE)
    both = mask & (pixels.max(axis=2) > 60) & (plain.max(axis=2) > 60)
    toon_h = tp.hues(pixels, both)
    plain_h = tp.hues(plain, both)
    n = min(len(toon_h), len(plain_h))
    # hues() drops the same greyish pixels in both only approximately: compare per pixel.
    import colorsys
    import numpy as np
    diffs = []
    for a, b in zip(pixels[both], plain[both]):
        ha, sa, va = colorsys.rgb_to_hsv(*(a / 255.0))
        hb, sb, vb = colorsys.rgb_to_hsv(*(b / 255.0))
        if sa > 0.25 and sb > 0.25 and va > 0.2:
            diffs.append(min(abs(ha - hb), 1 - abs(ha - hb)))
    diffs = np.array(diffs)
    tp.check(n > 1000 and len(diffs) > 1000, "%d coloured pixels compared" % len(diffs))
    tp.check(np.median(diffs) < 0.02 and np.mean(diffs < 0.05) > 0.9,
             "colour by Elevation keeps its hues: median hue difference to Surface %.4f, "
             "%.1f%% within 0.05" % (np.median(diffs), 100 * np.mean(diffs < 0.05)))
    blue = np.mean((toon_h > 0.55) & (toon_h < 0.72))
    red = np.mean((toon_h < 0.05) | (toon_h > 0.95))
    tp.check(blue > 0.1 and red > 0.1,
             "both ends of Cool to Warm are there: %.0f%% blue, %.0f%% red pixels"
             % (100 * blue, 100 * red))
    boundary, ringed = tp.silhouette_counts(pixels, WHITE)
    tp.check(ringed >= 0.98 * boundary,
             "hull outline: %d of the %d pixels along the sphere's edge are outline"
             % (ringed, boundary))
    Delete(rep)
    Delete(reader)
    Delete(view)


def test_scale_invariance():
    """Scene-size units: the same framing gives the same band count at any scale."""
    counts = []
    for scale in (1e-3, 1.0, 1e3):
        view = make_view()
        source = Sphere(Radius=0.5 * scale, ThetaResolution=32, PhiResolution=32)
        rep = Show(source, view)
        rep.Representation = "Toon Surface"
        view.ResetCamera()
        Render(view)
        counts.append((scale, info(rep, "ToonBandCount"), info(rep, "ToonSceneSize")))
        Delete(rep)
        Delete(source)
        Delete(view)
    tp.check(len({c[1] for c in counts}) == 1,
             "same band count at scales 1/1000, 1, 1000: %s"
             % ", ".join("%g: %g bands (scene %.4g)" % c for c in counts))
    # In world units, the tiny sphere gets the most bands and the huge one the fewest.
    view = make_view()
    source = Sphere(Radius=500.0)
    rep = Show(source, view)
    rep.Representation = "Toon Surface"
    rep.DistancesInWorldUnits = 1
    view.ResetCamera()
    Render(view)
    bands = info(rep, "ToonBandCount")
    tp.check(bands == 2, "world units: a sphere 1000 units wide gets Minimum Bands (%g)" % bands)


def test_selection(vtp):
    """Selection still works on a Toon Surface."""
    view = make_view()
    reader = XMLPolyDataReader(FileName=[vtp])
    rep = Show(reader, view)
    rep.Representation = "Toon Surface"
    view.ResetCamera()
    Render(view)
    SetActiveView(view)
    SetActiveSource(reader)
    SelectSurfaceCells(Rectangle=[150, 100, 250, 200], View=view)
    extract = ExtractSelection(Input=reader)
    extract.UpdatePipeline()
    cells = extract.GetDataInformation().GetNumberOfCells()
    tp.check(cells > 0, "surface cell selection on a Toon Surface picks %d cells" % cells)


def main():
    tp.check(os.path.exists(PLUGIN), "plugin %s exists" % PLUGIN)
    LoadPlugin(PLUGIN, remote=False, ns=globals())
    vtp, vtu = write_data()
    test_solid(vtp)
    test_colored(vtu)
    test_scale_invariance()
    test_selection(vtp)


tp.run(main)
