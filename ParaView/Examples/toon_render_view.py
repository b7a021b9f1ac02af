# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
"""The Toon Render View's screen outline, from pvbatch (the README's picture).

pvbatch toon_render_view.py PLUGIN OUTPUT.png

Three isosurfaces of ParaView's Wavelet source, cut in half by a clip, coloured by RTData
and shown as Toon Surface with Outline Kind Screen, above a plain Surface slice: the view
inks the contours, the places where one surface passes in front of another, and the
creases, of every representation in it, each line as wide as its camera distance says.
"""
import sys

from paraview.simple import *  # noqa: F401,F403

plugin, output = sys.argv[1:3]
LoadPlugin(plugin, remote=False, ns=globals())

view = CreateView("ToonRenderView")
view.ViewSize = [800, 500]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [1, 1, 1]
view.ScreenOutlineMaximumWidth = 5

wavelet = Wavelet()
contour = Contour(Input=wavelet, ContourBy=["POINTS", "RTData"],
                  Isosurfaces=[130.0, 190.0, 250.0])
contour.ComputeScalars = 1
surfaces = Show(contour, view)
surfaces.Representation = "Toon Surface"
surfaces.OutlineKind = "Screen"
ColorBy(surfaces, ("POINTS", "RTData"))
surfaces.LookupTable.ApplyPreset("Cool to Warm", True)
surfaces.SetScalarBarVisibility(view, False)

clip = Clip(Input=contour, ClipType="Plane")
clip.ClipType.Normal = [0.0, 0.0, 1.0]
Hide(contour, view)
surfaces = Show(clip, view)
surfaces.Representation = "Toon Surface"
surfaces.OutlineKind = "Screen"
ColorBy(surfaces, ("POINTS", "RTData"))
surfaces.SetScalarBarVisibility(view, False)

slice_ = Slice(Input=wavelet, SliceType="Plane")
slice_.SliceType.Normal = [0.0, 0.0, 1.0]
slice_.SliceType.Origin = [0.0, 0.0, -6.0]
plane = Show(slice_, view)
plane.Representation = "Surface"
ColorBy(plane, None)
plane.DiffuseColor = [0.85, 0.85, 0.8]

view.CameraPosition = [38.0, -30.0, 42.0]
view.CameraFocalPoint = [0.0, 0.0, -2.0]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.CameraViewAngle = 30
Render(view)
SaveScreenshot(output, view, ImageResolution=[800, 500])
view.SMProxy.UpdatePropertyInformation()
print("%s: screen outline %s" % (output, "on" if view.SMProxy.GetProperty(
    "ToonScreenOutlineActive").GetElement(0) else "off"))
