// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// One outline actor shown in two renderers follows each renderer's camera, with no wiring:
// the same torus with the same silhouette actor and the same cube with the same hull actor
// are in a left and a right renderer, seen from the front and near on the left and from
// above and farther on the right. The checks, in words:
// - in each renderer, each outline's width is the mapping's value for that renderer's
//   camera distance, and the two differ;
// - in each viewport, the outline covers at least 95% of each object's contour there, so
//   each renderer drew the silhouette of its own view;
// - one extractor switched between three cameras, back and forth, gives for each camera
//   exactly the lines of an extractor used for that camera alone (its single
//   vtkPolyDataSilhouette keeps nothing from one view to the next but the connectivity);
// - each renderer keeps its own lines: a second frame with both cameras still runs no
//   extraction, and a frame in which only the right camera moved runs one, for the right
//   renderer.
#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkCubeSource.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSuperquadricSource.h"
#include "vtkToonHullActor.h"
#include "vtkToonPolyDataSilhouetteExtractor.h"
#include "vtkToonSilhouetteActor.h"

#include "vtkToonOutlineTestUtilities.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

namespace
{
using toonoutline::MakeActor;

// Contour coverage of `shaded` inside one viewport.
double ViewportCoverage(vtkRenderWindow* window,
  vtkRenderer* renderer,
  vtkActor* shaded,
  const toonoutline::Mask& outline)
{
  const toonoutline::Mask object = toonoutline::ObjectMask(window, renderer, { shaded });
  double viewport[4];
  renderer->GetViewport(viewport);
  const int x0 = static_cast<int>(viewport[0] * object.Width) + 2;
  const int x1 = static_cast<int>(viewport[2] * object.Width) - 2;
  std::vector<std::pair<int, int>> boundary;
  for (const auto& p : toonoutline::Boundary(object))
  {
    if (p.first >= x0 && p.first < x1)
    {
      boundary.push_back(p);
    }
  }
  return toonoutline::Coverage(boundary, outline, 2);
}

// Each line as (kind, smaller point id, larger point id).
std::set<std::array<vtkIdType, 3>> LineSet(vtkPolyData* lines)
{
  std::set<std::array<vtkIdType, 3>> set;
  vtkDataArray* kinds =
    lines->GetCellData()->GetArray(vtkToonEdgeExtractor::GetEdgeKindArrayName());
  for (vtkIdType i = 0; i < lines->GetNumberOfCells(); ++i)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    lines->GetCellPoints(i, npts, pts);
    set.insert({ kinds ? static_cast<vtkIdType>(kinds->GetTuple1(i)) : -1,
      std::min(pts[0], pts[1]),
      std::max(pts[0], pts[1]) });
  }
  return set;
}

void CountRun(vtkObject*, unsigned long, void* clientData, void*)
{
  ++*static_cast<int*>(clientData);
}
}

