# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkOFFReader
  vtkTeapotSource
  vtkToonRemoveDuplicateFaces
  vtkToonSurfaceFilter)

vtk_module_add_module(ToonVTK::FiltersToon
  CLASSES ${classes}
  PRIVATE_HEADERS vtkToonFaceHash.h)
