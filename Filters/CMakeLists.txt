set(classes
  vtkOFFReader
  vtkTeapotSource
  vtkToonSurfaceFilter)

vtk_module_add_module(ToonVTK::FiltersToon
  CLASSES ${classes})
