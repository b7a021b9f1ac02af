vtk_add_test_cxx(ToonVTKRenderingCxxTests tests
  TestToonDistanceMapping.cxx,NO_VALID,NO_DATA,NO_OUTPUT
  TestToonNearFar.cxx,NO_DATA
  )
vtk_test_cxx_executable(ToonVTKRenderingCxxTests tests RENDERING_FACTORY)
target_include_directories(ToonVTKRenderingCxxTests
  PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Support")
