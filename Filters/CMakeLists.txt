set(classes
  )

vtk_module_add_module(ToonVTK::FiltersToon
  CLASSES ${classes})
