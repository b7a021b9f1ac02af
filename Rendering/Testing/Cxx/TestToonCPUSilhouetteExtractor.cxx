// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkToonCPUSilhouetteExtractor gives vtkPolyDataSilhouette's silhouette edges and
// vtkToonPolyDataSilhouetteExtractor's lines (the same set of edges, each of the same kind)
// on closed, open, non-manifold, creased and noisy meshes, for perspective and parallel
// cameras and a moved prop, also where its float polygon normals cannot decide (a sheet
// seen within 1e-9 of edge-on, folds within 1e-7 radians of the feature angle: without the
// double normals there, these fail); and it builds its per-surface arrays once, not per
// camera.
// On pieces with a layer of ghost cells (vtkGhostType) both follow vtkToonEdgeExtractor's
// ghost-cell rule: no line on an edge whose polygons are all ghosts (there the meshes without
// their ghost array have lines), and vtkPolyDataSilhouette's silhouettes less those edges.
#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkCubeSource.h"
#include "vtkCylinderSource.h"
#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataSilhouette.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTeapotSource.h"
#include "vtkToonCPUSilhouetteExtractor.h"
#include "vtkToonEdgeExtractor.h"
#include "vtkToonGhostTestMeshes.h"
#include "vtkToonPolyDataSilhouetteExtractor.h"
#include "vtkToonSurfaceFilter.h"
#include "vtkToonTopologySurfaceFilter.h"

#include <cstdlib>
#include <functional>
#include <iostream>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace
{
using Line = std::tuple<vtkIdType, vtkIdType, int>; // smaller id, larger id, kind

bool Check(bool condition, const std::string& what)
{
  std::cout << (condition ? "  ok: " : "  FAILED: ") << what << "\n";
  return condition;
}

std::set<Line> LinesOf(vtkPolyData* lines, bool withKind)
{
  std::set<Line> result;
  vtkDataArray* kinds =
    lines->GetCellData()->GetArray(vtkToonEdgeExtractor::GetEdgeKindArrayName());
  auto cells = vtk::TakeSmartPointer(lines->GetLines()->NewIterator());
  vtkIdType cell = 0;
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell(), ++cell)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    cells->GetCurrentCell(npts, pts);
    if (npts != 2 || pts[0] == pts[1])
    {
      continue;
    }
    const int kind = withKind && kinds ? static_cast<int>(kinds->GetComponent(cell, 0)) : 0;
    result.emplace(std::min(pts[0], pts[1]), std::max(pts[0], pts[1]), kind);
  }
  return result;
}

// The topology surface of a source's output, as the outlines see it.
vtkSmartPointer<vtkPolyData> Topology(vtkPolyData* surface)
{
  vtkNew<vtkToonTopologySurfaceFilter> topology;
  topology->SetInputData(surface);
  topology->Update();
  return topology->GetOutput();
}

template <typename Source>
vtkSmartPointer<vtkPolyData> Make(Source* source)
{
  source->Update();
  return Topology(source->GetOutput());
}

// A sphere whose points moved by up to 2% of its radius: a stand-in for a scanned surface.
vtkSmartPointer<vtkPolyData> NoisySphere()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(90);
  sphere->SetPhiResolution(60);
  sphere->Update();
  auto noisy = vtkSmartPointer<vtkPolyData>::New();
  noisy->DeepCopy(sphere->GetOutput());
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(9);
  vtkPoints* points = noisy->GetPoints();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    const double scale = 1.0 + 0.02 * (random->GetNextRangeValue(-1.0, 1.0));
    points->SetPoint(i, p[0] * scale, p[1] * scale, p[2] * scale);
  }
  return Topology(noisy);
}

