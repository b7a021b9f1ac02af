// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// A hull-outlined open surface is outlined all round: its border edges get a line of the
// hull's width. Three open surfaces, each painted and given a red hull outline (K = 30, at
// most 5 pixels): a sphere with a wedge cut away, a terrain patch (a height field) and a
// tube without caps, seen so that their borders make part of their contours. The checks, in
// words:
// - the outline covers at least 95% of each shape's contour (within 2 pixels), borders
//   included, from the first view and from a view turned 90 degrees over the scene;
// - each has border lines and they are as wide as the hull (the same mapped width), while a
//   closed sphere's hull has none;
// - a flat square facing the camera, whose contour is all border, is inked across its top
//   border as wide as its hull's width, to within 0.3 px (white on white: the ink is the
//   line alone);
// - a camera move rebuilds no shader of the hull or of its border lines.
#include "vtkActor.h"
#include "vtkArrayCalculator.h"
#include "vtkCamera.h"
#include "vtkCylinderSource.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkToonHullActor.h"
#include "vtkToonSilhouetteActor.h"
#include "vtkTriangleFilter.h"
#include "vtkWarpScalar.h"

#include "vtkToonOutlineTestUtilities.h"

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

int TestToonOutlineHullBorders(int, char*[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  vtkNew<vtkSphereSource> cutSphere;
  cutSphere->SetRadius(0.9);
  cutSphere->SetThetaResolution(32);
  cutSphere->SetPhiResolution(24);
  cutSphere->SetStartTheta(40.0);
  cutSphere->SetEndTheta(320.0);
  vtkNew<vtkPlaneSource> patch;
  patch->SetOrigin(-0.8, -0.8, 0.0);
  patch->SetPoint1(0.8, -0.8, 0.0);
  patch->SetPoint2(-0.8, 0.8, 0.0);
  patch->SetResolution(24, 24);
  vtkNew<vtkArrayCalculator> height;
  height->SetInputConnection(patch->GetOutputPort());
  height->AddCoordinateScalarVariable("x", 0);
  height->AddCoordinateScalarVariable("y", 1);
  height->SetFunction("0.15*sin(4*x)*cos(3*y)");
  height->SetResultArrayName("height");
  vtkNew<vtkWarpScalar> terrain;
  terrain->SetInputConnection(height->GetOutputPort());
  terrain->SetNormal(0.0, 0.0, 1.0);
  terrain->UseNormalOn();
  vtkNew<vtkTriangleFilter> terrainTriangles;
  terrainTriangles->SetInputConnection(terrain->GetOutputPort());
  vtkNew<vtkCylinderSource> tube;
  tube->SetRadius(0.6);
  tube->SetHeight(1.4);
  tube->SetResolution(32);
  tube->CappingOff();

  auto sphere = toonoutline::MakeShadedActor(cutSphere->GetOutputPort(), 0.3, 0.8, 0.4);
  sphere->SetPosition(-2.3, 0.0, 0.0);
  sphere->RotateY(-60.0);
  auto land = toonoutline::MakeShadedActor(terrainTriangles->GetOutputPort(), 0.9, 0.75, 0.2);
  land->RotateX(-55.0);
  auto pipe = toonoutline::MakeShadedActor(tube->GetOutputPort(), 0.3, 0.6, 0.9);
  pipe->SetPosition(2.3, 0.0, 0.0);
  pipe->RotateX(35.0);
  pipe->RotateZ(20.0);
  const std::vector<vtkActor*> shaded = { sphere, land, pipe };
  const char* const names[] = { "cut sphere", "terrain patch", "open tube" };

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  auto window = toonoutline::MakeWindowWith(renderer, 720, 300);
  vtkNew<vtkDistanceBinnedToonPainter> painter;
  std::vector<vtkSmartPointer<vtkToonHullActor>> hulls;
  bool ok = true;
  if (!toonoutline::AddOutlines<vtkToonHullActor>(
        renderer, painter, shaded, vtkToonOutline::Hull, "each outline is a hull actor", hulls, ok))
  {
    return EXIT_FAILURE;
  }
  toonoutline::AimAtOrigin(renderer, 0.0, 1.5, 9.0);
  window->Render();

  ok &= toonoutline::CheckContours(
    window, renderer, shaded, hulls, names, "hull with its border lines", false, "from the front");
  int builds = 0;
  for (size_t i = 0; i < hulls.size(); ++i)
  {
    vtkToonSilhouetteActor* borders = hulls[i]->GetBorderActor();
    const auto kinds = toonoutline::CountKinds(borders->GetLines());
    std::cout << "  " << names[i] << ": " << borders->GetLines()->GetNumberOfLines()
              << " border lines, width " << borders->GetLastWidth(renderer) << " px (hull "
              << hulls[i]->GetLastWidth(renderer) << " px)\n";
    ok &= toontest::Check(kinds[vtkToonEdgeExtractor::BorderEdge] > 0 &&
        kinds[vtkToonEdgeExtractor::BorderEdge] == borders->GetLines()->GetNumberOfLines(),
      std::string("the ") + names[i] + " has border lines, and only border lines");
    ok &= toontest::Check(borders->GetLastWidth(renderer) == hulls[i]->GetLastWidth(renderer) &&
        hulls[i]->GetLastWidth(renderer) > 1.0,
      std::string("the ") + names[i] + "'s border lines are as wide as its hull");
    builds += hulls[i]->GetShaderBuildCount();
  }
  toonoutline::TurnOver(renderer);
  window->Render();
  ok &= toonoutline::CheckContours(
    window, renderer, shaded, hulls, names, "hull with its border lines", false, "from above");
  int buildsAfter = 0;
  for (const auto& hull : hulls)
  {
    buildsAfter += hull->GetShaderBuildCount();
  }
  std::cout << "  shader builds: " << builds << " after the first view, " << buildsAfter
            << " after the turn\n";
  ok &= toontest::Check(builds > 0 && buildsAfter == builds,
    "a camera move rebuilds no shader of the hulls or their border lines");

  // A flat white square facing the camera, and a closed sphere, alone.
  for (vtkActor* actor : shaded)
  {
    actor->VisibilityOff();
  }
  vtkNew<vtkPlaneSource> square;
  square->SetOrigin(-0.8, -0.8, 0.0);
  square->SetPoint1(0.8, -0.8, 0.0);
  square->SetPoint2(-0.8, 0.8, 0.0);
  auto flat = toonoutline::MakeActor(square->GetOutputPort(), 1.0, 1.0, 1.0);
  flat->GetProperty()->LightingOff();
  flat->SetPosition(-1.2, 0.0, 0.0);
  vtkNew<vtkSphereSource> closedSource;
  closedSource->SetRadius(0.7);
  auto ball = toonoutline::MakeShadedActor(closedSource->GetOutputPort(), 0.3, 0.8, 0.4);
  ball->SetPosition(1.5, 0.0, 0.0);
  renderer->AddActor(flat);
  renderer->AddActor(ball);
  vtkNew<vtkToonHullActor> flatHull;
  flatHull->SetShadedActor(flat);
  flatHull->SetWidthMapping(hulls[0]->GetWidthMapping());
  flatHull->SetOutlineColor(1.0, 0.0, 0.0);
  renderer->AddActor(flatHull);
  vtkNew<vtkToonHullActor> ballHull;
  ballHull->SetShadedActor(ball);
  ballHull->SetOutlineColor(1.0, 0.0, 0.0);
  renderer->AddActor(ballHull);
  toonoutline::AimAtOrigin(renderer, 0.0, 0.0, 7.0);
  const toontest::Image image = toontest::Capture(window);
  renderer->SetWorldPoint(-1.2, 0.8, 0.0, 1.0);
  renderer->WorldToDisplay();
  const double* top = renderer->GetDisplayPoint();
  const double width = flatHull->GetLastWidth(renderer);
  const double inked = toonoutline::InkAcross(image, top[0], top[1], 0.0, 30.0, 0.5 * width + 3.0);
  std::cout << "  flat square: hull width " << width << " px, its top border inked " << inked
            << " px across; closed sphere: "
            << ballHull->GetBorderActor()->GetLines()->GetNumberOfLines() << " border lines\n";
  ok &= toontest::Check(width > 1.0 && std::abs(inked - width) <= 0.3,
    "the flat square's border is inked as wide as its hull's width, to within 0.3 px");
  ok &= toontest::Check(ballHull->GetBorderActor()->GetLines()->GetNumberOfLines() == 0,
    "a closed sphere's hull has no border lines");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
