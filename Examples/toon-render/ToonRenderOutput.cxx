// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ToonRenderOutput.h"

#include "ToonRenderCrashGuard.h"
#include "ToonRenderError.h"
#include "ToonRenderOptions.h"
#include "ToonRenderProgress.h"
#include "ToonRenderScene.h"
#include "vtkToonRenderOutputWindow.h"

#include "vtkImageData.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkToonRenderEnvironment.h"
#include "vtkWindowToImageFilter.h"

#include <vtksys/SystemTools.hxx>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <unistd.h>

namespace toonrender
{
namespace
{
std::string FolderOf(const std::string& path)
{
  const std::string folder = vtksys::SystemTools::GetFilenamePath(path);
  return folder.empty() ? "." : folder;
}

/// Renders the window and throws when VTK reported an error on the way.
void Render(vtkRenderWindow* window,
  const Options& options,
  vtkToonRenderOutputWindow* messages,
  Progress& progress)
{
  messages->Clear();
  {
    Progress::Step step(progress,
      "rendering " + std::to_string(options.Width) + "x" + std::to_string(options.Height));
    window->Render();
  }
  if (messages->HasErrors())
  {
    throw Error("rendering failed: " + messages->GetErrors().front());
  }
}

/// Writes the window's picture to options.Output through a temporary file.
void WritePicture(vtkRenderWindow* window,
  const Options& options,
  vtkToonRenderOutputWindow* messages)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  int dims[3];
  grab->GetOutput()->GetDimensions(dims);
  if (messages->HasErrors() || dims[0] != options.Width || dims[1] != options.Height)
  {
    throw Error("rendering failed: " +
      (messages->HasErrors() ? messages->GetErrors().front()
                             : "the picture read back is " + std::to_string(dims[0]) + "x" +
            std::to_string(dims[1]) + ", not the requested size"));
  }

  const std::string& output = options.Output;
  const std::string temporary = FolderOf(output) + "/." +
    vtksys::SystemTools::GetFilenameName(output) + "." + std::to_string(getpid()) + ".tmp";
  crashguard::SetTemporaryFile(temporary);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(temporary.c_str());
  writer->Write();
  if (messages->HasErrors() || writer->GetErrorCode() != 0)
  {
    std::remove(temporary.c_str());
    crashguard::SetTemporaryFile("");
    throw Error("cannot write " + Quote(output) + ": " +
      (messages->HasErrors() ? messages->GetErrors().front()
                             : std::string("the PNG writer failed")));
  }
  const bool renamed = std::rename(temporary.c_str(), output.c_str()) == 0;
  const std::string why = renamed ? "" : std::strerror(errno);
  if (!renamed)
  {
    std::remove(temporary.c_str());
  }
  crashguard::SetTemporaryFile("");
  if (!renamed)
  {
    throw Error("cannot write " + Quote(output) + ": " + why);
  }
}
}

//------------------------------------------------------------------------------
void CheckOutputPath(const std::string& path)
{
  const std::string folder = FolderOf(path);
  if (vtksys::SystemTools::FileIsDirectory(path))
  {
    throw Error("cannot write " + Quote(path) + ": it is a folder");
  }
  if (!vtksys::SystemTools::FileIsDirectory(folder))
  {
    throw Error("cannot write " + Quote(path) + ": no folder " + Quote(folder));
  }
  if (!vtksys::SystemTools::TestFileAccess(folder, vtksys::TEST_FILE_WRITE))
  {
    throw Error(
      "cannot write " + Quote(path) + ": the folder " + Quote(folder) + " is not writable");
  }
}

//------------------------------------------------------------------------------
void CheckCanRender(const Options& options)
{
  const std::string backend = vtkToonRenderEnvironment::GetOpenGLBackend();
  if (options.Interactive && backend != "X")
  {
    throw Error("--interactive needs a window on a display, and this VTK renders offscreen "
                "only (" +
      backend + ")");
  }
  // The probe keeps its X connection open, so the window below can connect too.
  const std::string why = vtkToonRenderEnvironment::GetCannotRenderReason();
  if (!why.empty())
  {
    throw Error(
      (options.Interactive ? "--interactive needs a display: " : "cannot render: ") + why);
  }
}

//------------------------------------------------------------------------------
void RenderToFile(Scene& scene,
  const Options& options,
  vtkToonRenderOutputWindow* messages,
  Progress& progress,
  const std::function<void()>& ready)
{
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(options.Width, options.Height);
  window->AddRenderer(scene.GetRenderer());
  Render(window, options, messages, progress);
  WritePicture(window, options, messages);
  if (ready)
  {
    ready();
  }
  window->RemoveRenderer(scene.GetRenderer());
}

//------------------------------------------------------------------------------
void RunInteractive(Scene& scene,
  const Options& options,
  vtkToonRenderOutputWindow* messages,
  Progress& progress,
  const std::function<void()>& ready)
{
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetSize(options.Width, options.Height);
  window->SetWindowName("toon-render");
  window->AddRenderer(scene.GetRenderer());
  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor->SetInteractorStyle(style);
  interactor->SetRenderWindow(window);
  interactor->Initialize();
  Render(window, options, messages, progress);
  if (options.OutputGiven)
  {
    WritePicture(window, options, messages);
  }
  if (ready)
  {
    ready();
  }
  interactor->Start();
  window->RemoveRenderer(scene.GetRenderer());
}
}
