// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// toon-actor-frames: draws frames of many small actors, the camera turning a degree before
// each, for instruction counts that a shared machine's load does not change (toon-bench's
// frame rows by actor count, made countable). Every frame is drawn inside
// ToonDrawFrames(), so valgrind's callgrind counts the frames alone with
//
//   build/toon-run valgrind --tool=callgrind --toggle-collect=ToonDrawFrames \
//     build/bin/toon-actor-frames --kind=painter --actors=1000 --frames=5
//
// and the instructions per frame per actor are the total divided by frames x actors
// (scripts/count-actor-frames.sh prints them for every kind). A first frame, outside the
// count, builds shaders, buffers and edge tables.
//
//   toon-actor-frames [--kind=plain|painter|painter+silhouette|painter+gpu-silhouette|
//                      painter+hull|painter+screen] [--actors=N] [--frames=N]
//                     [--triangles=N] [--width=N] [--height=N] [--multisamples=N]
//
// The window is 800 x 600 pixels, toon-bench's; a smaller one (--width, --height) leaves
// out most of llvmpipe's pixel work, which is the same for every kind, and keeps the host's.
// --multisamples sets the window's multisampling (VTK's default otherwise); toon-bench's
// screen rows draw with 0, as the screen outline draws its scene without it, so that
//
//   build/toon-run valgrind --tool=callgrind --toggle-collect=ToonDrawFrames \
//     build/bin/toon-actor-frames --kind=painter+screen --actors=1 --triangles=100000 \
//     --multisamples=0 --frames=3
//
// less the same with --kind=painter counts the outline's stages.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRendererCollection.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkToonOutline.h"
#include "vtkToonOutlineActor.h"
#include "vtkToonScreenOutlinePass.h"
#include "vtkToonSilhouetteActor.h"
#include "vtkToonSurfaceFilter.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

// Not inlined and not in a namespace, so that callgrind's --toggle-collect finds it by name.
extern "C" __attribute__((noinline)) void ToonDrawFrames(vtkRenderWindow* window, int frames)
{
  vtkCamera* camera = window->GetRenderers()->GetFirstRenderer()->GetActiveCamera();
  for (int f = 0; f < frames; ++f)
  {
    camera->Azimuth(1.0);
    window->Render();
    window->WaitForCompletion();
  }
}

namespace
{
bool Option(const std::string& argument, const std::string& name, std::string& value)
{
  const std::string prefix = "--" + name + "=";
  if (argument.compare(0, prefix.size(), prefix) != 0)
  {
    return false;
  }
  value = argument.substr(prefix.size());
  return true;
}

int Positive(const std::string& name, const std::string& value)
{
  char* end = nullptr;
  const long number = std::strtol(value.c_str(), &end, 10);
  if (value.empty() || *end != '\0' || number < 1 || number > 1000000)
  {
    std::cerr << "toon-actor-frames: --" << name << "=" << value
              << " is not a whole number from 1 to 1000000" << std::endl;
    std::exit(EXIT_FAILURE);
  }
  return static_cast<int>(number);
}
}

int main(int argc, char* argv[])
{
  std::string kind = "painter";
  int actors = 1000;
  int frames = 5;
  int triangles = 1000; // toon-bench's actors have 1,000 triangles each
  int width = 800;
  int height = 600;
  int multiSamples = -1; // VTK's default
  for (int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    std::string value;
    if (Option(argument, "kind", value))
    {
      kind = value;
    }
    else if (Option(argument, "actors", value))
    {
      actors = Positive("actors", value);
    }
    else if (Option(argument, "frames", value))
    {
      frames = Positive("frames", value);
    }
    else if (Option(argument, "triangles", value))
    {
      triangles = Positive("triangles", value);
    }
    else if (Option(argument, "width", value))
    {
      width = Positive("width", value);
    }
    else if (Option(argument, "height", value))
    {
      height = Positive("height", value);
    }
    else if (Option(argument, "multisamples", value))
    {
      multiSamples = value == "0" ? 0 : Positive("multisamples", value);
    }
    else
    {
      std::cerr << "toon-actor-frames: unknown argument " << argument
                << " (--kind=, --actors=, --frames=, --triangles=, --width=, --height=, "
                   "--multisamples=)"
                << std::endl;
      return EXIT_FAILURE;
    }
  }
  const bool painter = kind != "plain";
  int outline = -1;
  if (kind == "painter+silhouette" || kind == "painter+gpu-silhouette")
  {
    outline = vtkToonOutline::Silhouette;
  }
  else if (kind == "painter+hull")
  {
    outline = vtkToonOutline::Hull;
  }
  else if (kind != "plain" && kind != "painter" && kind != "painter+screen")
  {
    std::cerr << "toon-actor-frames: unknown kind " << kind
              << " (plain, painter, painter+silhouette, painter+gpu-silhouette, painter+hull, "
                 "painter+screen)"
              << std::endl;
    return EXIT_FAILURE;
  }

  // The surface of toon-bench's actor rows: a sphere through vtkToonSurfaceFilter.
  const int r = std::max(8, static_cast<int>(std::lround(std::sqrt(triangles / 2.0)) + 1));
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(r);
  sphere->SetPhiResolution(r);
  vtkNew<vtkToonSurfaceFilter> surface;
  surface->SetInputConnection(sphere->GetOutputPort());
  surface->Update();

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(width, height);
  if (multiSamples >= 0)
  {
    window->SetMultiSamples(multiSamples);
  }
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkDistanceBinnedToonPainter> toon;
  const int side = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(actors))));
  for (int i = 0; i < actors; ++i)
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(surface->GetShadingSurface());
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->SetPosition(2.5 * (i % side), 2.5 * ((i / side) % side), 2.5 * (i / (side * side)));
    renderer->AddActor(actor);
    if (painter)
    {
      toon->Attach(actor);
    }
    if (outline >= 0)
    {
      vtkToonOutlineActor* added = vtkToonOutline::AddOutline(renderer, actor, outline);
      added->SetTopologyInputData(surface->GetTopologySurface());
      added->SetDistanceReference(toon->GetDistanceReference());
      if (kind == "painter+gpu-silhouette")
      {
        vtkToonSilhouetteActor::SafeDownCast(added)->SetSilhouetteExtractorToGPU();
      }
    }
  }
  if (kind == "painter+screen")
  {
    vtkToonOutline::AddScreenOutline(renderer)->SetDistanceReference(toon->GetDistanceReference());
  }
  renderer->ResetCamera();
  window->Render(); // shaders, buffers and edge tables: not counted
  ToonDrawFrames(window, frames);
  std::cout << "toon-actor-frames: " << kind << ", " << actors << " actors, " << frames
            << " frames drawn" << std::endl;
  return EXIT_SUCCESS;
}
