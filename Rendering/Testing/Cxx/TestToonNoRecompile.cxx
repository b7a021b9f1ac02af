// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Moving the camera or changing any band parameter changes uniform values
// only and never rebuilds a shader; the two switches that select code
// (SmoothTransitions, QuantizeSpecular) rebuild once each.
//
// How we know: a vtkOpenGLPolyDataMapper edits its shader source only inside
// BuildShaders(), which it calls only when GetNeedToRebuildShaders() says so,
// and the painter's pass is asked to edit that source on every such call;
// vtkDistanceBinnedToonPainter::GetShaderBuildCount() counts those calls. The
// check also proves the frames differ (the band count does change), so the
// uniforms really are updated without a rebuild.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkNew.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkToonDistanceMapping.h"
#include "vtkToonDistanceReference.h"

#include "vtkToonTestUtilities.h"

int TestToonNoRecompile(int, char*[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  auto actor = toontest::MakeSphereActor(0.0, 0.0, 0.0);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->AddActor(actor);
  toontest::LookDownZ(renderer, 0.0, 0.0, 5.0);
  auto window = toontest::MakeWindow(200, 200);
  window->AddRenderer(renderer);

  vtkNew<vtkDistanceBinnedToonPainter> painter;
  painter->GetBandMapping()->SetK(36.0);
  bool ok = painter->Attach(actor);
  window->Render();
  const int builds = painter->GetShaderBuildCount();
  ok &= toontest::Check(builds > 0, "the first render builds the shader once");

  const toontest::RGB white = { 255, 255, 255 };
  auto levelsNow = [&]()
  {
    const toontest::Image image = toontest::Capture(window);
    return toontest::Levels(
      image, toontest::Region{ 0, 0, 200, 200 }, toontest::NotBackground(white), 4)
      .size();
  };
  const size_t levelsAt5 = levelsNow();

  std::vector<double> bandCounts;
  for (int step = 0; step < 10; ++step)
  {
    renderer->GetActiveCamera()->Dolly(0.9);
    renderer->ResetCameraClippingRange();
    window->Render();
    bandCounts.push_back(painter->GetBandCount(actor));
  }
  const size_t levelsFar = levelsNow();
  ok &= toontest::Check(
    bandCounts.front() != bandCounts.back(), "dollying the camera changed the band count");
  ok &= toontest::Check(levelsAt5 != levelsFar,
    "and the picture shows it (" + std::to_string(levelsAt5) + " levels, then " +
      std::to_string(levelsFar) + ")");

  renderer->GetActiveCamera()->Azimuth(40.0);
  renderer->GetActiveCamera()->Elevation(20.0);
  window->Render();
  painter->GetBandMapping()->SetK(80.0);
  window->Render();
  painter->SetMinimumBands(3);
  painter->SetMaximumBands(12);
  window->Render();
  painter->GetBandMapping()->SetModeToLogarithmic();
  window->Render();
  painter->SetSpecularBands(3);
  window->Render();
  painter->GetDistanceReference()->SetReferencePointToOrigin();
  window->Render();
  painter->GetDistanceReference()->SetUnitToSceneSize();
  window->Render();
  painter->GetDistanceReference()->SetBounds(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
  window->Render();

  std::cout << "shader builds: " << builds << " after the first render, "
            << painter->GetShaderBuildCount() << " after 18 more renders\n";
  ok &= toontest::Check(painter->GetShaderBuildCount() == builds,
    "camera moves and band parameter changes rebuilt no shader");

  // The switches rebuild once each, and setting one to what it is rebuilds nothing.
  const size_t levelsSharp = levelsNow();
  painter->SmoothTransitionsOn();
  window->Render();
  window->Render();
  ok &= toontest::Check(painter->GetShaderBuildCount() == builds + 1,
    "switching SmoothTransitions on rebuilt the shader once");
  painter->QuantizeSpecularOff();
  window->Render();
  painter->QuantizeSpecularOff();
  window->Render();
  ok &= toontest::Check(painter->GetShaderBuildCount() == builds + 2,
    "switching QuantizeSpecular off rebuilt the shader once");
  painter->SmoothTransitionsOff();
  painter->QuantizeSpecularOn();
  window->Render();
  ok &= toontest::Check(painter->GetShaderBuildCount() == builds + 3,
    "switching both back rebuilt the shader once more");
  const size_t levelsSharpAgain = levelsNow();
  ok &= toontest::Check(levelsSharp == levelsSharpAgain,
    "and the picture has its levels again (" + std::to_string(levelsSharp) + ", " +
      std::to_string(levelsSharpAgain) + ")");
  const int switchedBuilds = painter->GetShaderBuildCount();

  // The counter does count rebuilds: a changed actor property rebuilds.
  actor->GetProperty()->SetInterpolationToFlat();
  window->Render();
  ok &= toontest::Check(painter->GetShaderBuildCount() > switchedBuilds,
    "a changed interpolation (which VTK compiles into the shader) is counted as a rebuild");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
