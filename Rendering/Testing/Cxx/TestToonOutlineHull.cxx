// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Inverted-hull outlines on three closed shapes: a cube (hard edges and corners, split
// points), a torus (concave inside, seams where its source duplicates points) and an
// L-shaped block extruded from a polygon (a concave corner, hard edges, triangle strips on
// its sides, checked below). The checks, in words:
// - the hull covers at least 95% of each object's contour (every contour pixel of the
//   object drawn alone has an outline pixel within 2 pixels);
// - there is no gap: next to every contour pixel, on the outside, there is outline, never
//   background; this is checked on the concave torus and L-shape too, and at the cube's hard
//   corners, where hulls extruded along split normals crack open;
// - the same cube's hull made from its unmerged surface (split normals) does crack open at
//   the corners, so the check above can see cracks;
// - an inside-out copy of the L-shape has no hull until AutoOrientNormals is on;
// - after the camera turns by 90 degrees the outline pixels change, and both checks above
//   still hold, and so they do with a parallel projection;
// - the picture matches the baseline TestToonOutlineHull.png;
// - a far object's hull stays in front of a wall just behind it under a perspective camera
//   with a small near plane (the depth offset is relative to the distance, not a constant
//   normalized depth, which there would be several world units): it covers at least 95% of
//   the sphere's contour.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCubeSource.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkLinearExtrusionFilter.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkReverseSense.h"
#include "vtkSphereSource.h"
#include "vtkSuperquadricSource.h"
#include "vtkToonHullActor.h"
#include "vtkToonOutline.h"
#include "vtkTriangleFilter.h"

#include "vtkToonOutlineTestUtilities.h"

namespace
{
using toonoutline::MakeShadedActor;
}

