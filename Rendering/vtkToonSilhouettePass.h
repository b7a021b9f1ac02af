// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonSilhouettePass
 * @brief   The per-actor shader hook of vtkToonSilhouetteActor (private): draws its lines as
 *          screen-space quads of exactly their width, and moves its silhouette lines off the
 *          object by half that width.
 *
 * Like vtkToonHullPass, a vtkToonPropShaderPass that sits on its actor's
 * vtkOpenGLRenderPass::RenderPasses() key. It edits only the mappers in LineMappers (the CPU
 * kind's, vtkToonCPUSilhouetteStrategy), leaving any other mapper drawn through the actor (the
 * GPU kind's, another strategy's) as it is. The CPU kind draws two mappers per renderer, and
 * both get:
 * - a geometry shader of ToonVTK's own (glsl/vtkToonLineGS.glsl, in place of any VTK would
 *   use) that makes each segment a quad of exactly the width on screen, whatever its
 *   direction, with square caps of half the width at both ends for lines that are not
 *   silhouettes (their joins at corners stay closed);
 * - fragment code that scales the alpha by how much of each pixel the quad covers across
 *   the line (glsl/vtkToonLineCoverageImpl.glsl), so the long edges are smooth and a width
 *   of 2.4 pixels shows as 2.4.
 * The one named by Mapper (its silhouette lines) also gets the shift, after VTK's position
 * code in the vertex shader. VTK's tags are kept for later replacements. Each build of
 * either mapper's shader source is counted (GetShaderBuildCount()); before every draw the
 * pass sets the width and viewport uniforms from its public members, so a new width or a
 * camera move never rebuilds a shader. The property's own line width must stay 1, so that
 * the mapper adds no wide-line code of its own (the actor sees to it).
 */
#ifndef vtkToonSilhouettePass_h
#define vtkToonSilhouettePass_h

#include "vtkToonPropShaderPass.h"

#include <set> // For std::set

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

  /**
   * The outline lines' shaders, for any mapper that draws them: makes `geometryShader` the
   * lines' own (glsl/vtkToonLineGS.glsl: a quad of exactly the width uniform across, with
   * square caps of half the width when `caps` is true), adds partial-pixel coverage to
   * `fragmentShader` and, when `shiftDeclarations` is true, the silhouette shift's
   * declarations (glsl/vtkToonSilhouetteDec.glsl: attributes, width and viewport uniforms,
   * screen helpers) to `vertexShader`. VTK's tags stay, so its own replacements still find
   * them. Returns false, changing nothing, when a shader lacks a tag or already has the lines'
   * code. vtkToonGPUSilhouetteMapper uses it too, so both kinds draw lines alike.
   */
  static bool ReplaceLineShaders(std::string& vertexShader,
    std::string& geometryShader,
    std::string& fragmentShader,
    bool caps,
    bool shiftDeclarations);

  bool PreReplaceShaderValues(std::string& vertexShader,
    std::string& geometryShader,
    std::string& fragmentShader,
    vtkAbstractMapper* mapper,
    vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program,
    vtkAbstractMapper* mapper,
    vtkProp* prop,
    vtkOpenGLVertexArrayObject* vao = nullptr) override;

  /// The mapper whose lines are moved; not owned (the strategy owns it).
  vtkAbstractMapper* Mapper = nullptr;

  /// The mappers whose shaders the pass edits and whose uniforms it sets; not owned.
  std::set<vtkAbstractMapper*> LineMappers;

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
