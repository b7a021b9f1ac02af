// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonRenderEnvironment.h"

#include "vtkObjectFactory.h"
#include "vtkRenderingOpenGLConfigure.h"

#include <cstdlib>
#if !defined(VTK_OPENGL_HAS_OSMESA) && !defined(VTK_OPENGL_HAS_EGL) && !defined(_WIN32) &&         \
  !defined(__APPLE__)
#define TOONVTK_USES_X 1
#include <dlfcn.h>
#endif

vtkStandardNewMacro(vtkToonRenderEnvironment);

//------------------------------------------------------------------------------
const char* vtkToonRenderEnvironment::GetOpenGLBackend()
{
#if defined(VTK_OPENGL_HAS_OSMESA)
  return "OSMesa";
#elif defined(VTK_OPENGL_HAS_EGL)
  return "EGL";
#elif defined(_WIN32)
  return "WGL";
#elif defined(__APPLE__)
  return "Cocoa";
#else
  return "X";
#endif
}

//------------------------------------------------------------------------------
std::string vtkToonRenderEnvironment::GetCannotRenderReason()
{
#ifdef TOONVTK_USES_X
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    return "no X display: this VTK renders through X, and DISPLAY is not set "
           "(run under xvfb-run -a, or use a VTK built with OSMesa or EGL)";
  }
  // Ask libX11, which VTK's X render window links anyway, without linking it
  // here. A connection that opens is kept until the process ends: an X server
  // started without -noreset (xvfb-run's Xvfb) resets when its last client
  // disconnects and refuses connections meanwhile, so closing the probe's
  // connection would make the render window that follows fail, and VTK aborts.
  static void* heldConnection = nullptr;
  if (heldConnection)
  {
    return std::string();
  }
  void* x11 = dlopen("libX11.so.6", RTLD_LAZY | RTLD_LOCAL);
  if (!x11)
  {
    return "libX11.so.6 cannot be loaded, so no X display can be opened";
  }
  using OpenDisplay = void* (*)(const char*);
  auto openDisplay = reinterpret_cast<OpenDisplay>(dlsym(x11, "XOpenDisplay"));
  if (!openDisplay)
  {
    dlclose(x11);
    return "libX11.so.6 lacks XOpenDisplay";
  }
  heldConnection = openDisplay(nullptr);
  if (!heldConnection)
  {
    dlclose(x11);
    return std::string("cannot connect to the X display \"") + display + "\"";
  }
  return std::string(); // libX11 stays loaded while the connection is held
#else
  return std::string();
#endif
}

//------------------------------------------------------------------------------
bool vtkToonRenderEnvironment::CanRender()
{
  return GetCannotRenderReason().empty();
}

//------------------------------------------------------------------------------
void vtkToonRenderEnvironment::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OpenGLBackend: " << GetOpenGLBackend() << "\n";
}
