# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
"""ToonVTK: cel shading (toon shading) for VTK pipelines.

Every public class of the library at the package's top level::

    from toonvtk import vtkDistanceBinnedToonPainter, vtkToonOutline, vtkToonSurfaceFilter

The classes are VTK objects, used with VTK's own Python modules (``vtkmodules``).
"""

# The OpenGL implementations of VTK's rendering classes (object factory overrides), which
# the painter and the outlines need, as any VTK script that renders does.
from vtkmodules import vtkRenderingOpenGL2 as _vtkRenderingOpenGL2  # noqa: F401

from .ToonVTKFiltersToon import *  # noqa: F401,F403
from .ToonVTKRenderingToon import *  # noqa: F401,F403