// A sheet in the plane through the origin that holds the eye of the view "perspective, +z"
// and the direction of "parallel, oblique", its points moved off the plane by up to 1e-9:
// in those views every polygon is seen within 1e-9 of edge-on, closer than rounding its
// normal to float can tell apart, so the extractor must decide them on the double normals.
vtkSmartPointer<vtkPolyData> GrazingSheet()
{
  const double eye[3] = { 0.3, 0.2, 5.0 };
  const double direction[3] = { -2.0, -1.0, 3.0 };
  double normal[3], u[3], w[3];
  vtkMath::Cross(eye, direction, normal);
  vtkMath::Normalize(normal);
  std::copy(eye, eye + 3, u);
  vtkMath::Normalize(u);
  vtkMath::Cross(normal, u, w);
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(5);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  const int n = 30;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const double s = 2.0 * i / (n - 1) - 1.0;
      const double t = 2.0 * j / (n - 1) - 1.0;
      const double off = 1e-9 * random->GetNextRangeValue(-1.0, 1.0);
      points->InsertNextPoint(s * u[0] + t * w[0] + off * normal[0],
        s * u[1] + t * w[1] + off * normal[1],
        s * u[2] + t * w[2] + off * normal[2]);
    }
  }
  vtkNew<vtkCellArray> polys;
  for (int j = 0; j + 1 < n; ++j)
  {
    for (int i = 0; i + 1 < n; ++i)
    {
      const vtkIdType a = j * n + i;
      const vtkIdType lower[3] = { a, a + 1, a + n + 1 };
      const vtkIdType upper[3] = { a, a + n + 1, a + n };
      polys->InsertNextCell(3, lower);
      polys->InsertNextCell(3, upper);
    }
  }
  vtkNew<vtkPolyData> sheet;
  sheet->SetPoints(points);
  sheet->SetPolys(polys);
  return Topology(sheet);
}

// A strip of quadrilaterals folded back and forth at the creases' feature angle (30 degrees)
// give or take up to 1e-7 radians: closer than rounding the normals to float can tell apart.
vtkSmartPointer<vtkPolyData> FoldsAtTheFeatureAngle()
{
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(11);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  double y = 0.0, z = 0.0, heading = 0.0;
  const int panels = 200;
  for (int k = 0; k <= panels; ++k)
  {
    points->InsertNextPoint(0.0, y, z);
    points->InsertNextPoint(1.0, y, z);
    const double fold =
      vtkMath::RadiansFromDegrees(30.0) + 1e-7 * random->GetNextRangeValue(-1.0, 1.0);
    heading += k % 2 == 0 ? fold : -fold;
    y += 0.05 * std::cos(heading);
    z += 0.05 * std::sin(heading);
  }
  vtkNew<vtkCellArray> polys;
  for (vtkIdType k = 0; k < panels; ++k)
  {
    const vtkIdType quad[4] = { 2 * k, 2 * k + 2, 2 * k + 3, 2 * k + 1 };
    polys->InsertNextCell(4, quad);
  }
  vtkNew<vtkPolyData> strip;
  strip->SetPoints(points);
  strip->SetPolys(polys);
  return Topology(strip);
}

// Three squares on one edge (a non-manifold edge), one of them wound the other way, and a
// pair of triangles that share an edge but run the same way along it.
vtkSmartPointer<vtkPolyData> NonManifold()
{
  vtkNew<vtkPoints> points;
  const double coordinates[][3] = { { 0, 0, 0 }, { 0, 0, 1 }, { 1, 0, 0 }, { 1, 0, 1 },
    { -1, 0.2, 0 }, { -1, 0.2, 1 }, { 0, 1, 0 }, { 0, 1, 1 }, { 3, 0, 0 }, { 3, 1, 0 },
    { 4, 0, 0 }, { 2, 0, 0.5 } };
  for (const auto& c : coordinates)
  {
    points->InsertNextPoint(c);
  }
  vtkNew<vtkCellArray> polys;
  const std::vector<std::vector<vtkIdType>> cells = { { 0, 2, 3, 1 }, { 1, 5, 4, 0 },
    { 0, 6, 7, 1 }, { 8, 9, 10 }, { 8, 9, 11 } };
  for (const auto& c : cells)
  {
    polys->InsertNextCell(static_cast<vtkIdType>(c.size()), c.data());
  }
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(points);
  surface->SetPolys(polys);
  return Topology(surface);
}

// A piece of a surface with a layer of ghost cells, as the outlines get it under MPI.
vtkSmartPointer<vtkPolyData> Piece(vtkPolyData* surface,
  const std::function<bool(const toontest::Centre&)>& keep,
  const std::function<bool(const toontest::Centre&)>& ghost)
{
  return Topology(toontest::WithGhosts(surface, keep, ghost));
}

// The same points and polygons without the ghost array.
vtkSmartPointer<vtkPolyData> WithoutGhosts(vtkPolyData* surface)
{
  auto bare = vtkSmartPointer<vtkPolyData>::New();
  bare->SetPoints(surface->GetPoints());
  bare->SetPolys(surface->GetPolys());
  return bare;
}

struct View
{
  const char* Name;
  double Position[3];
  bool Parallel;
  bool MovedProp;
};
}

