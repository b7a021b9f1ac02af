// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// A viewer left running: what the per-frame path of the outlines and the painter holds stays
// the same however many frames have been drawn. The counters behind toon-soak's memory and
// frame-time figures, checked over a few hundred frames instead of ten thousand.
//
// The checks, in words, for a painted silhouette actor and a painted hull actor over 300
// frames in which the camera orbits and dollies and the width mapping, the maximum width and
// the outline colour change every frame, comparing frame 30 with frame 330:
// - no observer is added to the camera, the renderer, the window, the shaded actors, their
//   mapper, the outline actors, their properties or their mappers (VTK numbers each
//   subject's observers in order, so the tag a new observer gets counts every AddObserver
//   call made on that object in between, even of observers removed again);
// - the OpenGL buffer objects, vertex array objects and programs alive in the window's
//   context are as many at the end as after 30 frames (VBOs made for each frame's lines must
//   be given back, not kept by a cache or a view);
// - the silhouette lines do change from frame to frame (so the test exercises the
//   per-view path).
#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkToonDistanceMapping.h"
#include "vtkToonHullActor.h"
#include "vtkToonSilhouetteActor.h"
#include "vtk_glew.h"

#include "vtkToonOutlineTestUtilities.h"

#include <cmath>
#include <iostream>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace
{
// Names above this are not looked at: Mesa and the other drivers hand out the lowest free
// name, and this scene uses a few hundred.
constexpr GLuint HighestName = 20000;

struct GLCensus
{
  int Buffers = 0;
  int VertexArrays = 0;
  int Programs = 0;
};

GLCensus CountGLObjects(vtkRenderWindow* window)
{
  GLCensus census;
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (!gl)
  {
    return census;
  }
  gl->MakeCurrent();
  for (GLuint name = 1; name <= HighestName; ++name)
  {
    census.Buffers += glIsBuffer(name) ? 1 : 0;
    census.VertexArrays += glIsVertexArray(name) ? 1 : 0;
    census.Programs += glIsProgram(name) ? 1 : 0;
  }
  return census;
}

void Ignore(vtkObject*, unsigned long, void*, void*) {}

// The tag the next observer of `object` gets: one more than the number of AddObserver calls
// made on it so far.
unsigned long NextObserverTag(vtkObject* object, vtkCommand* command)
{
  const unsigned long tag = object->AddObserver(vtkCommand::UserEvent + 417, command);
  object->RemoveObserver(tag);
  return tag;
}
}

int TestToonOutlineSteadyState(int, char*[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(32);
  source->SetPhiResolution(24);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkActor> left;
  left->SetMapper(mapper);
  left->SetPosition(-0.8, 0.0, 0.0);
  vtkNew<vtkActor> right;
  right->SetMapper(mapper);
  right->SetPosition(0.8, 0.0, -1.0);
  vtkNew<vtkDistanceBinnedToonPainter> painter;
  painter->Attach(left);
  painter->Attach(right);

  vtkNew<vtkToonSilhouetteActor> silhouette;
  silhouette->SetShadedActor(left);
  vtkNew<vtkToonHullActor> hull;
  hull->SetShadedActor(right);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(left);
  renderer->AddActor(right);
  renderer->AddActor(silhouette);
  renderer->AddActor(hull);
  auto window = toonoutline::MakeWindowWith(renderer, 200, 200);
  renderer->ResetCamera();
  vtkCamera* camera = renderer->GetActiveCamera();

  const std::vector<std::pair<std::string, vtkObject*>> subjects = {
    { "camera", camera },
    { "renderer", renderer },
    { "window", window },
    { "left actor", left },
    { "right actor", right },
    { "shaded mapper", mapper },
    { "silhouette actor", silhouette },
    { "silhouette property", silhouette->GetProperty() },
    { "silhouette mapper", silhouette->GetMapper() },
    { "hull actor", hull },
    { "hull property", hull->GetProperty() },
    { "hull mapper", hull->GetMapper() },
  };
  vtkNew<vtkCallbackCommand> ignore;
  ignore->SetCallback(Ignore);

  constexpr int Warmup = 30;
  constexpr int Frames = 300;
  std::vector<unsigned long> tagsBefore;
  GLCensus before;
  std::set<vtkIdType> lineCounts;
  for (int frame = 0; frame < Warmup + Frames; ++frame)
  {
    if (frame == Warmup)
    {
      before = CountGLObjects(window);
      for (const auto& subject : subjects)
      {
        tagsBefore.push_back(NextObserverTag(subject.second, ignore));
      }
    }
    camera->Azimuth(3.0);
    camera->Elevation(frame % 2 ? 1.5 : -1.0);
    camera->OrthogonalizeViewUp();
    camera->Dolly(frame % 3 ? 1.01 : 0.98);
    renderer->ResetCameraClippingRange();
    for (vtkToonOutlineActor* outline : { static_cast<vtkToonOutlineActor*>(silhouette),
           static_cast<vtkToonOutlineActor*>(hull) })
    {
      outline->GetWidthMapping()->SetK(6.0 + 3.0 * std::sin(0.1 * frame));
      outline->SetMaximumWidth(2.0 + frame % 4);
      outline->SetOutlineColor(0.1 * (frame % 3), 0.0, 0.0);
    }
    window->Render();
    lineCounts.insert(silhouette->GetLines()->GetNumberOfLines());
  }
  const GLCensus after = CountGLObjects(window);

  bool ok = true;
  std::cout << "  live GL objects after " << Warmup << " / " << Warmup + Frames
            << " frames: buffers " << before.Buffers << " / " << after.Buffers
            << ", vertex arrays " << before.VertexArrays << " / " << after.VertexArrays
            << ", programs " << before.Programs << " / " << after.Programs << "\n";
  if (before.Buffers == 0 || after.Buffers != before.Buffers ||
    after.VertexArrays != before.VertexArrays || after.Programs != before.Programs)
  {
    std::cerr << "FAILED: the live OpenGL objects changed over " << Frames << " frames\n";
    ok = false;
  }
  for (size_t i = 0; i < subjects.size(); ++i)
  {
    const unsigned long added = NextObserverTag(subjects[i].second, ignore) - tagsBefore[i] - 1;
    if (added != 0)
    {
      std::cerr << "FAILED: " << added << " observers added to the " << subjects[i].first
                << " over " << Frames << " frames\n";
      ok = false;
    }
  }
  std::cout << "  observers added over " << Frames << " frames to " << subjects.size()
            << " objects: " << (ok ? "none" : "some") << "\n"
            << "  " << lineCounts.size() << " different silhouette line counts\n";
  if (lineCounts.size() < 3)
  {
    std::cerr << "FAILED: the silhouette lines did not change with the camera\n";
    ok = false;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
