// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonSilhouettePass
 * @brief   The per-actor shader hook of vtkToonSilhouetteActor (private): moves its silhouette
 *          lines off the object, on screen, by half their width.
 *
 * Like vtkToonHullPass, a vtkToonPropShaderPass that sits on its actor's
 * vtkOpenGLRenderPass::RenderPasses() key. The actor draws two mappers; only the one named
 * by Mapper (its silhouette lines) gets the code. When that mapper builds shader source, the
 * pass inserts the shift after VTK's position code (keeping VTK's tags for later
 * replacements) and counts the build (GetShaderBuildCount()); before every draw it sets the
 * width and viewport uniforms from its public members.
 *
 * How far a line moves depends on who widens it, which the mapper decides when it builds
 * its shaders (vtkOpenGLPolyDataMapper::HaveWideLines()): OpenGL widens a line by the width
 * rounded to whole pixels, along the screen axis closer to square to the line, and VTK's
 * wide-line geometry shader by the width along the line's normal in normalized device
 * coordinates. The pass reads which from the geometry shader it is given and moves the
 * line so that its inner edge lies on the silhouette either way.
 */
#ifndef vtkToonSilhouettePass_h
#define vtkToonSilhouettePass_h

#include "vtkToonPropShaderPass.h"

class vtkToonSilhouettePass : public vtkToonPropShaderPass
{
public:
  static vtkToonSilhouettePass* New();
  vtkTypeMacro(vtkToonSilhouettePass, vtkToonPropShaderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The vertex attributes the shift reads: the segment's other end, the point beyond this
  /// end, the outward vector (see vtkToonSilhouetteLineSplitter for the arrays).
  static const char* GetOtherEndAttributeName();
  static const char* GetBeyondAttributeName();
  static const char* GetOutwardAttributeName();
  ///@}

  /// glsl/vtkToonSilhouetteDec.glsl (the attributes, uniforms and screen helpers of the shift)
  /// for a program with this geometry shader source, which tells who widens the lines.
  /// vtkToonGPUSilhouetteMapper inserts it too.
  static std::string MakeDeclarations(const std::string& geometryShader);

  bool PreReplaceShaderValues(std::string& vertexShader,
    std::string& geometryShader,
    std::string& fragmentShader,
    vtkAbstractMapper* mapper,
    vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program,
    vtkAbstractMapper* mapper,
    vtkProp* prop,
    vtkOpenGLVertexArrayObject* vao = nullptr) override;

  /// The mapper whose lines are moved; not owned (the actor owns both).
  vtkAbstractMapper* Mapper = nullptr;

  /// The values of the next draw's uniforms, set by the actor before each draw.
  float Width = 0.0f;
  float Viewport[2] = { 1.0f, 1.0f };

protected:
  vtkToonSilhouettePass() = default;
  ~vtkToonSilhouettePass() override = default;

private:
  vtkToonSilhouettePass(const vtkToonSilhouettePass&) = delete;
  void operator=(const vtkToonSilhouettePass&) = delete;
};

#endif
