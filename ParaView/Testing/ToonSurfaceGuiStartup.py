# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
"""Startup script for the ParaView GUI test (paraview --script=THIS --exit).

The ToonVTK plugin is loaded by ParaView itself from PV_PLUGIN_PATH. Shows a sphere, switches
it to "Toon Surface" in the GUI's render view, and writes the view's picture and the band
count the representation reports to $TOONVTK_GUI_OUTPUT. Then the same sphere with Outline
Kind Screen in a Toon Render View made in the GUI (the screen outline on one process,
without compositing): its picture and whether the view's pass was on.
"""
import json
import os

from paraview.simple import *  # noqa: F401,F403

out = os.environ["TOONVTK_GUI_OUTPUT"]
sphere = Sphere(ThetaResolution=64, PhiResolution=64)
view = GetActiveViewOrCreate("RenderView")
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [1, 1, 1]
view.UseLight = 0
light = AddLight(view=view)
light.Coords = "Camera"
light.Position = [-1.0, 1.0, 0.4]
light.FocalPoint = [0.0, 0.0, 0.0]
rep = Show(sphere, view)
available = list(rep.GetProperty("Representation").Available)
rep.Representation = "Toon Surface"
rep.DiffuseColor = [0.95, 0.55, 0.22]
view.ResetCamera()
Render(view)
SaveScreenshot(os.path.join(out, "ToonSurfaceGui.png"), view, ImageResolution=[400, 300])
rep.SMProxy.UpdatePropertyInformation()
result = {
    "representations": available,
    "bands": rep.SMProxy.GetProperty("ToonBandCount").GetElement(0),
    "outlineWidth": rep.SMProxy.GetProperty("ToonOutlineWidth").GetElement(0),
}

toon_view = CreateView("ToonRenderView")
# A view the GUI shows: its widget's window is ready to render.
AssignViewToLayout(view=toon_view, layout=GetLayout(view))
toon_view.OrientationAxesVisibility = 0
toon_view.UseColorPaletteForBackground = 0
toon_view.Background = [1, 1, 1]
toon_rep = Show(sphere, toon_view)
toon_rep.Representation = "Toon Surface"
toon_rep.DiffuseColor = [0.95, 0.55, 0.22]
toon_rep.OutlineKind = "Screen"
toon_view.ResetCamera()
Render(toon_view)
SaveScreenshot(os.path.join(out, "ToonRenderViewGui.png"), toon_view, ImageResolution=[400, 300])
toon_view.SMProxy.UpdatePropertyInformation()
result["screenOutlineActive"] = toon_view.SMProxy.GetProperty(
    "ToonScreenOutlineActive").GetElement(0)
with open(os.path.join(out, "gui.json"), "w") as f:
    json.dump(result, f)
