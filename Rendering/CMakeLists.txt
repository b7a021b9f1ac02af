# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkDistanceBinnedToonPainter
  vtkToonCPUSilhouetteExtractor
  vtkToonCPUSilhouetteStrategy
  vtkToonDistanceMapping
  vtkToonDistanceReference
  vtkToonEdgeExtractor
  vtkToonGPUSilhouetteMapper
  vtkToonGPUSilhouetteStrategy
  vtkToonHullActor
  vtkToonOutline
  vtkToonOutlineActor
  vtkToonPolyDataSilhouetteExtractor
  vtkToonRenderEnvironment
  vtkToonScreenOutlinePass
  vtkToonSilhouetteActor
  vtkToonSilhouetteStrategy
  vtkToonStrokeFilter)

set(private_classes
  vtkToonHullPass
  vtkToonPainterPass
  vtkToonPropShaderPass
  vtkToonSilhouetteLineSplitter
  vtkToonSilhouettePass)

# GLSL snippets live in glsl/ and become C strings at build time.
set(shader_files
  glsl/vtkToonBandsDec.glsl
  glsl/vtkToonBandsImpl.glsl
  glsl/vtkToonGPUSilhouetteDec.glsl
  glsl/vtkToonGPUSilhouetteImpl.glsl
  glsl/vtkToonHullDec.glsl
  glsl/vtkToonHullImpl.glsl
  glsl/vtkToonLineCoverageDec.glsl
  glsl/vtkToonLineCoverageImpl.glsl
  glsl/vtkToonLineGS.glsl
  glsl/vtkToonMappingDec.glsl
  glsl/vtkToonScreenCommon.glsl
  glsl/vtkToonScreenEdgesFS.glsl
  glsl/vtkToonScreenInkFS.glsl
  glsl/vtkToonScreenNormalsFS.glsl
  glsl/vtkToonScreenSpreadFS.glsl
  glsl/vtkToonSilhouetteDec.glsl
  glsl/vtkToonSilhouetteImpl.glsl)

set(shader_sources)
set(shader_headers)
foreach (shader_file IN LISTS shader_files)
  vtk_encode_string(
    INPUT         "${shader_file}"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
  list(APPEND shader_headers "${header}")
endforeach ()

vtk_module_add_module(ToonVTK::RenderingToon
  CLASSES         ${classes}
  PRIVATE_CLASSES ${private_classes}
  SOURCES         ${shader_sources}
  PRIVATE_HEADERS ${shader_headers})
