// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkToonEdgeSegmentFilter carries everything the outline kinds need, for any view: on a
// sphere, an open sphere, a cube, the teapot and a non-manifold fin, the checks, in words:
// - every segment is one edge on two points of its own, with unit polygon normals and an
//   outward vector square to the edge;
// - its flags with a feature angle of 30 and 60 degrees give vtkToonCPUSilhouetteExtractor's
//   creases, borders and non-manifold edges, edge for edge;
// - the GPU rule read from its arrays (one polygon faces the camera, the other does not, seen
//   from the midpoint or along the projection) gives the CPU extractor's silhouette edges for
//   perspective and parallel cameras, but for at most 0.5% (single-precision normals);
// - it is made once per surface: a second update runs nothing;
// - on pieces with a layer of ghost cells (vtkGhostType) it follows vtkToonEdgeExtractor's
//   ghost-cell rule: no segment on an edge whose polygons are all ghosts (the same polygons
//   without their ghost array give segments there), and the CPU extractor's lines as above.
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCubeSource.h"
#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTeapotSource.h"
#include "vtkToonCPUSilhouetteExtractor.h"
#include "vtkToonEdgeExtractor.h"
#include "vtkToonEdgeSegmentFilter.h"
#include "vtkToonGhostTestMeshes.h"
#include "vtkToonTopologySurfaceFilter.h"

#include <array>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <set>
#include <string>
#include <vector>

namespace
{
// An edge by its two end points (smaller point id first) in single precision, and its kind.
using Edge = std::array<float, 7>;

bool Check(bool condition, const std::string& what)
{
  std::cout << (condition ? "  ok: " : "  FAILED: ") << what << "\n";
  return condition;
}

Edge MakeEdge(const double a[3], const double b[3], int kind)
{
  return { static_cast<float>(a[0]),
    static_cast<float>(a[1]),
    static_cast<float>(a[2]),
    static_cast<float>(b[0]),
    static_cast<float>(b[1]),
    static_cast<float>(b[2]),
    static_cast<float>(kind) };
}

// The CPU extractor's lines, by kind.
std::set<Edge> CPUEdges(vtkPolyData* lines)
{
  std::set<Edge> edges;
  vtkDataArray* kinds =
    lines->GetCellData()->GetArray(vtkToonEdgeExtractor::GetEdgeKindArrayName());
  for (vtkIdType i = 0; i < lines->GetNumberOfCells(); ++i)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    lines->GetCellPoints(i, npts, pts);
    double a[3], b[3];
    lines->GetPoint(pts[0], a);
    lines->GetPoint(pts[1], b);
    edges.insert(MakeEdge(a, b, static_cast<int>(kinds->GetComponent(i, 0))));
  }
  return edges;
}

// The segments' lines for a camera (nullptr: none), with the shader's rules in double
// precision on the single-precision arrays.
std::set<Edge> SegmentEdges(vtkPolyData* segments, vtkCamera* camera, double featureAngle)
{
  std::set<Edge> edges;
  vtkPointData* data = segments->GetPointData();
  vtkDataArray* normalsA = data->GetArray(vtkToonEdgeSegmentFilter::GetNormalAArrayName());
  vtkDataArray* normalsB = data->GetArray(vtkToonEdgeSegmentFilter::GetNormalBArrayName());
  vtkDataArray* flagsArray = data->GetArray(vtkToonEdgeSegmentFilter::GetFlagsArrayName());
  const double creaseCos = std::cos(vtkMath::RadiansFromDegrees(featureAngle));
  for (vtkIdType s = 0; s < segments->GetNumberOfCells(); ++s)
  {
    double a[3], b[3], nA[3], nB[3];
    segments->GetPoint(2 * s, a);
    segments->GetPoint(2 * s + 1, b);
    normalsA->GetTuple(2 * s, nA);
    normalsB->GetTuple(2 * s, nB);
    const int flags = static_cast<int>(flagsArray->GetComponent(2 * s, 0));
    int kind = -1;
    if (camera && (flags & vtkToonEdgeSegmentFilter::SilhouetteCandidate))
    {
      double view[3], position[3], focal[3];
      camera->GetPosition(position);
      camera->GetFocalPoint(focal);
      for (int c = 0; c < 3; ++c)
      {
        view[c] = camera->GetParallelProjection() ? focal[c] - position[c]
                                                  : position[c] - 0.5 * (a[c] + b[c]);
      }
      const double d1 = vtkMath::Dot(view, nA);
      const double d2 = vtkMath::Dot(view, nB);
      if ((d1 < 0.0 && d2 > 0.0) || (d1 > 0.0 && d2 < 0.0))
      {
        kind = vtkToonEdgeExtractor::SilhouetteEdge;
      }
    }
    if (kind < 0 && (flags & vtkToonEdgeSegmentFilter::Border))
    {
      kind = vtkToonEdgeExtractor::BorderEdge;
    }
    else if (kind < 0 && (flags & vtkToonEdgeSegmentFilter::NonManifold))
    {
      kind = vtkToonEdgeExtractor::NonManifoldEdge;
    }
    else if (kind < 0 && (flags & vtkToonEdgeSegmentFilter::CreaseCandidate) &&
      vtkMath::Dot(nA, nB) < creaseCos)
    {
      kind = vtkToonEdgeExtractor::CreaseEdge;
    }
    if (kind >= 0)
    {
      edges.insert(MakeEdge(a, b, kind));
    }
  }
  return edges;
}

