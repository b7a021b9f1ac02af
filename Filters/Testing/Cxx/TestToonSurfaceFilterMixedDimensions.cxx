// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkToonSurfaceFilter on finite-element grids that hold cells of several dimensions, as a
// mesher's export does: volume cells, the triangles or quads of their boundary (points in
// another order and winding), interfaces between materials, shells, lines and vertices.
// The checks, in words:
// - a grid with boundary faces stored as 2D cells gives the same surfaces (points, triangles)
//   as the grid of volume cells alone, where plain vtkDataSetSurfaceFilter gives every
//   boundary face twice; the topology surface is closed and has no non-manifold edge;
// - the boundary triangles take the 2D cells' data (BoundaryId), the volume data (Material)
//   stays too;
// - an interface stored between two materials does not appear: no BoundaryId 10 triangle;
// - a shell next to a volume is kept, with its border;
// - lines and vertices are left out of both surfaces;
// - quadratic triangles on a quadratic tetrahedron's faces go (its tessellated faces stay);
// - the same holds after writing the grid to .vtu and legacy .vtk and reading it back;
// - vtkToonRemoveDuplicateFaces drops the copies of a face (any winding), and the surface
//   filter on poly data holding a surface twice gives it once.

#include "ToonFiltersTestSupport.h"
#include "vtkToonFiniteElementGrids.h"
#include "vtkToonRemoveDuplicateFaces.h"
#include "vtkToonSurfaceFilter.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkFeatureEdges.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridReader.h"
#include "vtkUnstructuredGridWriter.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <string>

