// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Bad input gets a clear message and no crash: no actor, no mapper, a mapper
// that is not an OpenGL poly-data mapper, no input, empty poly data, data
// without normals, points- and lines-only data, band parameters out of range,
// attaching twice, an actor removed from its renderer or deleted while
// attached, and the painter deleted before its actors.
#include "vtkActor.h"
#include "vtkCellArray.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkGlyph3DMapper.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkTestErrorObserver.h"
#include "vtkToonDistanceMapping.h"

#include "vtkToonTestUtilities.h"

namespace
{
vtkSmartPointer<vtkActor> ActorFor(vtkPolyData* data)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}
}

int TestToonBadInput(int, char*[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  bool ok = true;
  auto painter = vtkSmartPointer<vtkDistanceBinnedToonPainter>::New();
  vtkNew<vtkTest::ErrorObserver> messages;
  painter->AddObserver(vtkCommand::ErrorEvent, messages);
  painter->AddObserver(vtkCommand::WarningEvent, messages);
  painter->GetBandMapping()->AddObserver(vtkCommand::WarningEvent, messages);

  auto expectError = [&](bool attached, const char* text, const char* what)
  {
    const bool got = !attached && messages->GetError() &&
      messages->GetErrorMessage().find(text) != std::string::npos;
    messages->Clear();
    return toontest::Check(got, what);
  };
  ok &= expectError(painter->Attach(nullptr), "no actor", "Attach(nullptr) is an error");
  vtkNew<vtkActor> bare;
  ok &= expectError(painter->Attach(bare), "has no mapper", "an actor without mapper is refused");
  vtkNew<vtkActor> glyphs;
  vtkNew<vtkGlyph3DMapper> glyphMapper;
  glyphs->SetMapper(glyphMapper);
  ok &= expectError(
    painter->Attach(glyphs), "not a vtkOpenGLPolyDataMapper", "a glyph mapper is refused");
  ok &= toontest::Check(painter->GetNumberOfAttachedActors() == 0, "nothing was attached");

  vtkNew<vtkActor> noInput;
  vtkNew<vtkPolyDataMapper> noInputMapper;
  noInput->SetMapper(noInputMapper);
  ok &= toontest::Check(painter->Attach(noInput) && !messages->GetWarning() &&
      !messages->GetError(),
    "a mapper without input attaches quietly (a host attaches before its data arrives)");
  messages->Clear();

  // Data sets of every awkward kind, all in one renderer.
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkSphereSource> sphere;
  sphere->Update();
  vtkNew<vtkPolyData> noNormals;
  noNormals->DeepCopy(sphere->GetOutput());
  noNormals->GetPointData()->SetNormals(nullptr);
  vtkNew<vtkPolyData> pointsOnly;
  pointsOnly->SetPoints(noNormals->GetPoints());
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < pointsOnly->GetNumberOfPoints(); ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  pointsOnly->SetVerts(verts);
  vtkNew<vtkPolyData> linesOnly;
  linesOnly->SetPoints(noNormals->GetPoints());
  vtkNew<vtkCellArray> lines;
  for (vtkIdType i = 0; i + 1 < linesOnly->GetNumberOfPoints(); ++i)
  {
    const vtkIdType ids[2] = { i, i + 1 };
    lines->InsertNextCell(2, ids);
  }
  linesOnly->SetLines(lines);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(noInput);
  auto window = toontest::MakeWindow(120, 120);
  window->AddRenderer(renderer);
  vtkSmartPointer<vtkActor> actors[4] = {
    ActorFor(empty), ActorFor(noNormals), ActorFor(pointsOnly), ActorFor(linesOnly)
  };
  for (auto& actor : actors)
  {
    renderer->AddActor(actor);
    ok &= painter->Attach(actor);
  }
  renderer->ResetCamera();
  window->Render();
  ok &= toontest::Check(painter->GetBandCount(actors[0]) >= 2,
    "empty poly data has no bounds: its band count is measured to its origin");
  vtkNew<vtkActor> unattached;
  renderer->AddActor(unattached);
  ok &= toontest::Check(painter->GetBandCount(unattached) == -1,
    "an actor that is not attached has no band count (-1)");
  renderer->RemoveActor(unattached);
  ok &= toontest::Check(painter->GetBandCount(actors[1]) >= 2,
    "data without normals is drawn with a band count (VTK derives fragment normals)");
  ok &= toontest::Check(
    painter->GetBandCount(actors[2]) >= 2 && painter->GetBandCount(actors[3]) >= 2,
    "points- and lines-only data are drawn, with a defined band count");

  // Parameters out of range are clamped with a warning.
  painter->SetMinimumBands(0);
  ok &= toontest::Check(messages->GetWarning() && painter->GetBandMapping()->GetMinimum() == 1,
    "MinimumBands 0 is clamped to 1 with a warning");
  messages->Clear();
  painter->SetMaximumBands(1000);
  ok &= toontest::Check(messages->GetWarning() && painter->GetBandMapping()->GetMaximum() == 64,
    "MaximumBands 1000 is clamped to 64 with a warning");
  messages->Clear();
  painter->SetSpecularBands(-2);
  ok &= toontest::Check(messages->GetWarning() && painter->GetSpecularBands() == 1,
    "SpecularBands -2 is clamped to 1 with a warning");
  messages->Clear();
  painter->SetBandMapping(nullptr);
  ok &= toontest::Check(messages->GetError() && painter->GetBandMapping() != nullptr,
    "SetBandMapping(nullptr) is refused with an error");
  messages->Clear();
  painter->GetBandMapping()->SetK(0.0);
  ok &= toontest::Check(messages->GetWarning(), "K = 0 is refused with a warning");
  messages->Clear();

  // Attaching twice changes nothing.
  const int attached = painter->GetNumberOfAttachedActors();
  ok &= toontest::Check(painter->Attach(actors[1]) && messages->GetWarning() &&
      painter->GetNumberOfAttachedActors() == attached,
    "attaching an attached actor warns and changes nothing");
  messages->Clear();
  window->Render();
  ok &= toontest::Check(painter->GetShaderBuildCount() > 0, "rendering after all that works");

  // Removed from its renderer, then deleted while attached.
  renderer->RemoveActor(actors[1]);
  window->Render();
  actors[1] = nullptr;
  ok &= toontest::Check(
    painter->GetNumberOfAttachedActors() == attached - 1, "a deleted actor is forgotten");
  window->Render();

  // The painter goes first: it takes its passes off its actors, which draw as
  // plain VTK actors again.
  painter = nullptr;
  window->Render();
  bool clean = true;
  for (vtkActor* actor : { actors[0].Get(), actors[2].Get(), actors[3].Get(), noInput.Get() })
  {
    clean &= !actor->GetPropertyKeys() ||
      !actor->GetPropertyKeys()->Has(vtkOpenGLRenderPass::RenderPasses());
  }
  ok &=
    toontest::Check(clean, "a deleted painter leaves no pass on its actors, and they still render");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
