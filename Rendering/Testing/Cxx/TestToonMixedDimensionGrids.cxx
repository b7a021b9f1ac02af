// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Finite-element grids as a mesher exports them, drawn through vtkToonSurfaceFilter with the
// painter and silhouette outlines, side by side:
// - left: tetrahedra with their boundary triangles, the interface between two materials
//   stored as triangles, lines along edges and vertices at corners;
// - middle: columns of hexahedra and wedges with their boundary quads and triangles and the
//   interface quads;
// - right: tetrahedra with boundary triangles next to a shell-only part (a plate of quads).
// Each is drawn once as exported and once as its reference (the volume cells alone, plus the
// shell on the right). The checks, in words:
// - the exported grids give the reference's picture: no pixel differs, each part shows the
//   same number of band shades and the same number of outline pixels;
// - no topology surface has a non-manifold edge (a boundary face and its copy, or an interface
//   showing through, would give them), the filter's nor the outline's own;
// - poly data holding each boundary face twice, given straight to an outline (plain
//   vtkDataSetSurfaceFilter, no vtkToonSurfaceFilter), has non-manifold edges before the
//   outline's topology stage and none after it;
// - the picture matches the baseline TestToonMixedDimensionGrids.png.
#include "vtkActor.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStaticCleanPolyData.h"
#include "vtkToonEdgeExtractor.h"
#include "vtkToonPolyDataSilhouetteExtractor.h"
#include "vtkToonSilhouetteActor.h"
#include "vtkToonSurfaceFilter.h"
#include "vtkTriangleFilter.h"
#include "vtkUnstructuredGrid.h"

#include "vtkToonFiniteElementGrids.h"
#include "vtkToonOutlineTestUtilities.h"

#include <string>

namespace
{
using toonfem::Cells;

int CountNonManifold(vtkPolyData* surface)
{
  vtkNew<vtkToonPolyDataSilhouetteExtractor> extractor;
  extractor->SetInputData(surface);
  extractor->Update();
  return toonoutline::CountKinds(extractor->GetOutput())[vtkToonEdgeExtractor::NonManifoldEdge];
}

struct Part
{
  std::string Name;
  vtkSmartPointer<vtkUnstructuredGrid> Exported;
  vtkSmartPointer<vtkUnstructuredGrid> Reference;
  vtkNew<vtkToonSurfaceFilter> Filter;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkToonSilhouetteActor> Outline;
};

/// What is measured on one picture, per part.
struct Measure
{
  std::vector<int> Levels;
  std::vector<int> OutlinePixels;
  std::vector<int> NonManifold;
  toontest::Image Picture;
};

Measure Draw(vtkRenderWindow* window,
  vtkRenderer* renderer,
  std::vector<Part>& parts,
  bool exported)
{
  for (Part& part : parts)
  {
    part.Filter->SetInputData(exported ? part.Exported : part.Reference);
  }
  Measure m;
  m.Picture = toontest::Capture(window);
  const toontest::RGB white = { 255, 255, 255 };
  const auto isRed = toonoutline::IsColour(toontest::RGB{ 255, 0, 0 });
  for (Part& part : parts)
  {
    const toontest::Region region = toontest::ScreenRegion(renderer, part.Actor->GetBounds());
    m.Levels.push_back(static_cast<int>(toontest::Levels(m.Picture,
      region,
      [&](const toontest::RGB& p)
      { return p != white && !isRed(p); }).size()));
    m.OutlinePixels.push_back(toontest::CountPixels(m.Picture, region, isRed));
    m.NonManifold.push_back(CountNonManifold(part.Filter->GetTopologySurface()));
  }
  return m;
}
}