namespace
{
using toonfem::Cells;

vtkIdType CountEdges(vtkPolyData* surface, bool boundary, bool nonManifold)
{
  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputData(surface);
  edges->SetBoundaryEdges(boundary);
  edges->SetNonManifoldEdges(nonManifold);
  edges->FeatureEdgesOff();
  edges->ManifoldEdgesOff();
  edges->Update();
  return edges->GetOutput()->GetNumberOfLines();
}

/// What the tests compare between a grid and its reference.
struct Surfaces
{
  vtkIdType ShadingTriangles = 0;
  vtkIdType TopologyTriangles = 0;
  vtkIdType TopologyPoints = 0;
  vtkIdType Others = 0; // vertices, lines and strips in either output
  vtkIdType NonManifoldEdges = 0;
  vtkIdType BorderEdges = 0;
  vtkSmartPointer<vtkPolyData> Topology;
};

Surfaces Run(vtkDataObject* input)
{
  vtkNew<vtkToonSurfaceFilter> filter;
  filter->SetInputData(input);
  filter->Update();
  Surfaces s;
  vtkPolyData* shading = filter->GetShadingSurface();
  vtkPolyData* topology = filter->GetTopologySurface();
  s.ShadingTriangles = shading->GetNumberOfPolys();
  s.TopologyTriangles = topology->GetNumberOfPolys();
  s.TopologyPoints = topology->GetNumberOfPoints();
  s.Others = shading->GetNumberOfCells() - shading->GetNumberOfPolys() +
    topology->GetNumberOfCells() - topology->GetNumberOfPolys();
  s.NonManifoldEdges = CountEdges(topology, false, true);
  s.BorderEdges = CountEdges(topology, true, false);
  s.Topology = topology;
  return s;
}

void CheckSame(toon_test::Status& status,
  const Surfaces& got,
  const Surfaces& reference,
  const std::string& name)
{
  status.Equal(got.ShadingTriangles, reference.ShadingTriangles, name + ": shading triangles");
  status.Equal(got.TopologyTriangles, reference.TopologyTriangles, name + ": topology triangles");
  status.Equal(got.TopologyPoints, reference.TopologyPoints, name + ": topology points");
  status.Equal(got.Others, 0, name + ": vertices, lines and strips in the outputs");
  status.Equal(got.NonManifoldEdges, 0, name + ": non-manifold edges of the topology surface");
  status.Equal(got.BorderEdges, reference.BorderEdges, name + ": border edges");
}

/// Triangles of surface whose BoundaryId is value (or, with value < 0, is not 0).
vtkIdType CountBoundaryId(vtkPolyData* surface, int value)
{
  auto ids = vtkIntArray::SafeDownCast(surface->GetCellData()->GetArray("BoundaryId"));
  if (!ids)
  {
    return -1;
  }
  vtkIdType count = 0;
  for (vtkIdType i = 0; i < ids->GetNumberOfValues(); ++i)
  {
    count += (value < 0 ? ids->GetValue(i) != 0 : ids->GetValue(i) == value) ? 1 : 0;
  }
  return count;
}

/// Volume cells, boundary faces, interface faces, lines and vertices: a mesher's export.
vtkSmartPointer<vtkUnstructuredGrid> MakeExport(Cells cells)
{
  auto grid = toonfem::MakeBlock(cells);
  toonfem::AddFaceCells(grid, true, true);
  toonfem::AddCurvesAndCorners(grid);
  return grid;
}

void TestBlocks(toon_test::Status& status)
{
  // 4 x 3 x 3 cubes: 2 (12 + 12 + 9) = 66 boundary squares, 132 triangles, and
  // 5 x 4 x 4 - 3 x 2 x 2 = 68 boundary points.
  for (Cells cells :
    { Cells::Tetrahedra, Cells::Hexahedra, Cells::Wedges, Cells::HexahedraAndWedges })
  {
    const std::string name = cells == Cells::Tetrahedra ? "tetrahedra"
      : cells == Cells::Hexahedra                       ? "hexahedra"
      : cells == Cells::Wedges                          ? "wedges"
                                                        : "hexahedra and wedges";
    auto volume = toonfem::MakeBlock(cells);
    const Surfaces reference = Run(volume);
    status.Equal(reference.TopologyTriangles, 132, name + " alone: topology triangles");
    status.Equal(reference.TopologyPoints, 68, name + " alone: topology points");

    auto grid = MakeExport(cells);
    vtkNew<vtkDataSetSurfaceFilter> plain;
    plain->SetInputData(volume);
    plain->Update();
    const vtkIdType plainVolume = plain->GetOutput()->GetNumberOfPolys();
    plain->SetInputData(grid);
    plain->Update();
    status.Check(plain->GetOutput()->GetNumberOfPolys() >= 2 * plainVolume,
      name + ": plain vtkDataSetSurfaceFilter keeps the boundary faces twice (the case at hand)");

    const Surfaces got = Run(grid);
    CheckSame(status, got, reference, name + " with boundary, interface, lines and vertices");
    status.Equal(CountBoundaryId(got.Topology, -1),
      got.TopologyTriangles,
      name + ": every boundary triangle has the 2D cell's BoundaryId");
    status.Equal(CountBoundaryId(got.Topology, 10), 0, name + ": no interface triangle");
    status.Check(got.Topology->GetCellData()->GetArray("Material") != nullptr,
      name + ": the Material array passes too");
  }
}

void TestInterfaceOnly(toon_test::Status& status)
{
  // Only the interface, no boundary copies: the interface must not become a surface.
  auto grid = toonfem::MakeBlock(Cells::Tetrahedra);
  const Surfaces reference = Run(grid);
  const vtkIdType added = toonfem::AddFaceCells(grid, false, true);
  status.Equal(added, 2 * 3 * 3, "the interface of 3 x 3 squares is 18 triangles");
  const Surfaces got = Run(grid);
  CheckSame(status, got, reference, "tetrahedra with an interface");
  status.Equal(CountBoundaryId(got.Topology, 10), 0, "interface: no interface triangle");
}

void TestShell(toon_test::Status& status)
{
  // A 2 x 2 plate of quads beside the block: kept, 8 triangles, an 8-edge border.
  auto grid = toonfem::MakeBlock(Cells::Tetrahedra);
  const Surfaces volume = Run(grid);
  toonfem::AddFaceCells(grid, true, false);
  toonfem::AddShell(grid, 6.0, 2);
  const Surfaces got = Run(grid);
  status.Equal(got.TopologyTriangles, volume.TopologyTriangles + 8, "shell: 8 more triangles");
  status.Equal(got.ShadingTriangles, volume.ShadingTriangles + 8, "shell: 8 more to shade");
  status.Equal(got.TopologyPoints, volume.TopologyPoints + 9, "shell: its 9 points");
  status.Equal(got.BorderEdges, 8, "shell: its border of 8 edges");
  status.Equal(got.NonManifoldEdges, 0, "shell: no non-manifold edge");
  status.Equal(CountBoundaryId(got.Topology, 40), 8, "shell: its triangles keep their data");
}

void TestLinesAndVertices(toon_test::Status& status)
{
  auto grid = toonfem::MakeBlock(Cells::Hexahedra);
  const Surfaces reference = Run(grid);
  const vtkIdType added = toonfem::AddCurvesAndCorners(grid);
  status.Equal(added, 4 * 4 + 8, "4 edges of 4 segments and 8 corners");
  CheckSame(status, Run(grid), reference, "hexahedra with lines and vertices");
}

void TestNonlinear(toon_test::Status& status)
{
  // One quadratic tetrahedron, and the same with its four faces as quadratic triangles: the
  // copies go and the tetrahedron's tessellated faces stay.
  auto volume = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  const double corners[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  for (const auto& p : corners)
  {
    points->InsertNextPoint(p);
  }
  // Edge midpoints in vtkQuadraticTetra's order: (0,1) (1,2) (2,0) (0,3) (1,3) (2,3).
  const int edges[6][2] = { { 0, 1 }, { 1, 2 }, { 2, 0 }, { 0, 3 }, { 1, 3 }, { 2, 3 } };
  for (const auto& e : edges)
  {
    points->InsertNextPoint(0.5 * (corners[e[0]][0] + corners[e[1]][0]),
      0.5 * (corners[e[0]][1] + corners[e[1]][1]),
      0.5 * (corners[e[0]][2] + corners[e[1]][2]));
  }
  volume->SetPoints(points);
  const vtkIdType tet[10] = { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9 };
  volume->InsertNextCell(VTK_QUADRATIC_TETRA, 10, tet);
  const Surfaces reference = Run(volume);

  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->DeepCopy(volume);
  vtkNew<vtkGenericCell> cell;
  volume->GetCell(0, cell);
  for (int f = 0; f < cell->GetNumberOfFaces(); ++f)
  {
    vtkIdList* ids = cell->GetFace(f)->GetPointIds();
    grid->InsertNextCell(VTK_QUADRATIC_TRIANGLE, ids->GetNumberOfIds(), ids->GetPointer(0));
  }
  status.Equal(grid->GetNumberOfCells(), 5, "quadratic: a tetrahedron and its 4 faces");
  const Surfaces got = Run(grid);
  status.Check(reference.TopologyTriangles >= 4, "quadratic: the tetrahedron alone has a surface");
  CheckSame(status, got, reference, "quadratic tetrahedron with quadratic boundary triangles");
}

void TestFiles(toon_test::Status& status, const std::string& directory)
{
  auto volume = toonfem::MakeBlock(Cells::Tetrahedra);
  const Surfaces reference = Run(volume);
  auto grid = MakeExport(Cells::Tetrahedra);

  const std::string vtu = directory + "/TestToonSurfaceFilterMixedDimensions.vtu";
  vtkNew<vtkXMLUnstructuredGridWriter> xmlWriter;
  xmlWriter->SetInputData(grid);
  xmlWriter->SetFileName(vtu.c_str());
  status.Check(xmlWriter->Write() == 1, "the .vtu file is written");
  vtkNew<vtkXMLUnstructuredGridReader> xmlReader;
  xmlReader->SetFileName(vtu.c_str());
  xmlReader->Update();
  status.Equal(xmlReader->GetOutput()->GetNumberOfCells(), grid->GetNumberOfCells(), ".vtu cells");
  const Surfaces fromVtu = Run(xmlReader->GetOutput());
  CheckSame(status, fromVtu, reference, ".vtu file");
  status.Equal(CountBoundaryId(fromVtu.Topology, -1), fromVtu.TopologyTriangles, ".vtu data");

  const std::string vtk = directory + "/TestToonSurfaceFilterMixedDimensions.vtk";
  vtkNew<vtkUnstructuredGridWriter> legacyWriter;
  legacyWriter->SetInputData(grid);
  legacyWriter->SetFileName(vtk.c_str());
  status.Check(legacyWriter->Write() == 1, "the legacy .vtk file is written");
  vtkNew<vtkUnstructuredGridReader> legacyReader;
  legacyReader->SetFileName(vtk.c_str());
  legacyReader->Update();
  status.Equal(
    legacyReader->GetOutput()->GetNumberOfCells(), grid->GetNumberOfCells(), ".vtk cells");
  const Surfaces fromVtk = Run(legacyReader->GetOutput());
  CheckSame(status, fromVtk, reference, "legacy .vtk file");
  status.Equal(CountBoundaryId(fromVtk.Topology, -1), fromVtk.TopologyTriangles, ".vtk data");
}

void TestDuplicatePolyData(toon_test::Status& status)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(9);
  sphere->Update();
  vtkPolyData* once = sphere->GetOutput();
  const vtkIdType triangles = once->GetNumberOfPolys();

  // The same triangles again on the same points, turned and reversed.
  vtkNew<vtkCellArray> polys;
  polys->DeepCopy(once->GetPolys());
  vtkNew<vtkIdList> ids;
  for (vtkIdType i = 0; i < triangles; ++i)
  {
    once->GetPolys()->GetCellAtId(i, ids);
    const vtkIdType turned[3] = { ids->GetId(1), ids->GetId(0), ids->GetId(2) };
    polys->InsertNextCell(3, turned);
  }
  vtkNew<vtkPolyData> twice;
  twice->SetPoints(once->GetPoints());
  twice->SetPolys(polys);
  vtkNew<vtkIntArray> index;
  index->SetName("Copy");
  index->SetNumberOfTuples(2 * triangles);
  for (vtkIdType i = 0; i < 2 * triangles; ++i)
  {
    index->SetValue(i, i < triangles ? 1 : 2);
  }
  twice->GetCellData()->AddArray(index);

  vtkNew<vtkToonRemoveDuplicateFaces> unique;
  unique->SetInputData(twice);
  unique->Update();
  status.Equal(unique->GetNumberOfRemovedFaces(), triangles, "duplicates: one copy removed");
  status.Equal(unique->GetOutput()->GetNumberOfPolys(), triangles, "duplicates: triangles left");
  auto copies = vtkIntArray::SafeDownCast(unique->GetOutput()->GetCellData()->GetArray("Copy"));
  status.Check(copies && copies->GetNumberOfValues() == triangles && copies->GetRange()[1] == 1,
    "duplicates: the first copy's cell data is kept");
  unique->SetInputData(once);
  unique->Update();
  status.Equal(unique->GetNumberOfRemovedFaces(), 0, "no duplicates: nothing removed");
  status.Check(unique->GetOutput()->GetPolys() == once->GetPolys(),
    "no duplicates: the cells are shared, not copied");

  // A surface appended to itself, with points of its own: the merge makes the copies
  // duplicates, and the filter keeps one.
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(once);
  append->AddInputData(once);
  append->Update();
  const Surfaces single = Run(once);
  const Surfaces doubled = Run(append->GetOutput());
  status.Equal(doubled.TopologyTriangles, single.TopologyTriangles, "appended twice: topology");
  status.Equal(doubled.ShadingTriangles, single.ShadingTriangles, "appended twice: shading");
  status.Equal(doubled.NonManifoldEdges, 0, "appended twice: no non-manifold edge");
}
}

int TestToonSurfaceFilterMixedDimensions(int argc, char* argv[])
{
  toon_test::Status status;
  TestBlocks(status);
  TestInterfaceOnly(status);
  TestShell(status);
  TestLinesAndVertices(status);
  TestNonlinear(status);
  TestFiles(status, toon_test::TemporaryDirectory(argc, argv));
  TestDuplicatePolyData(status);
  return status.Result();
}
