// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonRenderEnvironment
 * @brief   Tells whether this process can open an OpenGL context, and why not.
 *
 * VTK built for OSMesa or EGL renders offscreen anywhere. VTK built for X (as
 * Debian's is) needs an X server even offscreen, and aborts the process when it
 * cannot connect to one. Tools and tests ask here first, so that they can print
 * one clear line (or report a test as skipped) instead.
 */
#ifndef vtkToonRenderEnvironment_h
#define vtkToonRenderEnvironment_h

#include "ToonVTKRenderingToonModule.h" // For export macro
#include "vtkObject.h"

#include <string> // For std::string

class TOONVTKRENDERINGTOON_EXPORT vtkToonRenderEnvironment : public vtkObject
{
public:
  static vtkToonRenderEnvironment* New();
  vtkTypeMacro(vtkToonRenderEnvironment, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * "OSMesa", "EGL" or "X": how this VTK opens OpenGL contexts.
   */
  static const char* GetOpenGLBackend();

  /**
   * True when a render window can be created: always for OSMesa and EGL, for X
   * when $DISPLAY names a server that accepts a connection. That connection is
   * kept open until the process ends, so that an X server which resets when its
   * last client leaves (Xvfb without -noreset) is still up when VTK connects.
   */
  static bool CanRender();

  /**
   * Empty when CanRender() is true, else one line saying why not.
   */
  static std::string GetCannotRenderReason();

protected:
  vtkToonRenderEnvironment() = default;
  ~vtkToonRenderEnvironment() override = default;

private:
  vtkToonRenderEnvironment(const vtkToonRenderEnvironment&) = delete;
  void operator=(const vtkToonRenderEnvironment&) = delete;
};

#endif
