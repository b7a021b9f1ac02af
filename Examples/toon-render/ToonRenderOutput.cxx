// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ToonRenderOutput.h"

#include "ToonRenderCameraPath.h"
#include "ToonRenderError.h"
#include "ToonRenderFrameWriter.h"
#include "ToonRenderOptions.h"
#include "ToonRenderProgress.h"
#include "ToonRenderScene.h"
#include "vtkToonRenderOutputWindow.h"

#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkToonRenderEnvironment.h"

#include <vtksys/SystemTools.hxx>

#include <string>

namespace toonrender
{
namespace
{
std::string FolderOf(const std::string& path)
{
  const std::string folder = vtksys::SystemTools::GetFilenamePath(path);
  return folder.empty() ? "." : folder;
}

std::string Size(const Options& options)
{
  return std::to_string(options.Width) + "x" + std::to_string(options.Height);
}

/// Renders the window and throws when VTK reported an error on the way.
void Render(vtkRenderWindow* window, vtkToonRenderOutputWindow* messages)
{
  messages->Clear();
  window->Render();
  if (messages->HasErrors())
  {
    throw Error("rendering failed: " + messages->GetErrors().front());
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
  const FrameDone& frameDone)
{
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(options.Width, options.Height);
  window->AddRenderer(scene.GetRenderer());
  CameraPath path(options, scene.GetRenderer(), scene.GetDistanceUnit());
  FrameWriter writer(options, messages);
  const int frames = path.GetFrameCount();
  {
    Progress::Step step(progress,
      "rendering " + (frames > 1 ? std::to_string(frames) + " frames " : std::string()) +
        Size(options));
    for (int frame = 0; frame < frames; ++frame)
    {
      path.MoveTo(frame);
      Render(window, messages);
      writer.Write(window, frame);
      if (frameDone)
      {
        frameDone(writer.GetFrameFile(frame));
      }
      step.Count(frame + 1, frames);
    }
    writer.Finish();
  }
  window->RemoveRenderer(scene.GetRenderer());
}

//------------------------------------------------------------------------------
void RunInteractive(Scene& scene,
  const Options& options,
  vtkToonRenderOutputWindow* messages,
  Progress& progress,
  const FrameDone& frameDone)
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
  {
    Progress::Step step(progress, "rendering " + Size(options));
    Render(window, messages);
  }
  if (options.OutputGiven)
  {
    FrameWriter writer(options, messages);
    writer.Write(window, 0);
    writer.Finish();
  }
  if (frameDone)
  {
    frameDone(options.OutputGiven ? options.Output : "");
  }
  interactor->Start();
  window->RemoveRenderer(scene.GetRenderer());
}
}
