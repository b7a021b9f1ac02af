# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkOFFReader
  vtkTeapotSource
  vtkToonEdgeSegmentFilter
  vtkToonRemoveDuplicateFaces
  vtkToonSurfaceFilter
  vtkToonTopologySurfaceFilter)

set(private_classes
  vtkToonImageSurface
  vtkToonSurfaceKernels)

vtk_module_add_module(ToonVTK::FiltersToon
  CLASSES ${classes}
  PRIVATE_CLASSES ${private_classes}
  PRIVATE_HEADERS vtkToonFaceHash.h vtkToonLargeBuffer.h vtkToonPointCoordinates.h)
