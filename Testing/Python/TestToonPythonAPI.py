# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
"""The toonvtk package from Python, without rendering: every public class at the top level,
the enums and static helpers, the distance reference and mapping, the filters."""
import os
import sys
import tempfile

from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkCamera, vtkPolyDataMapper

import toonvtk
from toonvtk import (
    vtkDistanceBinnedToonPainter,
    vtkOFFReader,
    vtkTeapotSource,
    vtkToonDistanceMapping,
    vtkToonDistanceReference,
    vtkToonOutline,
    vtkToonOutlineActor,
    vtkToonScreenOutlinePass,
    vtkToonSurfaceFilter,
)

from toontest import Checks

check = Checks()

public = [
    "vtkDistanceBinnedToonPainter", "vtkToonDistanceMapping", "vtkToonDistanceReference",
    "vtkToonEdgeExtractor", "vtkToonHullActor", "vtkToonOutline", "vtkToonOutlineActor",
    "vtkToonPolyDataSilhouetteExtractor", "vtkToonRenderEnvironment", "vtkToonScreenOutlinePass",
    "vtkToonSilhouetteActor", "vtkToonStrokeFilter", "vtkOFFReader", "vtkTeapotSource",
    "vtkToonSurfaceFilter",
]
missing = [name for name in public if not hasattr(toonvtk, name)]
check(not missing, "every public class is at the package's top level (missing: %s)" % missing)
private = ["vtkToonHullPass", "vtkToonPainterPass", "vtkToonPropShaderPass",
           "vtkToonSilhouettePass"]
check(not any(hasattr(toonvtk, name) for name in private),
      "the private shader passes are not (the screen outline pass is public)")

# Enums and static helpers.
check(vtkToonOutline.NoOutline == 0 and vtkToonOutline.Silhouette == 1 and vtkToonOutline.Hull == 2
      and vtkToonOutline.Screen == 3,
      "the outline kinds are wrapped (NoOutline, Silhouette, Hull, Screen)")
check(vtkToonOutline.GetKindFromString("hull") == vtkToonOutline.Hull
      and vtkToonOutline.GetKindFromString("SILHOUETTE") == vtkToonOutline.Silhouette
      and vtkToonOutline.GetKindFromString("none") == vtkToonOutline.NoOutline
      and vtkToonOutline.GetKindFromString("Screen") == vtkToonOutline.Screen
      and vtkToonOutline.GetKindFromString("blob") == -1,
      "GetKindFromString names every kind, in any case, and -1 for others")
check(vtkToonOutline.GetKindAsString(vtkToonOutline.Hull) == "hull",
      "GetKindAsString gives the name back")
check(vtkDistanceBinnedToonPainter.MinimumBandCount == 1
      and vtkDistanceBinnedToonPainter.MaximumBandCount == 64
      and vtkDistanceBinnedToonPainter.MaximumSpecularBands == 16,
      "the painter's limits are readable")
screen = vtkToonScreenOutlinePass()
screen.GetWidthMapping().SetRange(2.0, 6.0)
screen.SetMaximumWidth(5.0)
check(screen.ComputeWidth(1.0) == 5.0 and screen.GetFeatureAngle() == 30.0,
      "the screen outline pass: width clamped to its maximum, feature angle 30 by default")
check(vtkToonOutlineActor.LowestWidth == 1 and vtkToonOutlineActor.HighestWidth == 64,
      "the outline's width limits are readable")

mapping = vtkToonDistanceMapping()
mapping.SetModeToLogarithmic()
check(mapping.GetMode() == vtkToonDistanceMapping.Logarithmic
      and mapping.GetModeAsString() == "Logarithmic", "mapping modes by setter and enum")
mapping.SetModeToInverseDistance()
mapping.SetK(20.0)
mapping.SetRange(2.0, 8.0)
check(mapping.Evaluate(4.0) == 5.0 and mapping.Quantize(7.0) == 3, "K/d: 20/4 = 5, 20/7 -> 3")

# The distance reference and the painter's band count on request.
sphere = vtkSphereSource()
mapper = vtkPolyDataMapper()
mapper.SetInputConnection(sphere.GetOutputPort())
actor = vtkActor()
actor.SetMapper(mapper)
actor.SetPosition(3.0, 0.0, 4.0)
camera = vtkCamera()
camera.SetPosition(0.0, 0.0, 0.0)
reference = vtkToonDistanceReference()
check(abs(reference.ComputeDistance(actor, camera) - 5.0) < 1e-9,
      "the reference measures 5 to a sphere at (3, 0, 4)")
reference.SetUnitToSceneSize()
reference.SetBounds(-1.0, 1.0, -1.0, 1.0, 9.0, 11.0)  # centre (0,0,10), diagonal 2*sqrt(3)
check(abs(reference.ComputeDistance(actor, camera) - 10.0 / (2.0 * 3 ** 0.5)) < 1e-9,
      "bounds set from Python: distance to their centre in units of their diagonal")

painter = vtkDistanceBinnedToonPainter()
check(painter.Attach(actor), "Attach works on a vtkActor with a vtkPolyDataMapper")
check(painter.IsAttached(actor) and painter.GetNumberOfAttachedActors() == 1, "it is attached")
check(painter.GetBandCount(actor) == -1, "an actor in no renderer has no band count yet (-1)")
check(painter.ComputeBandCount(4.0) == 5.0, "ComputeBandCount uses the band mapping")
painter.Detach(actor)
check(not painter.IsAttached(actor), "Detach")

# The filters: a surface filter on a source, the teapot, an OFF file.
surface = vtkToonSurfaceFilter()
surface.SetInputConnection(sphere.GetOutputPort())
surface.Update()
shading = surface.GetOutput(vtkToonSurfaceFilter.ShadingSurfacePort)
topology = surface.GetOutput(vtkToonSurfaceFilter.TopologySurfacePort)
check(shading.GetNumberOfPolys() == 96 and topology.GetNumberOfPoints() == 50,
      "the surface filter's two ports: 96 triangles, 50 merged points")
teapot = vtkTeapotSource()
teapot.Update()
check(teapot.GetOutput().GetNumberOfPolys() > 1000, "the teapot source makes a mesh")
with tempfile.TemporaryDirectory() as folder:
    path = os.path.join(folder, "tetra.off")
    with open(path, "w") as f:
        f.write("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
    reader = vtkOFFReader()
    reader.SetFileName(path)
    reader.Update()
    check(reader.GetOutput().GetNumberOfPolys() == 4, "the OFF reader reads a tetrahedron")

check.exit()
