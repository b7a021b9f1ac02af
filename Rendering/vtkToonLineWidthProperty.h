// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonLineWidthProperty
 * @brief   The property of vtkToonSilhouetteActor (private): a line width set per draw
 *          without a shader rebuild.
 *
 * vtkOpenGLPolyDataMapper reads the property's line width at every draw (glLineWidth, or
 * the lineWidthNVC uniform of its wide-line geometry shader), but it rebuilds its shaders
 * whenever the property's modification time passes their build time. A width that follows
 * the camera distance changes nearly every frame, so SetDrawLineWidth() changes the value
 * without Modified(). Only a change that needs a different shader (between a width of one
 * pixel or less, a width the hardware draws, and a wider one that VTK draws with its own
 * geometry shader) goes through SetLineWidth() and so rebuilds.
 */
#ifndef vtkToonLineWidthProperty_h
#define vtkToonLineWidthProperty_h

#include "vtkOpenGLProperty.h"

class vtkToonLineWidthProperty : public vtkOpenGLProperty
{
public:
  static vtkToonLineWidthProperty* New();
  vtkTypeMacro(vtkToonLineWidthProperty, vtkOpenGLProperty);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Sets the line width for the next draws. maximumHardwareWidth is the render window's
   * vtkOpenGLRenderWindow::GetMaximumHardwareLineWidth().
   */
  void SetDrawLineWidth(float width, float maximumHardwareWidth);

protected:
  vtkToonLineWidthProperty() = default;
  ~vtkToonLineWidthProperty() override = default;

private:
  vtkToonLineWidthProperty(const vtkToonLineWidthProperty&) = delete;
  void operator=(const vtkToonLineWidthProperty&) = delete;
};

#endif