int TestToonMixedDimensionGrids(int argc, char* argv[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  std::vector<Part> parts(3);
  parts[0].Name = "tetrahedra";
  parts[0].Reference = toonfem::MakeBlock(Cells::Tetrahedra);
  parts[0].Exported = toonfem::MakeBlock(Cells::Tetrahedra);
  toonfem::AddFaceCells(parts[0].Exported, true, true);
  toonfem::AddCurvesAndCorners(parts[0].Exported);
  parts[1].Name = "hexahedra and wedges";
  parts[1].Reference = toonfem::MakeBlock(Cells::HexahedraAndWedges);
  parts[1].Exported = toonfem::MakeBlock(Cells::HexahedraAndWedges);
  toonfem::AddFaceCells(parts[1].Exported, true, true);
  parts[2].Name = "volume and shell";
  parts[2].Reference = toonfem::MakeBlock(Cells::Tetrahedra);
  toonfem::AddShell(parts[2].Reference, 4.5, 2);
  parts[2].Exported = toonfem::MakeBlock(Cells::Tetrahedra);
  toonfem::AddFaceCells(parts[2].Exported, true, false);
  toonfem::AddShell(parts[2].Exported, 4.5, 2);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  auto window = toonoutline::MakeWindowWith(renderer, 600, 260);
  vtkNew<vtkDistanceBinnedToonPainter> painter;
  painter->GetBandMapping()->SetK(100.0); // 5 bands at the parts' distance of about 20
  bool ok = true;
  const double x[3] = { -10.0, -3.5, 2.5 };
  for (size_t i = 0; i < parts.size(); ++i)
  {
    Part& part = parts[i];
    part.Filter->SetInputData(part.Reference);
    part.Mapper->SetInputConnection(
      part.Filter->GetOutputPort(vtkToonSurfaceFilter::ShadingSurfacePort));
    part.Mapper->ScalarVisibilityOff();
    part.Actor->SetMapper(part.Mapper);
    part.Actor->GetProperty()->SetColor(0.55, 0.7, 0.95);
    part.Actor->GetProperty()->SetAmbient(0.1);
    part.Actor->GetProperty()->SetDiffuse(0.9);
    part.Actor->SetOrigin(2.0, 1.5, 1.5);
    part.Actor->SetPosition(x[i] - 2.0, 0.0, 0.0);
    part.Actor->RotateY(-30.0);
    renderer->AddActor(part.Actor);
    ok &= painter->Attach(part.Actor);
    part.Outline->SetShadedActor(part.Actor);
    part.Outline->SetTopologyInputConnection(
      part.Filter->GetOutputPort(vtkToonSurfaceFilter::TopologySurfacePort));
    part.Outline->SetOutlineColor(1.0, 0.0, 0.0);
    part.Outline->GetWidthMapping()->SetK(60.0);
    part.Outline->SetMaximumWidth(3.0);
    renderer->AddActor(part.Outline);
  }
  toontest::UseSideLight(renderer, -0.4, 1.0, 0.7);
  vtkCamera* camera = toonoutline::AimAtOrigin(renderer, -3.0, 8.5, 19.0);
  camera->SetFocalPoint(-3.0, 1.5, 0.0);
  renderer->ResetCameraClippingRange();

  const Measure reference = Draw(window, renderer, parts, false);
  const Measure exported = Draw(window, renderer, parts, true);
  int different = 0;
  for (size_t p = 0; p < exported.Picture.Pixels.size(); ++p)
  {
    different += exported.Picture.Pixels[p] != reference.Picture.Pixels[p] ? 1 : 0;
  }
  std::cout << "  " << different
            << " pixels differ between the exported grids and the references\n";
  ok &= toontest::Check(different == 0, "the exported grids give the references' picture");
  for (size_t i = 0; i < parts.size(); ++i)
  {
    const std::string& name = parts[i].Name;
    std::cout << "  " << name << ": " << exported.Levels[i] << " shades (reference "
              << reference.Levels[i] << "), " << exported.OutlinePixels[i]
              << " outline pixels (reference " << reference.OutlinePixels[i] << "), "
              << exported.NonManifold[i] << " non-manifold edges\n";
    ok &= toontest::Check(exported.Levels[i] == reference.Levels[i] && exported.Levels[i] >= 3,
      name + ": as many band shades as the reference, at least 3");
    ok &= toontest::Check(
      exported.OutlinePixels[i] == reference.OutlinePixels[i] && exported.OutlinePixels[i] > 100,
      name + ": as many outline pixels as the reference");
    ok &= toontest::Check(exported.NonManifold[i] == 0 && reference.NonManifold[i] == 0,
      name + ": no non-manifold edge on the topology surface");
    ok &= toontest::Check(CountNonManifold(parts[i].Outline->GetTopologySurface()) == 0,
      name + ": the outline's own topology surface has no non-manifold edge either");
  }

  // Poly data with every boundary face twice, straight to an outline. (An interface would
  // stay: in poly data nothing says it is inside.)
  auto copies = toonfem::MakeBlock(Cells::Tetrahedra);
  toonfem::AddFaceCells(copies, true, false);
  vtkNew<vtkDataSetSurfaceFilter> plain;
  plain->SetInputData(copies);
  vtkNew<vtkPolyDataMapper> plainMapper;
  plainMapper->SetInputConnection(plain->GetOutputPort());
  vtkNew<vtkActor> plainActor;
  plainActor->SetMapper(plainMapper);
  vtkNew<vtkToonSilhouetteActor> plainOutline;
  plainOutline->SetShadedActor(plainActor);
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputConnection(plain->GetOutputPort());
  triangulate->PassLinesOff();
  triangulate->PassVertsOff();
  vtkNew<vtkStaticCleanPolyData> merge;
  merge->SetInputConnection(triangulate->GetOutputPort());
  merge->Update();
  const int before = CountNonManifold(merge->GetOutput());
  const int after = CountNonManifold(plainOutline->GetTopologySurface());
  std::cout << "  poly data with boundary copies: " << before
            << " non-manifold edges before the outline's topology stage, " << after << " after\n";
  ok &= toontest::Check(before > 0, "the copies make non-manifold edges (the case at hand)");
  ok &= toontest::Check(after == 0, "the outline's topology stage leaves none");

  ok &= toontest::Check(toontest::CompareWithBaseline(argc, argv, window),
    "the picture matches the baseline TestToonMixedDimensionGrids.png");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
