// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkToonSurfaceFilter on closed poly data: the shading surface keeps hard edges, the topology
// surface is one closed piece with averaged normals, and the settings do what they say.

#include "ToonFiltersTestSupport.h"
#include "vtkToonSurfaceFilter.h"

#include "vtkCellArray.h"
#include "vtkCubeSource.h"
#include "vtkDataArray.h"
#include "vtkFeatureEdges.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkReverseSense.h"
#include "vtkSphereSource.h"

#include <array>
#include <cmath>
#include <sstream>

namespace
{
vtkIdType CountEdges(vtkPolyData* surface, bool boundary, bool nonManifold, bool feature)
{
  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputData(surface);
  edges->SetBoundaryEdges(boundary);
  edges->SetNonManifoldEdges(nonManifold);
  edges->SetFeatureEdges(feature);
  edges->ManifoldEdgesOff();
  edges->Update();
  return edges->GetOutput()->GetNumberOfLines();
}

/**
 * Number of triangles whose three point normals are all the same axis-aligned unit vector.
 */
vtkIdType CountAxisAlignedFaces(vtkPolyData* surface)
{
  vtkDataArray* normals = surface->GetPointData()->GetNormals();
  vtkIdType aligned = 0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType cell = 0; cell < surface->GetNumberOfCells(); ++cell)
  {
    surface->GetCellPoints(cell, ids);
    double first[3];
    normals->GetTuple(ids->GetId(0), first);
    int unitComponents = 0;
    for (int k = 0; k < 3; ++k)
    {
      unitComponents += std::abs(std::abs(first[k]) - 1.0) < 1e-6 ? 1 : 0;
    }
    bool same = unitComponents == 1;
    for (vtkIdType i = 1; i < ids->GetNumberOfIds(); ++i)
    {
      double n[3];
      normals->GetTuple(ids->GetId(i), n);
      for (int k = 0; k < 3; ++k)
      {
        same = same && std::abs(n[k] - first[k]) < 1e-6;
      }
    }
    aligned += same ? 1 : 0;
  }
  return aligned;
}

/**
 * Number of points whose normal points away from the origin (the sphere's centre).
 */
vtkIdType CountOutwardNormals(vtkPolyData* surface)
{
  vtkDataArray* normals = surface->GetPointData()->GetNormals();
  vtkIdType outward = 0;
  for (vtkIdType id = 0; id < surface->GetNumberOfPoints(); ++id)
  {
    double p[3], n[3];
    surface->GetPoint(id, p);
    normals->GetTuple(id, n);
    outward += (p[0] * n[0] + p[1] * n[1] + p[2] * n[2]) > 0.0 ? 1 : 0;
  }
  return outward;
}

/**
 * The geometric normal (not unit) of cell's first three points, from their winding.
 */
std::array<double, 3> WindingNormal(vtkPolyData* surface, vtkIdType cell)
{
  vtkNew<vtkIdList> ids;
  surface->GetCellPoints(cell, ids);
  double a[3], b[3], c[3];
  surface->GetPoint(ids->GetId(0), a);
  surface->GetPoint(ids->GetId(1), b);
  surface->GetPoint(ids->GetId(2), c);
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  return { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] };
}

double Dot(const std::array<double, 3>& u, const double v[3])
{
  return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
}

