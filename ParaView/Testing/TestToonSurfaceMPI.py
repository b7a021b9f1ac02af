# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
"""Toon Surface on several MPI ranks: the same picture as on one rank.

mpirun -np N pvbatch TestToonSurfaceMPI.py PLUGIN OUTPUT_DIR NAME [options]
pvpython TestToonSurfaceMPI.py PLUGIN OUTPUT_DIR NAME --server PORT [options]

Draws an open sphere (a sphere with its top cut off, so it has a real border) split over
the ranks by RedistributeDataSet, as "Toon Surface" with a silhouette outline, and writes
OUTPUT_DIR/NAME.png. With --server, connects to a pvserver on localhost:PORT (its ranks
render, remote rendering forced) and loads the plugin on both sides.

The piece boundaries are found by drawing the same data as "Surface" coloured by
vtkProcessId (one flat colour per rank): where neighbouring pixels differ in colour inside
the object, two pieces meet.

--baseline DIR     compare NAME.png with DIR/NAME.png (the committed 1-rank picture)
--reference PNG    compare with the 1-rank picture of this run: at most 0.5% of the pixels
                   may differ, and no outline pixel may appear along the piece boundaries
                   where the reference has none (at most 0.5% of the boundary pixels)
--no-global        ToonGlobalDistances off (each piece its own distances)
--no-ghosts        ToonGhostCellOutline off (each piece's outline on its own)
--expect-seams     a control: the comparison with --reference must fail (more than 0.5%
                   of the pixels differ), or
--expect-lines     must find outline pixels along the piece boundaries (more than 5% of
                   the boundary pixels)
--screen           Outline Kind Screen in a Toon Render View: the view's screen-space pass,
                   run by ParaView on the composited picture; with --reference, not one ink
                   pixel may lie along the piece boundaries where the 1-rank picture has
                   none (within a pixel)
--per-rank-screen  with --screen, ToonScreenOutlineAfterCompositing off (each rank inks its
                   own picture before compositing); a control: with --expect-lines, ink
                   must be found along the piece boundaries (more than 5% of them)
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import toon_picture as tp  # noqa: E402

import numpy as np  # noqa: E402

from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("plugin")
parser.add_argument("output")
parser.add_argument("name")
parser.add_argument("--server", type=int)
parser.add_argument("--baseline")
parser.add_argument("--reference")
parser.add_argument("--no-global", action="store_true")
parser.add_argument("--no-ghosts", action="store_true")
parser.add_argument("--expect-seams", action="store_true")
parser.add_argument("--expect-lines", action="store_true")
parser.add_argument("--screen", action="store_true")
parser.add_argument("--per-rank-screen", action="store_true")
args = parser.parse_args()

SIZE = [480, 400]
WHITE = (255, 255, 255)
ORANGE = [0.95, 0.55, 0.22]
# Boundary pixels closer than this to the background are left out: there the outline of
# the object's own silhouette is, in every picture.
SILHOUETTE_MARGIN = 6
# How far from a piece boundary (in pixels) a line drawn along it can lie.
BOUNDARY_WIDTH = 2
BOUNDARY_LINE_FRACTION = 0.005
CONTROL_LINE_FRACTION = 0.05


dilate = tp.dilate


def make_view():
    view = tp.make_view(SIZE, (-1.0, 1.0, 1.5),
                        "ToonRenderView" if args.screen else "RenderView")
    view.CameraPosition = [0.9, 1.1, 1.9]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraViewAngle = 30
    return view


def screenshot(view, name):
    path = os.path.join(args.output, name)
    SaveScreenshot(path, view, ImageResolution=SIZE)
    return path, tp.read_png(path)


def info(rep, name):
    rep.SMProxy.UpdatePropertyInformation()
    return rep.SMProxy.GetProperty(name).GetElement(0)


def write_data():
    """An open sphere: the top is cut off, and the cut circle is a real border of the data,
    which keeps its line."""
    from vtkmodules.vtkCommonDataModel import vtkPlane
    from vtkmodules.vtkFiltersCore import vtkClipPolyData
    from vtkmodules.vtkFiltersSources import vtkSphereSource
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    sphere = vtkSphereSource()
    sphere.SetRadius(0.5)
    sphere.SetThetaResolution(96)
    sphere.SetPhiResolution(96)
    plane = vtkPlane()
    plane.SetOrigin(0.0, 0.3, 0.0)
    plane.SetNormal(0.0, -1.0, 0.0)
    clip = vtkClipPolyData()
    clip.SetInputConnection(sphere.GetOutputPort())
    clip.SetClipFunction(plane)
    path = os.path.join(args.output, args.name + "-data.vtp")
    writer = vtkXMLPolyDataWriter()
    writer.SetInputConnection(clip.GetOutputPort())
    writer.SetFileName(path)
    writer.Write()
    return path


def main():
    if args.server is not None:
        Connect("localhost", args.server)
        LoadPlugin(args.plugin, remote=True, ns=globals())
        LoadPlugin(args.plugin, remote=False, ns=globals())
        # Render on the server's ranks, as for data too large to send to the client.
        GetSettingsProxy("RenderViewSettings").RemoteRenderThreshold = 0.0
    else:
        LoadPlugin(args.plugin, ns=globals())
    ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
    print("ranks: %d" % ranks, flush=True)

    # One file, read on rank 0 and split by RedistributeDataSet: every piece boundary is one
    # that the distribution made (a source that makes its own pieces leaves more cracks).
    reader = XMLPolyDataReader(FileName=[write_data()])
    split = RedistributeDataSet(Input=reader)
    split.UpdatePipeline()

    view = make_view()
    rep = Show(split, view)
    rep.SetRepresentationType("Toon Surface")
    rep.ColorArrayName = ["POINTS", ""]
    rep.DiffuseColor = ORANGE
    rep.AmbientColor = ORANGE
    rep.OutlineKind = "Screen" if args.screen else "Silhouette"
    if args.per_rank_screen:
        view.ToonScreenOutlineAfterCompositing = 0
    rep.ToonGlobalDistances = 0 if args.no_global else 1
    rep.ToonGhostCellOutline = 0 if args.no_ghosts else 1
    path, pixels = screenshot(view, args.name + ".png")
    bands = info(rep, "ToonBandCount")
    width = info(rep, "ToonOutlineWidth")
    scene = info(rep, "ToonSceneSize")
    print("%s: %d bands, outline %.2f px, scene size %.3f (rank 0)"
          % (args.name, bands, width, scene), flush=True)
    if args.screen:
        view.SMProxy.UpdatePropertyInformation()
        active = view.SMProxy.GetProperty("ToonScreenOutlineActive").GetElement(0)
        tp.check(active == 1, "%s: the Toon Render View inks the screen outline" % args.name)

    # The pieces, one flat colour each.
    Hide(split, view)
    ids = Show(split, view)
    ids.SetRepresentationType("Surface")
    if ranks > 1:
        ColorBy(ids, ("POINTS", "vtkProcessId"))
    else:
        ids.ColorArrayName = ["POINTS", ""]
    lut = GetColorTransferFunction("vtkProcessId")
    lut.InterpretValuesAsCategories = 1
    lut.Annotations = ["0", "0", "1", "1", "2", "2", "3", "3"]
    lut.IndexedColors = [1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 0]
    ids.MapScalars = 1
    ids.Ambient = 1.0
    ids.Diffuse = 0.0
    ids.Interpolation = "Flat"
    _, pieces = screenshot(view, args.name + "-pieces.png")

    background = tp.background_mask(pieces, WHITE)
    inside = ~dilate(background, SILHOUETTE_MARGIN)
    change = np.zeros(background.shape, dtype=bool)
    change[:, 1:] |= np.any(pieces[:, 1:] != pieces[:, :-1], axis=2)
    change[1:, :] |= np.any(pieces[1:, :] != pieces[:-1, :], axis=2)
    boundary = dilate(change & inside, BOUNDARY_WIDTH) & inside
    colours = len(np.unique(pieces[~background].reshape(-1, 3), axis=0))
    print("%s: %d piece colours, %d boundary pixels" % (args.name, colours, boundary.sum()),
          flush=True)
    if ranks > 1:
        tp.check(boundary.sum() > 100, "%s: the data is split, the piece boundaries cross "
                 "the picture (%d pixels)" % (args.name, boundary.sum()))

    if args.baseline:
        tp.compare_with_baseline(path, args.baseline, args.output)

    if args.reference:
        reference = tp.read_png(args.reference)
        tp.check(reference.shape == pixels.shape, "%s: size matches the reference" % args.name)
        differing = np.any(np.abs(pixels - reference) > tp.CHANNEL_TOLERANCE, axis=2)
        fraction = float(differing.mean())
        lines = tp.outline_mask(pixels, (0, 0, 0), WHITE) & ~dilate(
            tp.outline_mask(reference, (0, 0, 0), WHITE), 1)
        on_boundary = float((lines & boundary).sum()) / max(1, boundary.sum())
        result = {"ranks": ranks, "differing": fraction, "boundary_lines": on_boundary,
                  "bands": bands, "width": width, "scene_size": scene}
        with open(os.path.join(args.output, args.name + ".json"), "w") as f:
            json.dump(result, f)
        print("%s: %.3f%% of the pixels differ from the 1-rank picture; %.2f%% of the %d "
              "piece-boundary pixels are outline that the 1-rank picture lacks"
              % (args.name, 100 * fraction, 100 * on_boundary, boundary.sum()), flush=True)
        if args.screen:
            # Ink: black, or black blended by ParaView's FXAA with what is beside it.
            ink = tp.outline_mask(pixels, (0, 0, 0), WHITE, 0.25) & ~dilate(
                tp.outline_mask(reference, (0, 0, 0), WHITE, 0.25), 1)
            seam_ink = int((ink & boundary).sum())
            if args.expect_lines:
                tp.check(seam_ink > CONTROL_LINE_FRACTION * boundary.sum(),
                         "control %s: each rank inking its own picture puts ink along the "
                         "piece boundaries (%d of %d pixels)"
                         % (args.name, seam_ink, boundary.sum()))
                return
            tp.check(seam_ink == 0, "%s: no ink along the piece boundaries inside the object "
                     "(%d ink pixels there that the 1-rank picture lacks)" % (args.name, seam_ink))
        if args.expect_seams:
            tp.check(fraction > tp.DIFFERING_FRACTION,
                     "control %s: per-piece distances give a picture that differs (%.3f%% > "
                     "%.1f%%)" % (args.name, 100 * fraction, 100 * tp.DIFFERING_FRACTION))
        elif args.expect_lines:
            tp.check(on_boundary > CONTROL_LINE_FRACTION,
                     "control %s: without ghost cells, lines along the piece boundaries are "
                     "found (%.2f%% > %.0f%%)"
                     % (args.name, 100 * on_boundary, 100 * CONTROL_LINE_FRACTION))
        else:
            tp.check(fraction <= tp.DIFFERING_FRACTION,
                     "%s: at most %.1f%% of the pixels differ from the 1-rank picture (%.3f%%)"
                     % (args.name, 100 * tp.DIFFERING_FRACTION, 100 * fraction))
            tp.check(on_boundary <= BOUNDARY_LINE_FRACTION,
                     "%s: no line along the piece boundaries (%.2f%% of them, at most %.1f%%)"
                     % (args.name, 100 * on_boundary, 100 * BOUNDARY_LINE_FRACTION))


if args.server is None:
    tp.run(main)
else:
    # pvpython may stay in its teardown after a client-server session: end it here, with
    # the test's status.
    try:
        main()
        status = 0
    except Exception as error:  # noqa: BLE001
        print("FAILED: %s" % error, flush=True)
        status = 1
    Disconnect()
    sys.stdout.flush()
    os._exit(status)
