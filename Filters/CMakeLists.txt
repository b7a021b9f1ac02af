set(classes
  vtkOFFReader
  vtkTeapotSource
  vtkToonRemoveDuplicateFaces
  vtkToonSurfaceFilter)

vtk_module_add_module(ToonVTK::FiltersToon
  CLASSES ${classes}
  PRIVATE_HEADERS vtkToonFaceHash.h)
