// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonPropShaderPass
 * @brief   Base of the per-prop shader hooks of ToonVTK's painter and outline actors (private).
 *
 * A vtkOpenGLRenderPass that is never a renderer's pass: InstallOn() puts it on a prop's
 * vtkOpenGLRenderPass::RenderPasses() key, where every vtkOpenGLPolyDataMapper that draws
 * the prop asks it to edit the shader source it builds (Pre/PostReplaceShaderValues) and to
 * set uniforms before each draw (SetShaderParameters); RemoveFrom() takes it off again.
 * Subclasses make those edits and set those uniforms, and call CountShaderBuild() for each
 * build they count (GetShaderBuildCount()). Its shader-stage time never changes, so it
 * never makes a mapper rebuild a shader (vtkToonPainterPass's changes when the form of its
 * code must).
 *
 * Subclasses: vtkToonPainterPass (vtkDistanceBinnedToonPainter), vtkToonHullPass
 * (vtkToonHullActor) and vtkToonSilhouettePass (vtkToonSilhouetteActor).
 */
#ifndef vtkToonPropShaderPass_h
#define vtkToonPropShaderPass_h

#include "vtkOpenGLRenderPass.h"

class vtkProp;

class vtkToonPropShaderPass : public vtkOpenGLRenderPass
{
public:
  vtkAbstractTypeMacro(vtkToonPropShaderPass, vtkOpenGLRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Not used as a renderer's pass; does nothing.
  void Render(const vtkRenderState* s) override;

  ///@{
  /**
   * Puts this pass on the prop's vtkOpenGLRenderPass::RenderPasses() key, after the passes
   * already there (once: nothing happens when it is there already), first giving the prop a
   * vtkInformation when it has none; and takes it off
   * again, removing the key when no pass is left on it. nullptr does nothing.
   * The keys hold one reference to the pass (it goes on with Set(), not VTK 9.1's
   * Append(), which takes two that a deleted vtkInformation gives back only half of), so
   * keys that are deleted or replaced release it. RemoveFrom() puts the other passes back
   * with one reference each: a VTK pass that Append()ed itself and is taken off later with
   * Remove() while this pass was removed in between would lose one reference too many, so
   * do not detach while another pass is rendering.
   */
  void InstallOn(vtkProp* prop);
  void RemoveFrom(vtkProp* prop);
  ///@}

  /// How many builds of shader source the subclass counted; 0 at first.
  int GetShaderBuildCount() const { return this->ShaderBuildCount; }

protected:
  vtkToonPropShaderPass() = default;
  ~vtkToonPropShaderPass() override = default;

  /// Adds one to GetShaderBuildCount(); subclasses call it for each build they count.
  void CountShaderBuild() { ++this->ShaderBuildCount; }

private:
  vtkToonPropShaderPass(const vtkToonPropShaderPass&) = delete;
  void operator=(const vtkToonPropShaderPass&) = delete;

  int ShaderBuildCount = 0;
};

#endif