// Whether every segment is well formed: two points of its own, the other end the other
// point, unit normals where there is a polygon, an outward vector square to the edge.
bool WellFormed(vtkPolyData* segments)
{
  vtkPointData* data = segments->GetPointData();
  vtkDataArray* others = data->GetArray(vtkToonEdgeSegmentFilter::GetOtherEndArrayName());
  vtkDataArray* normalsA = data->GetArray(vtkToonEdgeSegmentFilter::GetNormalAArrayName());
  vtkDataArray* outwards = data->GetArray(vtkToonEdgeSegmentFilter::GetOutwardArrayName());
  if (!others || !normalsA || !outwards ||
    segments->GetNumberOfPoints() != 2 * segments->GetNumberOfCells())
  {
    return false;
  }
  for (vtkIdType s = 0; s < segments->GetNumberOfCells(); ++s)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    segments->GetCellPoints(s, npts, pts);
    double a[3], b[3], other[3], n[3], out[3], along[3];
    segments->GetPoint(2 * s, a);
    segments->GetPoint(2 * s + 1, b);
    others->GetTuple(2 * s, other);
    normalsA->GetTuple(2 * s, n);
    outwards->GetTuple(2 * s, out);
    vtkMath::Subtract(b, a, along);
    vtkMath::Normalize(along);
    const double normal = vtkMath::Norm(n);
    if (npts != 2 || pts[0] != 2 * s || pts[1] != 2 * s + 1 ||
      vtkMath::Distance2BetweenPoints(other, b) != 0.0 ||
      (normal != 0.0 && std::abs(normal - 1.0) > 1e-5) ||
      std::abs(vtkMath::Dot(out, along)) > 1e-4 * (1.0 + vtkMath::Norm(out)))
    {
      return false;
    }
  }
  return true;
}

vtkSmartPointer<vtkPolyData> Topology(vtkAlgorithm* source)
{
  vtkNew<vtkToonTopologySurfaceFilter> topology;
  topology->SetInputConnection(source->GetOutputPort());
  topology->Update();
  return topology->GetOutput();
}

// Three triangles on the edge (0, 1): a fin, the edge non-manifold, the others borders.
vtkSmartPointer<vtkPolyData> Fin()
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0.0, 0.0, 0.0);
  points->InsertNextPoint(0.0, 0.0, 1.0);
  points->InsertNextPoint(1.0, 0.0, 0.5);
  points->InsertNextPoint(-0.5, 0.8, 0.5);
  points->InsertNextPoint(-0.5, -0.8, 0.5);
  vtkNew<vtkCellArray> polys;
  for (vtkIdType apex : { 2, 3, 4 })
  {
    const vtkIdType triangle[3] = { 0, 1, apex };
    polys->InsertNextCell(3, triangle);
  }
  auto fin = vtkSmartPointer<vtkPolyData>::New();
  fin->SetPoints(points);
  fin->SetPolys(polys);
  vtkToonTopologySurfaceFilter::AddEdgeTable(fin);
  return fin;
}
}