void TestCube(toon_test::Status& status)
{
  vtkNew<vtkCubeSource> cube;
  vtkNew<vtkToonSurfaceFilter> filter;
  filter->SetInputConnection(cube->GetOutputPort());
  filter->Update();
  vtkPolyData* shading = filter->GetShadingSurface();
  vtkPolyData* topology = filter->GetTopologySurface();

  status.Check(shading == filter->GetOutput(vtkToonSurfaceFilter::ShadingSurfacePort),
    "GetShadingSurface is output 0");
  status.Check(topology == filter->GetOutput(vtkToonSurfaceFilter::TopologySurfacePort),
    "GetTopologySurface is output 1");

  // vtkCubeSource: 24 points (4 per face, for its split normals) and 6 quads.
  status.Equal(shading->GetNumberOfPoints(), 24, "cube shading points");
  status.Equal(shading->GetNumberOfPolys(), 12, "cube shading triangles");
  status.Equal(shading->GetPolys()->GetMaxCellSize(), 3, "cube shading cells are triangles");
  status.Equal(CountAxisAlignedFaces(shading), 12, "cube shading triangles with sharp normals");
  status.Check(shading->GetPointData()->GetArray("TCoords") != nullptr,
    "cube texture coordinates pass to the shading surface");

  status.Equal(topology->GetNumberOfPoints(), 8, "cube topology points");
  status.Equal(topology->GetNumberOfPolys(), 12, "cube topology triangles");
  status.Equal(CountEdges(topology, true, false, false), 0, "cube topology boundary edges");
  status.Equal(CountEdges(topology, false, true, false), 0, "cube topology non-manifold edges");
  status.Equal(CountEdges(shading, true, false, false), 24, "cube shading boundary edges");
  status.Check(topology->GetPointData()->GetArray("TCoords") != nullptr,
    "cube texture coordinates pass to the topology surface");
  vtkDataArray* normals = topology->GetPointData()->GetNormals();
  if (status.Check(normals != nullptr, "topology surface has active normals"))
  {
    // Corners of the unit cube at +-0.5. vtkPolyDataNormals averages the incident triangles'
    // normals, each counting once. At the two corners where all three faces' diagonals meet,
    // two triangles of each face give (1, 1, 1) / sqrt(3); at the six others, two faces give
    // two triangles and the third one: (2, 2, 1) / 3 in some order. All point out.
    int diagonal = 0, lopsided = 0;
    for (vtkIdType id = 0; id < topology->GetNumberOfPoints(); ++id)
    {
      double n[3], p[3];
      normals->GetTuple(id, n);
      topology->GetPoint(id, p);
      int thirds = 0, twoThirds = 0, roots = 0;
      for (int k = 0; k < 3; ++k)
      {
        const double outward = p[k] > 0 ? n[k] : -n[k];
        thirds += std::abs(outward - 1.0 / 3.0) < 1e-5 ? 1 : 0;
        twoThirds += std::abs(outward - 2.0 / 3.0) < 1e-5 ? 1 : 0;
        roots += std::abs(outward - 1.0 / std::sqrt(3.0)) < 1e-5 ? 1 : 0;
      }
      diagonal += roots == 3 ? 1 : 0;
      lopsided += thirds == 1 && twoThirds == 2 ? 1 : 0;
    }
    status.Equal(diagonal, 2, "cube corners with normal (1, 1, 1) / sqrt(3), pointing out");
    status.Equal(lopsided, 6, "cube corners with normal (2, 2, 1) / 3, pointing out");
  }
}

void TestComputeNormalsOff(toon_test::Status& status)
{
  // A cube whose normals all say +z: with ComputeNormals off they are kept.
  vtkNew<vtkCubeSource> cube;
  cube->Update();
  vtkNew<vtkPolyData> input;
  input->DeepCopy(cube->GetOutput());
  vtkNew<vtkFloatArray> up;
  up->SetName("Normals");
  up->SetNumberOfComponents(3);
  up->SetNumberOfTuples(input->GetNumberOfPoints());
  for (vtkIdType id = 0; id < input->GetNumberOfPoints(); ++id)
  {
    up->SetTuple3(id, 0.0, 0.0, 1.0);
  }
  input->GetPointData()->SetNormals(up);

  vtkNew<vtkToonSurfaceFilter> filter;
  filter->SetInputData(input);
  filter->ComputeNormalsOff();
  filter->Update();
  vtkDataArray* kept = filter->GetShadingSurface()->GetPointData()->GetNormals();
  if (status.Check(kept != nullptr, "ComputeNormals off keeps the input normals"))
  {
    double range[2];
    kept->GetRange(range, 2);
    status.Near(range[0], 1.0, 0.0, "kept normals' z minimum");
    status.Near(range[1], 1.0, 0.0, "kept normals' z maximum");
  }
  status.Equal(CountAxisAlignedFaces(filter->GetShadingSurface()),
    12,
    "kept +z normals are axis aligned on every face");
  // The +z normals are only right on one face: computing them again gives the cube's own.
  filter->ComputeNormalsOn();
  filter->Update();
  vtkDataArray* computed = filter->GetShadingSurface()->GetPointData()->GetNormals();
  double zRange[2];
  computed->GetRange(zRange, 2);
  status.Near(zRange[0], -1.0, 1e-6, "computed normals' z minimum");
  // The topology surface always gets averaged normals.
  vtkDataArray* averaged = filter->GetTopologySurface()->GetPointData()->GetNormals();
  double averagedRange[2];
  averaged->GetRange(averagedRange, 0);
  status.Near(averagedRange[0], -2.0 / 3.0, 1e-5, "topology normals' x minimum");
}

