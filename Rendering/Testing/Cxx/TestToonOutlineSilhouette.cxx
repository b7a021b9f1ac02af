// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Silhouette-edge outlines on three shapes: a capped cylinder and a cube, whose sources split
// their points (and normals) at the sharp edges, and a sphere with a slice cut away, which
// has open borders. The checks, in words:
// - the outline covers at least 95% of each object's contour (every contour pixel of the
//   object drawn alone has an outline pixel within 2 pixels);
// - the cylinder and the cube show no border edges, because the outline merges their split
//   points (the same surfaces unmerged would have borders at every split); the cut sphere
//   has borders, the cube and the cylinder creases;
// - after the camera turns by 90 degrees the outline pixels and the silhouette edges change,
//   and the outline still covers the contour, as it does with a parallel projection;
// - a topology surface given with SetTopologyInputData is used as given;
// - a cylinder given as triangle strips gives the same edges as the one given as polygons;
// - the picture matches the baseline TestToonOutlineSilhouette.png.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCubeSource.h"
#include "vtkCylinderSource.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkStripper.h"
#include "vtkToonEdgeExtractor.h"
#include "vtkToonOutline.h"
#include "vtkToonPolyDataSilhouetteExtractor.h"
#include "vtkToonSilhouetteActor.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"

#include "vtkToonOutlineTestUtilities.h"

#include <array>
#include <set>
#include <sstream>

namespace
{
using toonoutline::CountKinds;
using toonoutline::MakeShadedActor;

std::set<std::pair<vtkIdType, vtkIdType>> SilhouetteEdges(vtkPolyData* lines)
{
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  auto* kinds = vtkUnsignedCharArray::SafeDownCast(
    lines->GetCellData()->GetArray(vtkToonEdgeExtractor::GetEdgeKindArrayName()));
  for (vtkIdType i = 0; kinds && i < lines->GetNumberOfCells(); ++i)
  {
    if (kinds->GetValue(i) == vtkToonEdgeExtractor::SilhouetteEdge)
    {
      vtkIdType npts;
      const vtkIdType* pts;
      lines->GetCellPoints(i, npts, pts);
      edges.emplace(pts[0], pts[1]);
    }
  }
  return edges;
}

std::string Describe(const std::array<int, 4>& counts)
{
  std::ostringstream s;
  s << counts[0] << " silhouette, " << counts[1] << " crease, " << counts[2] << " border, "
    << counts[3] << " non-manifold";
  return s.str();
}
}