int TestToonOutlineTwoRenderers(int, char*[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  vtkNew<vtkCubeSource> cubeSource;
  vtkNew<vtkSuperquadricSource> torusSource;
  torusSource->ToroidalOn();
  torusSource->SetThickness(0.4);
  torusSource->SetThetaResolution(48);
  torusSource->SetPhiResolution(24);
  auto cube = MakeActor(cubeSource->GetOutputPort(), 0.9, 0.75, 0.2);
  cube->SetPosition(-0.9, 0.0, 0.0);
  cube->RotateY(30.0);
  auto torus = MakeActor(torusSource->GetOutputPort(), 0.3, 0.8, 0.4);
  torus->SetPosition(0.9, 0.0, 0.0);
  torus->SetScale(0.7);
  torus->RotateX(30.0);

  // The silhouette actor on the smooth torus, whose lines all depend on the view (a cube's
  // silhouette and crease lines together are all its edges from any side).
  vtkNew<vtkToonHullActor> cubeOutline;
  cubeOutline->SetShadedActor(cube);
  vtkNew<vtkToonSilhouetteActor> torusOutline;
  torusOutline->SetShadedActor(torus);
  torusOutline->SetWidthMapping(cubeOutline->GetWidthMapping());
  cubeOutline->GetWidthMapping()->SetK(20.0);
  cubeOutline->SetMaximumWidth(8.0);
  cubeOutline->SetOutlineColor(1.0, 0.0, 0.0);
  torusOutline->SetOutlineColor(1.0, 0.0, 0.0);

  auto window = toontest::MakeWindow(600, 300);
  vtkNew<vtkRenderer> left;
  vtkNew<vtkRenderer> right;
  left->SetViewport(0.0, 0.0, 0.5, 1.0);
  right->SetViewport(0.5, 0.0, 1.0, 1.0);
  for (vtkRenderer* renderer : { left.Get(), right.Get() })
  {
    renderer->SetBackground(1.0, 1.0, 1.0);
    renderer->AddActor(cube);
    renderer->AddActor(torus);
    renderer->AddActor(cubeOutline);
    renderer->AddActor(torusOutline);
    window->AddRenderer(renderer);
  }
  left->GetActiveCamera()->SetPosition(0.0, 1.0, 5.0);
  right->GetActiveCamera()->SetPosition(0.0, 7.5, 3.0);
  for (vtkRenderer* renderer : { left.Get(), right.Get() })
  {
    renderer->GetActiveCamera()->SetFocalPoint(0.0, 0.0, 0.0);
    renderer->GetActiveCamera()->SetViewUp(0.0, 1.0, 0.0);
    renderer->GetActiveCamera()->OrthogonalizeViewUp();
    renderer->ResetCameraClippingRange();
  }

  int extractions = 0;
  vtkNew<vtkCallbackCommand> countExtraction;
  countExtraction->SetCallback(CountRun);
  countExtraction->SetClientData(&extractions);
  torusOutline->GetEdgeExtractor()->AddObserver(vtkCommand::StartEvent, countExtraction);

  const toontest::Image image = toontest::Capture(window);
  const toontest::RGB red = { 255, 0, 0 };
  const toonoutline::Mask outline = toonoutline::MaskOf(image, toonoutline::IsColour(red));

  bool ok = true;
  const char* sides[] = { "left", "right" };
  double cubeWidths[2], torusWidths[2];
  int side = 0;
  for (vtkRenderer* renderer : { left.Get(), right.Get() })
  {
    vtkCamera* camera = renderer->GetActiveCamera();
    cubeWidths[side] = cubeOutline->GetLastWidth(renderer);
    torusWidths[side] = torusOutline->GetLastWidth(renderer);
    const double cubeExpected = cubeOutline->ComputeWidth(
      cubeOutline->GetDistanceReference()->ComputeDistance(cube, camera));
    const double torusExpected = torusOutline->ComputeWidth(
      torusOutline->GetDistanceReference()->ComputeDistance(torus, camera));
    const double cubeCoverage = ViewportCoverage(window, renderer, cube, outline);
    const double torusCoverage = ViewportCoverage(window, renderer, torus, outline);
    std::cout << "  " << sides[side] << ": cube width " << cubeWidths[side] << " px, torus width "
              << torusWidths[side] << " px; contour covered: cube " << 100.0 * cubeCoverage
              << "%, torus " << 100.0 * torusCoverage << "%\n";
    ok &= toontest::Check(std::abs(cubeWidths[side] - cubeExpected) < 1e-9 &&
        std::abs(torusWidths[side] - torusExpected) < 1e-9,
      std::string("in the ") + sides[side] + " renderer the widths follow its own camera");
    ok &= toontest::Check(cubeCoverage >= 0.95 && torusCoverage >= 0.95,
      std::string("in the ") + sides[side] +
        " viewport both outlines cover at least 95% of their object's contour");
    ++side;
  }
  ok &= toontest::Check(std::abs(cubeWidths[0] - cubeWidths[1]) > 1.0 &&
      std::abs(torusWidths[0] - torusWidths[1]) > 1.0,
    "the near (left) and far (right) views give different widths");
  // One extractor for three cameras, against one extractor per camera, on the torus's
  // topology surface (the source makes triangle strips, with points split at the seam).
  vtkPolyData* torusSurface = torusOutline->GetTopologySurface();
  vtkNew<vtkCamera> third;
  third->SetPosition(4.0, -2.0, 1.0);
  third->SetFocalPoint(0.0, 0.0, 0.0);
  vtkCamera* cameras[] = { left->GetActiveCamera(), right->GetActiveCamera(), third };
  vtkNew<vtkToonPolyDataSilhouetteExtractor> shared;
  shared->SetInputData(torusSurface);
  shared->SetProp3D(torus);
  int sameRuns = 0, runs = 0;
  for (int run = 0; run < 6; ++run)
  {
    vtkCamera* camera = cameras[run % 3];
    vtkNew<vtkToonPolyDataSilhouetteExtractor> alone;
    alone->SetInputData(torusSurface);
    alone->SetProp3D(torus);
    alone->SetCamera(camera);
    alone->Update();
    shared->SetCamera(camera);
    shared->Update();
    sameRuns += LineSet(shared->GetOutput()) == LineSet(alone->GetOutput()) &&
        shared->GetOutput()->GetNumberOfLines() > 0
      ? 1
      : 0;
    ++runs;
  }
  std::cout << "  one extractor for three cameras: the same lines as one per camera in " << sameRuns
            << " of " << runs << " runs\n";
  ok &= toontest::Check(
    sameRuns == runs, "one extractor switched between cameras gives each camera its own lines");

  // Still cameras: nothing to extract again. Then only the right camera moves.
  const int firstFrame = extractions;
  window->Render();
  const int stillFrame = extractions - firstFrame;
  const int beforeMove = extractions;
  right->GetActiveCamera()->Azimuth(20.0);
  window->Render();
  const int movedFrame = extractions - beforeMove;
  const vtkIdType rightLines = torusOutline->GetLines()->GetNumberOfLines();
  std::cout << "  extractions: " << firstFrame << " in the first frame, " << stillFrame
            << " in a frame with both cameras still, " << movedFrame
            << " in a frame with only the right camera moved (" << rightLines
            << " lines on the right)\n";
  ok &= toontest::Check(firstFrame == 2, "the first frame extracts once per renderer");
  ok &= toontest::Check(stillFrame == 0, "a frame with both cameras still extracts nothing");
  ok &= toontest::Check(
    movedFrame == 1 && rightLines > 0, "moving one camera extracts again for that renderer only");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
