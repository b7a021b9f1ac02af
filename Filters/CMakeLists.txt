set(classes
  vtkOFFReader
  vtkToonSurfaceFilter)

vtk_module_add_module(ToonVTK::FiltersToon
  CLASSES ${classes})