int TestToonOutlineSilhouette(int argc, char* argv[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }

  const toonoutline::Shapes shapes = toonoutline::SilhouetteShapes();
  vtkActor* cylinder = shapes.Actors[0];
  vtkActor* sphere = shapes.Actors[1];
  vtkActor* cube = shapes.Actors[2];
  vtkAlgorithm* cylinderSource = shapes.Sources[0];

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  auto window = toonoutline::MakeWindowWith(renderer, 600, 300);

  vtkNew<vtkDistanceBinnedToonPainter> painter;
  std::vector<vtkActor*> shaded = { cylinder, sphere, cube };
  std::vector<vtkSmartPointer<vtkToonSilhouetteActor>> outlines;
  bool ok = true;
  if (!toonoutline::AddOutlines<vtkToonSilhouetteActor>(renderer,
        painter,
        shaded,
        vtkToonOutline::Silhouette,
        "AddOutline(silhouette) makes a silhouette actor",
        outlines,
        ok))
  {
    return EXIT_FAILURE;
  }

  vtkCamera* camera = toonoutline::AimAtOrigin(renderer, 0.0, 2.0, 9.0);

  const char* names[] = { "cylinder", "cut sphere", "cube" };
  auto checkCoverage = [&](const char* when)
  {
    return toonoutline::CheckContours(
      window, renderer, shaded, outlines, names, "outline", false, when);
  };

  ok &= checkCoverage("(front view)");
  const toontest::Image before = toontest::Capture(window);

  const auto cylinderKinds = CountKinds(outlines[0]->GetLines());
  const auto sphereKinds = CountKinds(outlines[1]->GetLines());
  const auto cubeKinds = CountKinds(outlines[2]->GetLines());
  std::cout << "  cylinder: " << Describe(cylinderKinds)
            << "\n  cut sphere: " << Describe(sphereKinds) << "\n  cube: " << Describe(cubeKinds)
            << "\n";
  ok &= toontest::Check(cylinderKinds[vtkToonEdgeExtractor::BorderEdge] == 0,
    "the capped cylinder (split points at the caps) has no border edges");
  ok &= toontest::Check(cubeKinds[vtkToonEdgeExtractor::BorderEdge] == 0,
    "the cube (24 split points) has no border edges");
  ok &= toontest::Check(sphereKinds[vtkToonEdgeExtractor::BorderEdge] > 0,
    "the cut sphere has border edges along the cut");
  ok &= toontest::Check(
    cubeKinds[vtkToonEdgeExtractor::SilhouetteEdge] + cubeKinds[vtkToonEdgeExtractor::CreaseEdge] ==
      12,
    "the cube gives its 12 edges, silhouette or crease");
  ok &= toontest::Check(cylinderKinds[vtkToonEdgeExtractor::CreaseEdge] +
        cylinderKinds[vtkToonEdgeExtractor::SilhouetteEdge] >=
      48,
    "the cylinder gives at least its 48 cap-rim edges");

  // The same cylinder without merging: every split is a border.
  {
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputConnection(cylinderSource->GetOutputPort());
    vtkNew<vtkToonPolyDataSilhouetteExtractor> unmerged;
    unmerged->SetInputConnection(triangles->GetOutputPort());
    unmerged->Update();
    const auto kinds = CountKinds(unmerged->GetOutput());
    std::cout << "  cylinder unmerged, no camera: " << Describe(kinds) << "\n";
    ok &= toontest::Check(kinds[vtkToonEdgeExtractor::BorderEdge] >= 48,
      "unmerged, the cylinder's split cap rims would be borders (the merge is what removes "
      "them)");
  }

  // A topology input is used as given, not merged again: the cylinder source's own surface
  // (split at the caps) as topology data brings the borders back; nullptr removes it.
  {
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputConnection(cylinderSource->GetOutputPort());
    triangles->Update();
    outlines[0]->SetTopologyInputData(triangles->GetOutput());
    toontest::Capture(window);
    const auto given = CountKinds(outlines[0]->GetLines());
    outlines[0]->SetTopologyInputData(nullptr);
    toontest::Capture(window);
    const auto back = CountKinds(outlines[0]->GetLines());
    std::cout << "  cylinder with its unmerged surface as topology data: " << Describe(given)
              << "; without: " << Describe(back) << "\n";
    ok &= toontest::Check(
      given[vtkToonEdgeExtractor::BorderEdge] >= 48 && back[vtkToonEdgeExtractor::BorderEdge] == 0,
      "SetTopologyInputData uses the surface as given; nullptr goes back to merging the "
      "shaded actor's input");
  }

  // Turn the camera by 90 degrees, up over the objects (a turn about the vertical would
  // line them up behind each other): the outline follows.
  const auto sphereEdgesBefore = SilhouetteEdges(outlines[1]->GetLines());
  toonoutline::TurnOver(renderer);
  const toontest::Image after = toontest::Capture(window);
  const auto sphereEdgesAfter = SilhouetteEdges(outlines[1]->GetLines());
  const toonoutline::OutlineChange change = toonoutline::CompareOutlines(before, after);
  std::cout << "  outline pixels " << change.Before << " before, " << change.After << " after, "
            << change.Changed << " changed; sphere silhouette edges " << sphereEdgesBefore.size()
            << " before, " << sphereEdgesAfter.size() << " after\n";
  ok &= toontest::Check(change.Changed > change.Before / 2,
    "after a 90 degree turn, more than half as many outline pixels changed as there were");
  ok &= toontest::Check(sphereEdgesBefore != sphereEdgesAfter && !sphereEdgesAfter.empty(),
    "after a 90 degree turn, the sphere's silhouette edges are different ones");
  ok &= checkCoverage("(after the turn)");
  toonoutline::ViewParallel(renderer, 0.0, 2.0, 9.0, 2.5);
  ok &= checkCoverage("(parallel projection)");
  camera->ParallelProjectionOff();
  renderer->ResetCameraClippingRange();

  // Triangle strips: the same cylinder, stripped, gives the same edges.
  {
    toontest::Capture(window);
    const auto asPolygons = CountKinds(outlines[0]->GetLines());
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputConnection(cylinderSource->GetOutputPort());
    vtkNew<vtkStripper> stripper;
    stripper->SetInputConnection(triangles->GetOutputPort());
    stripper->Update();
    const vtkIdType strips = stripper->GetOutput()->GetNumberOfStrips();
    cylinder->GetMapper()->SetInputConnection(stripper->GetOutputPort());
    toontest::Capture(window);
    const auto asStrips = CountKinds(outlines[0]->GetLines());
    std::cout << "  cylinder as " << strips << " strips: " << Describe(asStrips) << "\n";
    ok &= toontest::Check(strips > 0 && asStrips == asPolygons,
      "the cylinder as triangle strips gives the same edges as polygons");
    cylinder->GetMapper()->SetInputConnection(cylinderSource->GetOutputPort());
  }

  // The baseline, with the default black outlines.
  for (auto& outline : outlines)
  {
    outline->SetOutlineColor(0.0, 0.0, 0.0);
  }
  window->Render();
  ok &= toontest::Check(toontest::CompareWithBaseline(argc, argv, window),
    "the picture matches the baseline TestToonOutlineSilhouette.png");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
