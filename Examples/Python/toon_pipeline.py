#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
"""The README's C++ pipeline in Python: a sphere, cel shaded with a silhouette outline.

Two spheres, one near and one far: the painter gives each its own band count from its
distance to the camera, and the outline gets thinner with distance.

    PYTHONPATH=build/lib/python3/dist-packages build/toon-run \\
        /usr/bin/python3 Examples/Python/toon_pipeline.py -o toon-python.png
"""
import argparse
import sys

from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkPolyDataMapper,
    vtkRenderWindow,
    vtkRenderer,
    vtkWindowToImageFilter,
)

from toonvtk import vtkDistanceBinnedToonPainter, vtkToonOutline, vtkToonRenderEnvironment


def make_sphere(x, z):
    sphere = vtkSphereSource()
    sphere.SetCenter(x, 0.0, z)
    sphere.SetThetaResolution(64)
    sphere.SetPhiResolution(64)
    mapper = vtkPolyDataMapper()  # any standard VTK OpenGL poly-data mapper
    mapper.SetInputConnection(sphere.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(0.95, 0.55, 0.2)
    return actor


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", default="toon-python.png", help="PNG to write")
    args = parser.parse_args(argv)

    near, far = make_sphere(-1.0, 0.0), make_sphere(2.5, -8.0)
    renderer = vtkRenderer()
    renderer.SetBackground(1.0, 1.0, 1.0)
    painter = vtkDistanceBinnedToonPainter()
    painter.GetBandMapping().SetK(30.0)  # bands = 30 / distance, clamped to [2, 8]
    outlines = []
    for actor in (near, far):
        renderer.AddActor(actor)
        painter.Attach(actor)
        outline = vtkToonOutline.AddOutline(renderer, actor, vtkToonOutline.Silhouette)
        outline.SetDistanceReference(painter.GetDistanceReference())  # one distance for both
        outlines.append(outline)

    camera = renderer.GetActiveCamera()
    camera.SetPosition(0.0, 0.0, 5.0)
    camera.SetFocalPoint(0.0, 0.0, 0.0)
    renderer.ResetCameraClippingRange()

    if not vtkToonRenderEnvironment.CanRender():
        print("toon_pipeline: cannot render here:", vtkToonRenderEnvironment.GetCannotRenderReason(),
              file=sys.stderr)
        return 1
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(480, 300)
    window.AddRenderer(renderer)
    window.Render()

    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    writer = vtkPNGWriter()
    writer.SetFileName(args.output)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()

    for name, actor, outline in (("near", near, outlines[0]), ("far", far, outlines[1])):
        print(f"{name}: distance {painter.GetDistance(actor):.3f}, "
              f"bands {painter.GetBandCount(actor):g}, "
              f"line width {outline.GetLastWidth(renderer):.2f} px")
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