int TestToonOutlineHull(int argc, char* argv[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }

  const toonoutline::Shapes shapes = toonoutline::HullShapes();
  vtkActor* cube = shapes.Actors[0];
  vtkActor* torus = shapes.Actors[1];
  vtkActor* lShape = shapes.Actors[2];
  vtkAlgorithm* cubeSource = shapes.Sources[0];
  auto* lSource = vtkPolyDataAlgorithm::SafeDownCast(shapes.Sources[2]);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  auto window = toonoutline::MakeWindowWith(renderer, 600, 300);

  vtkNew<vtkDistanceBinnedToonPainter> painter;
  std::vector<vtkActor*> shaded = { cube, torus, lShape };
  std::vector<vtkSmartPointer<vtkToonOutlineActor>> outlines;
  bool ok = true;
  if (!toonoutline::AddOutlines<vtkToonHullActor>(renderer,
        painter,
        shaded,
        vtkToonOutline::Hull,
        "AddOutline(hull) makes a hull actor",
        outlines,
        ok))
  {
    return EXIT_FAILURE;
  }

  vtkCamera* camera = toonoutline::AimAtOrigin(renderer, 0.0, 2.0, 9.0);

  const toontest::RGB red = { 255, 0, 0 };
  const toontest::RGB white = { 255, 255, 255 };
  const char* names[] = { "cube", "torus", "L-shape" };
  auto checkContour = [&](const char* when)
  {
    return toonoutline::CheckContours(
      window, renderer, shaded, outlines, names, "hull", true, when);
  };

  lSource->Update();
  ok &= toontest::Check(
    lSource->GetOutput()->GetNumberOfStrips() > 0, "the L-shape's sides are triangle strips");
  ok &= checkContour("(front view)");
  const toontest::Image before = toontest::Capture(window);

  // The control: the cube's hull from the cube source's own surface, whose 24 points carry
  // split normals, cracks open at the corners. (Unmerged, each face is a surface of its own
  // whose edges are all borders: border lines would close the cracks, so they are off.)
  {
    vtkNew<vtkToonHullActor> split;
    split->BorderLinesOff();
    split->SetShadedActor(cube);
    split->SetTopologyInputConnection(cubeSource->GetOutputPort());
    split->SetWidthMapping(outlines[0]->GetWidthMapping());
    split->SetOutlineColor(1.0, 0.0, 0.0);
    outlines[0]->VisibilityOff();
    renderer->AddActor(split);
    const toontest::Image cracked = toontest::Capture(window);
    renderer->RemoveActor(split);
    outlines[0]->VisibilityOn();
    const toonoutline::Mask object = toonoutline::ObjectMask(window, renderer, { cube });
    const auto boundary = toonoutline::Boundary(object);
    const int gaps =
      toonoutline::CountGaps(boundary, object, cracked, toonoutline::IsColour(white, 0));
    std::cout << "  cube hull along split normals: " << gaps
              << " contour pixels next to background\n";
    ok &= toontest::Check(gaps > 0,
      "control: a hull extruded along the split normals of the unmerged cube has gaps, which "
      "the averaged normals close");
  }

  // An inside-out L-shape (winding and normals reversed): front-face culling then keeps the
  // wrong side, until the hull orients its normals (AutoOrientNormals).
  {
    vtkNew<vtkReverseSense> reverse;
    reverse->SetInputConnection(lSource->GetOutputPort());
    reverse->ReverseCellsOn();
    reverse->ReverseNormalsOn();
    auto insideOut = MakeShadedActor(reverse->GetOutputPort(), 0.3, 0.6, 0.9);
    insideOut->SetUserMatrix(lShape->GetMatrix());
    vtkNew<vtkToonHullActor> insideOutHull;
    insideOutHull->SetShadedActor(insideOut);
    insideOutHull->SetWidthMapping(outlines[2]->GetWidthMapping());
    insideOutHull->SetOutlineColor(1.0, 0.0, 0.0);
    lShape->VisibilityOff();
    renderer->AddActor(insideOut);
    renderer->AddActor(insideOutHull);
    const toonoutline::Mask object = toonoutline::ObjectMask(window, renderer, { insideOut });
    const auto boundary = toonoutline::Boundary(object);
    auto coverage = [&]()
    {
      const toontest::Image image = toontest::Capture(window);
      return toonoutline::Coverage(
        boundary, toonoutline::MaskOf(image, toonoutline::IsColour(red)), 2);
    };
    const double wrong = coverage();
    insideOutHull->AutoOrientNormalsOn();
    const double oriented = coverage();
    std::cout << "  inside-out L-shape: " << 100.0 * wrong << "% covered as given, "
              << 100.0 * oriented << "% with AutoOrientNormals\n";
    ok &= toontest::Check(wrong < 0.5 && oriented >= 0.95,
      "an inside-out closed surface gets its hull back with AutoOrientNormals");
    renderer->RemoveActor(insideOut);
    renderer->RemoveActor(insideOutHull);
    lShape->VisibilityOn();
  }

  toonoutline::TurnOver(renderer);
  const toontest::Image after = toontest::Capture(window);
  const toonoutline::OutlineChange change = toonoutline::CompareOutlines(before, after);
  std::cout << "  outline pixels " << change.Before << " before, " << change.After << " after, "
            << change.Changed << " changed\n";
  ok &= toontest::Check(change.Changed > change.Before / 2,
    "after a 90 degree turn, more than half as many outline pixels changed as there were");
  ok &= checkContour("(after the turn)");
  toonoutline::ViewParallel(renderer, 0.0, 2.0, 9.0, 2.5);
  ok &= checkContour("(parallel projection)");
  camera->ParallelProjectionOff();
  renderer->ResetCameraClippingRange();

  for (auto& outline : outlines)
  {
    outline->SetOutlineColor(0.0, 0.0, 0.0);
  }
  window->Render();
  ok &= toontest::Check(toontest::CompareWithBaseline(argc, argv, window),
    "the picture matches the baseline TestToonOutlineHull.png");

  {
    // A sphere of radius 4 at distance 50, a wall 0.2 behind its back, near plane 0.05.
    vtkNew<vtkSphereSource> sphereSource;
    sphereSource->SetRadius(4.0);
    sphereSource->SetThetaResolution(48);
    sphereSource->SetPhiResolution(32);
    auto sphere = MakeShadedActor(sphereSource->GetOutputPort(), 0.3, 0.8, 0.4);
    vtkNew<vtkPlaneSource> wallSource;
    wallSource->SetOrigin(-20.0, -20.0, -4.2);
    wallSource->SetPoint1(20.0, -20.0, -4.2);
    wallSource->SetPoint2(-20.0, 20.0, -4.2);
    auto wall = MakeShadedActor(wallSource->GetOutputPort(), 0.5, 0.5, 0.9);
    vtkNew<vtkToonHullActor> sphereHull;
    sphereHull->SetShadedActor(sphere);
    sphereHull->SetOutlineColor(1.0, 0.0, 0.0);
    sphereHull->SetMaximumWidth(4.0);
    sphereHull->SetMinimumWidth(4.0);
    vtkNew<vtkRenderer> farRenderer;
    farRenderer->SetBackground(1.0, 1.0, 1.0);
    farRenderer->AddActor(wall);
    farRenderer->AddActor(sphere);
    farRenderer->AddActor(sphereHull);
    auto farWindow = toonoutline::MakeWindowWith(farRenderer, 300, 300);
    vtkCamera* farCamera = toonoutline::AimAtOrigin(farRenderer, 0.0, 0.0, 50.0);
    farCamera->SetClippingRange(0.05, 1000.0);
    const toontest::Image farImage = toontest::Capture(farWindow);
    const toonoutline::Mask sphereMask =
      toonoutline::ObjectMask(farWindow, farRenderer, { sphere });
    const double farCoverage = toonoutline::Coverage(toonoutline::Boundary(sphereMask),
      toonoutline::MaskOf(farImage, toonoutline::IsColour(red)),
      2);
    std::cout << "  far sphere before a wall 0.2 behind it (near plane 0.05): "
              << 100.0 * farCoverage << "% of its contour covered\n";
    ok &= toontest::Check(
      farCoverage >= 0.95, "a far object's hull is not hidden by a wall just behind the object");
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