int TestToonCPUSilhouetteExtractor(int, char*[])
{
  std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>> meshes;
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(48);
    sphere->SetPhiResolution(32);
    meshes.emplace_back("closed sphere", Make(sphere.Get()));
    vtkNew<vtkSphereSource> open;
    open->SetThetaResolution(40);
    open->SetPhiResolution(30);
    open->SetEndTheta(250.0);
    meshes.emplace_back("open sphere (borders)", Make(open.Get()));
    vtkNew<vtkCylinderSource> tube;
    tube->SetResolution(30);
    tube->CappingOff();
    meshes.emplace_back("uncapped cylinder", Make(tube.Get()));
    vtkNew<vtkCubeSource> cube;
    meshes.emplace_back("cube (creases)", Make(cube.Get()));
    vtkNew<vtkTeapotSource> teapot;
    meshes.emplace_back("teapot (creases, borders)", Make(teapot.Get()));
    vtkNew<vtkPlaneSource> plane;
    plane->SetResolution(8, 8);
    meshes.emplace_back("plane", Make(plane.Get()));
    meshes.emplace_back("non-manifold squares", NonManifold());
    meshes.emplace_back("noisy sphere", NoisySphere());
    meshes.emplace_back("sheet seen edge-on", GrazingSheet());
    meshes.emplace_back("folds at the feature angle", FoldsAtTheFeatureAngle());

    // Pieces with a ghost layer: the cut (the ghost layer's outer edge) must get no line.
    using toontest::Centre;
    meshes.emplace_back("sphere piece with a ghost layer",
      Piece(meshes[0].second, [](const Centre& c) { return c[0] <= 0.45; },
        [](const Centre& c) { return c[0] > 0.2; }));
    meshes.emplace_back("plane, ghost strip",
      Piece(meshes[5].second, [](const Centre&) { return true; },
        [](const Centre& c) { return c[0] > 0.2; }));
    meshes.emplace_back("teapot, ghost half (creases, borders)",
      Piece(meshes[4].second, [](const Centre& c) { return c[1] < 0.6; },
        [](const Centre& c) { return c[0] > 0.0; }));
    meshes.emplace_back("non-manifold squares, ghosts on the fin and the one-way pair",
      Piece(meshes[6].second, [](const Centre&) { return true; },
        [](const Centre& c) { return c[0] < -0.25 || (c[0] > 2.0 && c[2] > 0.1); }));
    vtkNew<vtkMinimalStandardRandomSequence> random;
    random->SetSeed(5);
    meshes.emplace_back("noisy sphere, random ghosts",
      Piece(meshes[7].second, [](const Centre&) { return true; },
        [&random](const Centre&) { return random->GetNextValue() < 0.4; }));
  }
  const View views[] = {
    { "perspective, +z", { 0.3, 0.2, 5.0 }, false, false },
    { "perspective, close, oblique", { 1.3, -1.1, 0.9 }, false, false },
    { "perspective, moved prop", { -2.0, 3.0, 4.0 }, false, true },
    { "parallel, oblique", { 2.0, 1.0, -3.0 }, true, false },
    { "parallel, moved prop", { 0.0, -4.0, 1.0 }, true, true },
  };

  bool ok = true;
  int compared = 0;
  for (const auto& mesh : meshes)
  {
    vtkPolyData* surface = mesh.second;
    const vtkIdType ghosts = toontest::CountGhosts(surface);
    std::cout << mesh.first << ": " << surface->GetNumberOfPolys() << " polygons, " << ghosts
              << " ghosts\n";
    // The rule's edges, and the reference's lines without the ghost array, which must lie on
    // some of them: otherwise the mesh does not test the rule.
    const std::set<std::pair<vtkIdType, vtkIdType>> ghostEdges = toontest::GhostOnlyEdges(surface);
    vtkNew<vtkToonPolyDataSilhouetteExtractor> unghosted;
    if (ghosts > 0)
    {
      unghosted->SetInputData(WithoutGhosts(surface));
    }
    auto onGhostEdges = [&ghostEdges](const std::set<Line>& lines)
    {
      int count = 0;
      for (const Line& line : lines)
      {
        count += ghostEdges.count(std::make_pair(std::get<0>(line), std::get<1>(line))) ? 1 : 0;
      }
      return count;
    };
    int ghostLines = 0, unghostedGhostLines = 0;
    vtkNew<vtkToonCPUSilhouetteExtractor> fast;
    fast->SetInputData(surface);
    // The extraction the silhouette actor makes, without the pipeline (Extract()), and the
    // StartEvent and EndEvent it fires as an update does.
    vtkNew<vtkPolyData> direct;
    int directEvents = 0;
    vtkNew<vtkCallbackCommand> countEvents;
    countEvents->SetClientData(&directEvents);
    countEvents->SetCallback([](vtkObject*, unsigned long, void* count, void*)
      { ++*static_cast<int*>(count); });
    vtkNew<vtkToonPolyDataSilhouetteExtractor> reference;
    reference->SetInputData(surface);
    vtkNew<vtkPolyDataSilhouette> vtk;
    vtk->SetInputData(surface);
    vtk->SetEnableFeatureAngle(0);
    vtk->BorderEdgesOff();
    const int tablesBefore = vtkToonTopologySurfaceFilter::GetEdgeTableBuildCount();
    int silhouetteTotal = 0;
    for (const View& view : views)
    {
      vtkNew<vtkCamera> camera;
      camera->SetFocalPoint(0.0, 0.0, 0.0);
      camera->SetPosition(view.Position);
      camera->SetViewUp(0.0, 0.0, 1.0);
      if (std::abs(view.Position[0]) < 1e-9 && std::abs(view.Position[1]) < 1e-9)
      {
        camera->SetViewUp(0.0, 1.0, 0.0);
      }
      camera->SetParallelProjection(view.Parallel);
      vtkNew<vtkActor> prop;
      if (view.MovedProp)
      {
        prop->SetPosition(0.4, -0.3, 0.2);
        prop->RotateWXYZ(35.0, 0.3, 1.0, 0.2);
        prop->SetScale(1.3, 0.8, 1.1);
      }
      for (vtkToonEdgeExtractor* extractor : { static_cast<vtkToonEdgeExtractor*>(fast),
             static_cast<vtkToonEdgeExtractor*>(reference),
             static_cast<vtkToonEdgeExtractor*>(unghosted) })
      {
        if (extractor == unghosted.Get() && ghosts == 0)
        {
          continue;
        }
        extractor->SetCamera(camera);
        extractor->SetProp3D(prop);
        extractor->Update();
      }
      camera->GetParallelProjection() ? vtk->SetDirectionToCameraVector()
                                      : vtk->SetDirectionToCameraOrigin();
      vtk->SetCamera(camera);
      vtk->SetProp3D(prop);
      vtk->Update();

      const std::set<Line> fastLines = LinesOf(fast->GetOutput(), true);
      directEvents = 0;
      const unsigned long startTag = fast->AddObserver(vtkCommand::StartEvent, countEvents);
      const unsigned long endTag = fast->AddObserver(vtkCommand::EndEvent, countEvents);
      const bool extracted = fast->Extract(surface, direct);
      fast->RemoveObserver(startTag);
      fast->RemoveObserver(endTag);
      ok &= Check(extracted && directEvents == 2 && LinesOf(direct, true) == fastLines,
        mesh.first + ", " + view.Name +
          ": Extract() gives the update's lines, between a StartEvent and an EndEvent");
      const std::set<Line> referenceLines = LinesOf(reference->GetOutput(), true);
      std::set<Line> fastSilhouettes, vtkSilhouettes;
      for (const Line& line : LinesOf(vtk->GetOutput(), false))
      {
        // vtkPolyDataSilhouette knows no ghost cells: its lines less the rule's edges.
        if (!ghostEdges.count(std::make_pair(std::get<0>(line), std::get<1>(line))))
        {
          vtkSilhouettes.insert(line);
        }
      }
      ghostLines += onGhostEdges(fastLines) + onGhostEdges(referenceLines);
      if (ghosts > 0)
      {
        unghostedGhostLines += onGhostEdges(LinesOf(unghosted->GetOutput(), true));
      }
      for (const Line& line : fastLines)
      {
        if (std::get<2>(line) == vtkToonEdgeExtractor::SilhouetteEdge)
        {
          fastSilhouettes.insert(line);
        }
      }
      silhouetteTotal += static_cast<int>(fastSilhouettes.size());
      std::cout << "  " << view.Name << ": " << fastSilhouettes.size() << " silhouette edges ("
                << vtkSilhouettes.size() << " from vtkPolyDataSilhouette), " << fastLines.size()
                << " lines (" << referenceLines.size() << " from the reference extractor)\n";
      ok &= Check(fastSilhouettes == vtkSilhouettes,
        mesh.first + ", " + view.Name + ": the silhouette edges are vtkPolyDataSilhouette's");
      ok &= Check(fastLines == referenceLines,
        mesh.first + ", " + view.Name + ": every line and its kind are the reference's");
      ++compared;
      vtk->SetCamera(nullptr);
      vtk->SetProp3D(nullptr);
      for (vtkToonEdgeExtractor* extractor : { static_cast<vtkToonEdgeExtractor*>(fast),
             static_cast<vtkToonEdgeExtractor*>(reference),
             static_cast<vtkToonEdgeExtractor*>(unghosted) })
      {
        extractor->SetCamera(nullptr);
        extractor->SetProp3D(nullptr);
      }
    }
    if (ghosts > 0)
    {
      std::cout << "  " << ghostEdges.size() << " edges of ghost polygons only; lines on them: "
                << ghostLines << " (" << unghostedGhostLines << " without the ghost array)\n";
      ok &= Check(ghostLines == 0 && unghostedGhostLines > 0,
        mesh.first +
          ": no line of either extractor on an edge of ghost polygons only, where the mesh "
          "without its ghost array has lines");
    }
    if (mesh.first.rfind("plane", 0) == 0)
    {
      ok &= Check(silhouetteTotal == 0, "a flat plane has no silhouette edge in any view");
    }
    else
    {
      ok &= Check(silhouetteTotal > 0, mesh.first + ": the views have silhouettes to compare");
    }
    ok &= Check(fast->GetEdgeTableBuildCount() == 1 &&
        vtkToonTopologySurfaceFilter::GetEdgeTableBuildCount() == tablesBefore,
      mesh.first + ": per-surface arrays made once, the topology surface's edge table reused");
  }

  // A new surface in place of the old one: the per-surface arrays are made again.
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->Update();
    vtkNew<vtkToonCPUSilhouetteExtractor> fast;
    fast->SetInputData(Topology(sphere->GetOutput()));
    fast->Update();
    sphere->SetThetaResolution(20);
    sphere->Update();
    fast->SetInputData(Topology(sphere->GetOutput()));
    fast->Update();
    ok &= Check(fast->GetEdgeTableBuildCount() == 2, "a new input surface makes new arrays");
    // An input without an edge table gets one of the extractor's own.
    vtkNew<vtkToonCPUSilhouetteExtractor> bare;
    bare->SetInputData(sphere->GetOutput());
    const int before = vtkToonTopologySurfaceFilter::GetEdgeTableBuildCount();
    bare->Update();
    ok &= Check(vtkToonTopologySurfaceFilter::GetEdgeTableBuildCount() == before + 1 &&
        bare->GetOutput()->GetNumberOfLines() == 0,
      "a bare surface gets an edge table of the extractor's own (closed, no camera: no lines)");
  }
  // The seam: vtkToonSurfaceFilter's port 1 carries the edge table; the outlines' topology
  // stage and two extractors on it build none of their own.
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(30);
    sphere->SetPhiResolution(20);
    vtkNew<vtkToonSurfaceFilter> surface;
    surface->SetInputConnection(sphere->GetOutputPort());
    const int before = vtkToonTopologySurfaceFilter::GetEdgeTableBuildCount();
    surface->Update();
    const int afterSurface = vtkToonTopologySurfaceFilter::GetEdgeTableBuildCount();
    vtkNew<vtkToonTopologySurfaceFilter> topology;
    topology->MergePointsOff();
    topology->SetInputConnection(surface->GetOutputPort(vtkToonSurfaceFilter::TopologySurfacePort));
    vtkNew<vtkCamera> camera;
    camera->SetPosition(0.0, 0.5, 4.0);
    vtkNew<vtkToonCPUSilhouetteExtractor> first, second;
    for (vtkToonCPUSilhouetteExtractor* extractor : { first.Get(), second.Get() })
    {
      extractor->SetInputConnection(topology->GetOutputPort());
      extractor->SetCamera(camera);
      extractor->Update();
    }
    const int after = vtkToonTopologySurfaceFilter::GetEdgeTableBuildCount();
    std::cout << "edge tables built: " << afterSurface - before << " by the surface filter, "
              << after - afterSurface << " after it\n";
    ok &= Check(afterSurface - before == 1 && after == afterSurface &&
        first->GetOutput()->GetNumberOfLines() > 0 &&
        topology->GetOutput()->GetPoints() ==
          surface->GetOutput(vtkToonSurfaceFilter::TopologySurfacePort)->GetPoints(),
      "port 1's edge table is the only one: the topology stage passes it on, the extractors read it");
  }
  std::cout << compared << " mesh and view pairs compared\n";
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
