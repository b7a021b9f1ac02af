# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
vtk_module_add_module(ToonVTK::ParaViewToon
  CLASSES vtkToonRenderView vtkToonSurfaceRepresentation
  PRIVATE_HEADERS vtkToonPropertyChecks.h)

paraview_add_server_manager_xmls(
  XMLS ToonRenderView.xml ToonSurfaceRepresentation.xml)