int TestToonEdgeSegments(int, char*[])
{
  std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>> meshes;
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(32);
  meshes.emplace_back("closed sphere", Topology(sphere));
  vtkNew<vtkSphereSource> open;
  open->SetThetaResolution(40);
  open->SetPhiResolution(30);
  open->SetEndTheta(250.0);
  meshes.emplace_back("open sphere", Topology(open));
  vtkNew<vtkCubeSource> cube;
  meshes.emplace_back("cube", Topology(cube));
  vtkNew<vtkTeapotSource> teapot;
  meshes.emplace_back("teapot", Topology(teapot));
  meshes.emplace_back("fin", Fin());
  // Pieces with a ghost layer.
  using toontest::Centre;
  auto piece = [](vtkPolyData* surface, const std::function<bool(const Centre&)>& keep,
                 const std::function<bool(const Centre&)>& ghost)
  {
    auto ghosted = toontest::WithGhosts(surface, keep, ghost);
    vtkToonTopologySurfaceFilter::AddEdgeTable(ghosted);
    return ghosted;
  };
  meshes.emplace_back("sphere piece with a ghost layer",
    piece(meshes[0].second, [](const Centre& c) { return c[0] <= 0.45; },
      [](const Centre& c) { return c[0] > 0.2; }));
  meshes.emplace_back("teapot, ghost half",
    piece(meshes[3].second, [](const Centre&) { return true; },
      [](const Centre& c) { return c[0] > 0.0; }));
  meshes.emplace_back("fin, one ghost wing",
    piece(meshes[4].second, [](const Centre&) { return true; },
      [](const Centre& c) { return c[1] > 0.1; }));

  const double positions[][3] = { { 0.3, 0.2, 5.0 }, { 1.3, -1.1, 0.9 }, { 2.0, 1.0, -3.0 } };
  bool ok = true;
  for (const auto& mesh : meshes)
  {
    vtkNew<vtkToonEdgeSegmentFilter> segmentFilter;
    segmentFilter->SetInputData(mesh.second);
    segmentFilter->Update();
    vtkPolyData* segments = segmentFilter->GetOutput();
    std::cout << mesh.first << ": " << mesh.second->GetNumberOfPolys() << " polygons, "
              << segments->GetNumberOfCells() << " segments\n";
    ok &= Check(segments->GetNumberOfCells() > 0 && WellFormed(segments),
      mesh.first +
        ": each segment is one edge on points of its own, unit normals, outward "
        "square to the edge");
    if (toontest::CountGhosts(mesh.second) > 0)
    {
      // The rule's edges by their end points, and the segments on them with and without the
      // ghost array.
      std::set<Edge> ghostEdges;
      for (const auto& edge : toontest::GhostOnlyEdges(mesh.second))
      {
        double a[3], b[3];
        mesh.second->GetPoint(edge.first, a);
        mesh.second->GetPoint(edge.second, b);
        ghostEdges.insert(MakeEdge(a, b, 0));
      }
      auto onGhostEdges = [&ghostEdges](vtkPolyData* lines)
      {
        int count = 0;
        for (vtkIdType s = 0; s < lines->GetNumberOfCells(); ++s)
        {
          double a[3], b[3];
          lines->GetPoint(2 * s, a);
          lines->GetPoint(2 * s + 1, b);
          count += ghostEdges.count(MakeEdge(a, b, 0)) ? 1 : 0;
        }
        return count;
      };
      vtkNew<vtkPolyData> bare;
      bare->SetPoints(mesh.second->GetPoints());
      bare->SetPolys(mesh.second->GetPolys());
      vtkNew<vtkToonEdgeSegmentFilter> unghosted;
      unghosted->SetInputData(bare);
      unghosted->Update();
      const int on = onGhostEdges(segments);
      const int onWithout = onGhostEdges(unghosted->GetOutput());
      std::cout << "  " << ghostEdges.size() << " edges of ghost polygons only, " << on
                << " segments on them (" << onWithout << " without the ghost array)\n";
      ok &= Check(on == 0 && onWithout > 0,
        mesh.first +
          ": no segment on an edge of ghost polygons only, where the same polygons without "
          "their ghost array have segments");
    }
    vtkNew<vtkToonCPUSilhouetteExtractor> cpu;
    cpu->SetInputData(mesh.second);
    for (double angle : { 30.0, 60.0 })
    {
      cpu->SetFeatureAngle(angle);
      cpu->SetCamera(nullptr);
      cpu->Modified();
      cpu->Update();
      const std::set<Edge> expected = CPUEdges(cpu->GetOutput());
      const std::set<Edge> got = SegmentEdges(segments, nullptr, angle);
      std::cout << "  no camera, feature angle " << angle << ": " << expected.size()
                << " CPU lines, " << got.size() << " from the segments\n";
      ok &= Check(got == expected,
        mesh.first +
          ": the segments give the CPU extractor's creases, borders and non-manifold "
          "edges at " +
          std::to_string(int(angle)) + " degrees");
    }
    cpu->SetFeatureAngle(30.0);
    for (const auto& position : positions)
    {
      for (bool parallel : { false, true })
      {
        vtkNew<vtkCamera> camera;
        camera->SetFocalPoint(0.0, 0.0, 0.0);
        camera->SetPosition(position);
        camera->SetParallelProjection(parallel);
        cpu->SetCamera(camera);
        cpu->Modified();
        cpu->Update();
        const std::set<Edge> expected = CPUEdges(cpu->GetOutput());
        const std::set<Edge> got = SegmentEdges(segments, camera, 30.0);
        size_t differ = 0;
        for (const Edge& edge : expected)
        {
          differ += got.count(edge) ? 0 : 1;
        }
        for (const Edge& edge : got)
        {
          differ += expected.count(edge) ? 0 : 1;
        }
        std::cout << "  " << (parallel ? "parallel" : "perspective") << " from (" << position[0]
                  << ", " << position[1] << ", " << position[2] << "): " << expected.size()
                  << " CPU lines, " << differ << " differ\n";
        ok &= Check(differ <= expected.size() / 200,
          mesh.first +
            ": the segments' view rule gives the CPU extractor's lines but for at most "
            "0.5%");
      }
    }
    const int builds = segmentFilter->GetBuildCount();
    segmentFilter->Update();
    ok &= Check(builds == 1 && segmentFilter->GetBuildCount() == 1,
      mesh.first + ": the segments are made once per surface");
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