void TestSphereSettings(toon_test::Status& status)
{
  // 16 x 8 sphere: neighbouring faces meet at about 22.5 degrees.
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(8);
  sphere->Update();
  const vtkIdType spherePoints = sphere->GetOutput()->GetNumberOfPoints();
  status.Equal(spherePoints, 16 * 6 + 2, "sphere source points");

  vtkNew<vtkToonSurfaceFilter> filter;
  filter->SetInputConnection(sphere->GetOutputPort());
  status.Near(filter->GetFeatureAngle(), 30.0, 0.0, "default FeatureAngle");
  status.Equal(filter->GetSplitting(), 1, "default Splitting");
  status.Equal(filter->GetComputeNormals(), 1, "default ComputeNormals");
  status.Equal(filter->GetAutoOrientNormals(), 0, "default AutoOrientNormals");
  filter->Update();
  status.Equal(filter->GetShadingSurface()->GetNumberOfPoints(),
    spherePoints,
    "sphere at 30 degrees is not split");
  status.Equal(
    filter->GetTopologySurface()->GetNumberOfPoints(), spherePoints, "sphere topology points");
  status.Equal(
    CountEdges(filter->GetTopologySurface(), true, false, false), 0, "sphere topology is closed");

  filter->SetFeatureAngle(10.0);
  filter->Update();
  status.Check(filter->GetShadingSurface()->GetNumberOfPoints() > spherePoints,
    "sphere at 10 degrees is split");
  status.Equal(filter->GetTopologySurface()->GetNumberOfPoints(),
    spherePoints,
    "split shading surface leaves the topology surface merged");
  status.Equal(CountEdges(filter->GetTopologySurface(), true, false, false),
    0,
    "split seams are not borders of the topology surface");

  filter->SplittingOff();
  filter->Update();
  status.Equal(filter->GetShadingSurface()->GetNumberOfPoints(),
    spherePoints,
    "Splitting off: no split at 10 degrees");

  filter->SetFeatureAngle(500.0);
  status.Near(filter->GetFeatureAngle(),
    vtkToonSurfaceFilter::MaximumFeatureAngle,
    0.0,
    "FeatureAngle clamps to the maximum");
  filter->SetFeatureAngle(-5.0);
  status.Near(filter->GetFeatureAngle(),
    vtkToonSurfaceFilter::MinimumFeatureAngle,
    0.0,
    "FeatureAngle clamps to the minimum");

  // Inside-out sphere: the winding decides unless AutoOrientNormals is on.
  vtkNew<vtkReverseSense> reverse;
  reverse->SetInputConnection(sphere->GetOutputPort());
  reverse->ReverseCellsOn();
  reverse->ReverseNormalsOn();
  vtkNew<vtkToonSurfaceFilter> inverted;
  inverted->SetInputConnection(reverse->GetOutputPort());
  inverted->Update();
  status.Equal(CountOutwardNormals(inverted->GetShadingSurface()),
    0,
    "reversed sphere without AutoOrientNormals: shading normals point in");
  inverted->AutoOrientNormalsOn();
  inverted->Update();
  status.Equal(CountOutwardNormals(inverted->GetShadingSurface()),
    spherePoints,
    "AutoOrientNormals: shading normals point out");
  status.Equal(CountOutwardNormals(inverted->GetTopologySurface()),
    spherePoints,
    "AutoOrientNormals: topology normals point out");
}
}

