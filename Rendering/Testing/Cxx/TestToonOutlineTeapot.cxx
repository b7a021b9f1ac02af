// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// The original design's test piece: the Bezier-patch teapot, where edge adjacency failed and a
// scaled inverted hull left a gap by the spout. It goes through vtkToonSurfaceFilter: port 0
// (normals split at sharp edges) is shaded with the painter, port 1 (points merged, averaged
// normals) is the outlines' topology input. The left teapot gets silhouette edges, the right
// one an inverted hull. The checks, in words:
// - the shading surface split its points and the topology surface did not: computed on port 0
//   the teapot would show border edges along every split, on port 1 only its true openings,
//   and the silhouette actor's own merge of port 0 finds the same borders as port 1;
// - each outline covers at least 95% of its teapot's contour;
// - no background pixel lies between the right teapot and its hull anywhere along the
//   contour, the concave corners where spout and handle meet the body included;
// - the picture matches the baseline TestToonOutlineTeapot.png.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTeapotSource.h"
#include "vtkToonEdgeExtractor.h"
#include "vtkToonHullActor.h"
#include "vtkToonPolyDataSilhouetteExtractor.h"
#include "vtkToonSilhouetteActor.h"
#include "vtkToonSurfaceFilter.h"
#include "vtkUnsignedCharArray.h"

#include "vtkToonOutlineTestUtilities.h"

namespace
{
int CountBorders(vtkAlgorithmOutput* port)
{
  vtkNew<vtkToonPolyDataSilhouetteExtractor> extractor;
  extractor->SetInputConnection(port);
  extractor->CreasesOff();
  extractor->Update();
  return toonoutline::CountKinds(extractor->GetOutput())[vtkToonEdgeExtractor::BorderEdge];
}
}

int TestToonOutlineTeapot(int argc, char* argv[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  vtkNew<vtkTeapotSource> teapot;
  vtkNew<vtkToonSurfaceFilter> surfaces;
  surfaces->SetInputConnection(teapot->GetOutputPort());
  vtkAlgorithmOutput* shading = surfaces->GetOutputPort(vtkToonSurfaceFilter::ShadingSurfacePort);
  vtkAlgorithmOutput* topology = surfaces->GetOutputPort(vtkToonSurfaceFilter::TopologySurfacePort);

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(shading);
  vtkNew<vtkActor> left;
  vtkNew<vtkActor> right;
  for (vtkActor* actor : { left.Get(), right.Get() })
  {
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.35, 0.6, 0.95);
    actor->GetProperty()->SetAmbient(0.1);
    actor->GetProperty()->SetDiffuse(0.9);
  }
  left->SetPosition(-3.6, 0.0, 0.0);
  right->SetPosition(3.6, 0.0, 0.0);

  vtkNew<vtkToonSilhouetteActor> silhouette;
  silhouette->SetShadedActor(left);
  vtkNew<vtkToonHullActor> hull;
  hull->SetShadedActor(right);
  hull->SetTopologyInputConnection(topology);
  hull->SetWidthMapping(silhouette->GetWidthMapping());
  silhouette->GetWidthMapping()->SetK(50.0);
  silhouette->SetMaximumWidth(5.0);
  silhouette->SetOutlineColor(1.0, 0.0, 0.0);
  hull->SetOutlineColor(1.0, 0.0, 0.0);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->AddActor(left);
  renderer->AddActor(right);
  renderer->AddActor(silhouette);
  renderer->AddActor(hull);
  auto window = toonoutline::MakeWindowWith(renderer, 600, 300);
  vtkNew<vtkDistanceBinnedToonPainter> painter;
  bool ok = painter->Attach(left) && painter->Attach(right);

  toonoutline::AimAtOrigin(renderer, 0.0, 5.0, 17.0);

  // Borders: split shading surface, merged topology surface, the actor's own merge.
  const int splitBorders = CountBorders(shading);
  const int topologyBorders = CountBorders(topology);
  vtkNew<vtkToonPolyDataSilhouetteExtractor> ownMerge;
  ownMerge->SetInputData(silhouette->GetTopologySurface());
  ownMerge->CreasesOff();
  ownMerge->Update();
  const int ownBorders =
    toonoutline::CountKinds(ownMerge->GetOutput())[vtkToonEdgeExtractor::BorderEdge];
  std::cout << "  border edges: " << splitBorders << " on the shading surface, " << topologyBorders
            << " on the topology surface, " << ownBorders
            << " after the silhouette actor's own merge\n";
  ok &= toontest::Check(topologyBorders > 0 && splitBorders > 2 * topologyBorders,
    "the split shading surface would show many false borders; the topology surface only the "
    "teapot's openings");
  ok &= toontest::Check(ownBorders == topologyBorders,
    "the silhouette actor's own merge finds the same borders as vtkToonSurfaceFilter's port 1");

  const toontest::Image image = toontest::Capture(window);
  const toonoutline::Mask outline =
    toonoutline::MaskOf(image, toonoutline::IsColour(toontest::RGB{ 255, 0, 0 }));
  const toontest::RGB white = { 255, 255, 255 };
  const toonoutline::Mask leftMask = toonoutline::ObjectMask(window, renderer, { left });
  const toonoutline::Mask rightMask = toonoutline::ObjectMask(window, renderer, { right });
  const auto leftBoundary = toonoutline::Boundary(leftMask);
  const auto rightBoundary = toonoutline::Boundary(rightMask);
  const double leftCoverage = toonoutline::Coverage(leftBoundary, outline, 2);
  const double rightCoverage = toonoutline::Coverage(rightBoundary, outline, 2);
  const int gaps =
    toonoutline::CountGaps(rightBoundary, rightMask, image, toonoutline::IsColour(white, 0));
  std::cout << "  silhouette teapot: width " << silhouette->GetLastWidth(renderer) << " px, "
            << 100.0 * leftCoverage << "% of " << leftBoundary.size() << " contour pixels covered\n"
            << "  hull teapot: width " << hull->GetLastWidth(renderer) << " px, "
            << 100.0 * rightCoverage << "% of " << rightBoundary.size()
            << " contour pixels covered, " << gaps << " next to background\n";
  ok &= toontest::Check(leftCoverage >= 0.95, "silhouette edges cover 95% of the teapot's contour");
  ok &= toontest::Check(rightCoverage >= 0.95, "the hull covers 95% of the teapot's contour");
  ok &= toontest::Check(gaps == 0, "no gap between the teapot and its hull, spout included");

  silhouette->SetOutlineColor(0.0, 0.0, 0.0);
  hull->SetOutlineColor(0.0, 0.0, 0.0);
  window->Render();
  ok &= toontest::Check(toontest::CompareWithBaseline(argc, argv, window),
    "the picture matches the baseline TestToonOutlineTeapot.png");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
