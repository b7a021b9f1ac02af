// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// toon-render: any dataset file to a cel-shaded picture.
//
// The steps, each in its own files: the command line (ToonRenderOptions, on CLI11, with the
// checks of its values in ToonRenderOptionValues), reading the files and making their
// surfaces (ToonRenderLoader, with ToonRenderFileChecks for files VTK's readers do not
// survive), the actors, bands and outlines (ToonRenderScene), the camera and the places of
// the actors (ToonRenderLayout), the camera of each frame (ToonRenderCameraPath), the
// pictures or the window (ToonRenderOutput), the files written (ToonRenderFrameWriter), and
// the --report json output (ToonRenderReport). VTK's messages are collected by vtkToonRenderOutputWindow, progress is
// ToonRenderProgress's. Every problem ends here as one line on stderr
// (ToonRenderCrashGuard for the ones that would end the process).
#include "ToonRenderCrashGuard.h"
#include "ToonRenderError.h"
#include "ToonRenderFrameWriter.h"
#include "ToonRenderLoader.h"
#include "ToonRenderOptions.h"
#include "ToonRenderOutput.h"
#include "ToonRenderProgress.h"
#include "ToonRenderReport.h"
#include "ToonRenderScene.h"
#include "vtkToonRenderOutputWindow.h"

#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

namespace
{
int Fail(std::string what, int exitCode)
{
  for (char& c : what)
  {
    c = (c == '\n' || c == '\r') ? ' ' : c;
  }
  std::cerr << "toon-render: error: " << what << std::endl;
  return exitCode;
}

/// Once the pictures are written: the option file, then the report.
void Finish(const toonrender::Options& options,
  const toonrender::Scene& scene,
  const std::vector<toonrender::FrameState>& frames,
  bool wroteOutput)
{
  if (!options.WriteConfig.empty())
  {
    toonrender::WriteTextFile(options.WriteConfig, options.Settings);
  }
  if (options.ReportJson)
  {
    toonrender::WriteJsonReport(std::cout, options, scene, frames, wroteOutput);
    std::cout.flush();
  }
}

int Run(int argc, char* argv[], vtkToonRenderOutputWindow* messages)
{
  using namespace toonrender;
  const Options options = ParseOptions(argc, argv);
  if (options.Help)
  {
    std::cout << HelpText();
    return 0;
  }
  messages->SetVerbose(options.Verbose);
  const bool writeFile = !options.Interactive || options.OutputGiven;
  if (writeFile)
  {
    CheckOutputPath(options.Output);
  }
  if (!options.WriteConfig.empty())
  {
    CheckOutputPath(options.WriteConfig);
  }

  Progress progress;
  Loader loader(messages, progress);
  std::vector<Input> inputs;
  if (options.Inputs.empty())
  {
    inputs = loader.LoadBuiltInScene();
  }
  for (const auto& path : options.Inputs)
  {
    inputs.push_back(loader.Load(path));
  }

  Scene scene(options);
  scene.Build(inputs);
  CheckCanRender(options);
  std::vector<FrameState> frames;
  const auto capture = [&](const std::string& file)
  {
    frames.push_back(CaptureFrame(scene, file));
    if (options.Interactive)
    {
      Finish(options, scene, frames, writeFile);
    }
  };
  if (options.Interactive)
  {
    RunInteractive(scene, options, messages, progress, capture);
  }
  else
  {
    RenderToFile(scene, options, messages, progress, capture);
    Finish(options, scene, frames, writeFile);
  }
  return 0;
}
}

int main(int argc, char* argv[])
{
  toonrender::crashguard::Install();
  vtkToonRenderOutputWindow* messages = vtkToonRenderOutputWindow::Install();
  try
  {
    return Run(argc, argv, messages);
  }
  catch (const toonrender::Error& e)
  {
    return Fail(e.what(), e.GetExitCode());
  }
  catch (const std::bad_alloc&)
  {
    return Fail("out of memory", toonrender::Error::Failure);
  }
  catch (const std::exception& e)
  {
    return Fail(e.what(), toonrender::Error::Failure);
  }
}