void TestTriangleSoupWinding(toon_test::Status& status)
{
  // A triangle soup, as OBJ, PLY and STL files give: the sphere's triangles with three points
  // of their own each, every other one wound the other way. Only the merged topology surface
  // can make the winding consistent; the shading surface must wind each triangle as it does.
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(8);
  sphere->Update();
  vtkPolyData* source = sphere->GetOutput();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdList> ids;
  for (vtkIdType cell = 0; cell < source->GetNumberOfCells(); ++cell)
  {
    source->GetCellPoints(cell, ids);
    vtkIdType soup[3];
    for (vtkIdType k = 0; k < 3; ++k)
    {
      const vtkIdType from = ids->GetId(cell % 2 == 0 ? k : 2 - k);
      soup[k] = points->InsertNextPoint(source->GetPoint(from));
    }
    polys->InsertNextCell(3, soup);
  }
  vtkNew<vtkPolyData> input;
  input->SetPoints(points);
  input->SetPolys(polys);

  for (int autoOrient = 0; autoOrient < 2; ++autoOrient)
  {
    const std::string mode = autoOrient ? " (AutoOrientNormals)" : "";
    vtkNew<vtkToonSurfaceFilter> filter;
    filter->SetInputData(input);
    filter->SetAutoOrientNormals(autoOrient);
    filter->Update();
    vtkPolyData* shading = filter->GetShadingSurface();
    vtkPolyData* topology = filter->GetTopologySurface();
    const vtkIdType triangles = source->GetNumberOfCells();
    status.Equal(shading->GetNumberOfPoints(), 3 * triangles, "soup shading points" + mode);
    status.Equal(
      topology->GetNumberOfPoints(), source->GetNumberOfPoints(), "soup topology points" + mode);
    if (!status.Equal(shading->GetNumberOfCells(), triangles, "soup shading triangles" + mode) ||
      !status.Equal(topology->GetNumberOfCells(), triangles, "soup topology triangles" + mode))
    {
      continue;
    }
    vtkDataArray* normals = shading->GetPointData()->GetNormals();
    if (!status.Check(normals != nullptr, "soup shading normals" + mode))
    {
      continue;
    }
    vtkIdType agreeing = 0, outward = 0, normalsAlong = 0;
    for (vtkIdType cell = 0; cell < triangles; ++cell)
    {
      const std::array<double, 3> shaded = WindingNormal(shading, cell);
      const std::array<double, 3> merged = WindingNormal(topology, cell);
      agreeing += Dot(shaded, merged.data()) > 0.0 ? 1 : 0;
      double centre[3] = { 0.0, 0.0, 0.0 };
      shading->GetCellPoints(cell, ids);
      bool along = true;
      for (vtkIdType k = 0; k < 3; ++k)
      {
        double p[3], n[3];
        shading->GetPoint(ids->GetId(k), p);
        normals->GetTuple(ids->GetId(k), n);
        along = along && Dot(shaded, n) > 0.0;
        for (int c = 0; c < 3; ++c)
        {
          centre[c] += p[c] / 3.0;
        }
      }
      normalsAlong += along ? 1 : 0;
      outward += Dot(merged, centre) > 0.0 ? 1 : 0;
    }
    status.Equal(agreeing, triangles, "soup triangles wound alike on both surfaces" + mode);
    status.Equal(
      normalsAlong, triangles, "soup shading normals on the side their winding says" + mode);
    // The first triangle keeps its winding (outward) unless AutoOrientNormals decides: outward.
    status.Equal(outward, triangles, "soup topology winding consistent and outward" + mode);
  }
}

int TestToonSurfaceFilter(int, char*[])
{
  toon_test::Status status;
  TestCube(status);
  TestComputeNormalsOff(status);
  TestSphereSettings(status);
  TestTriangleSoupWinding(status);

  vtkNew<vtkToonSurfaceFilter> filter;
  std::ostringstream printed;
  filter->Print(printed);
  status.Check(
    printed.str().find("FeatureAngle: 30") != std::string::npos, "PrintSelf shows FeatureAngle");
  return status.Result();
}
