// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkToonSurfaceFilter on every kind of data set: images and grids give their closed outer
// surface with the data arrays passed through; points, lines and empty data give defined
// outputs; inputs that are not data sets are refused with an error naming their type.

#include "ToonFiltersTestSupport.h"
#include "vtkToonSurfaceFilter.h"

#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFeatureEdges.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkLineSource.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSource.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRTAnalyticSource.h"
#include "vtkRectilinearGrid.h"
#include "vtkStructuredGrid.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

namespace
{
vtkIdType CountBoundaryEdges(vtkPolyData* surface)
{
  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputData(surface);
  edges->BoundaryEdgesOn();
  edges->NonManifoldEdgesOff();
  edges->FeatureEdgesOff();
  edges->ManifoldEdgesOff();
  edges->Update();
  return edges->GetOutput()->GetNumberOfLines();
}

/**
 * Checks the counts both outputs must have for a closed grid surface.
 */
void CheckClosedSurface(toon_test::Status& status,
  vtkToonSurfaceFilter* filter,
  const std::string& name,
  vtkIdType surfacePoints,
  vtkIdType triangles)
{
  vtkPolyData* shading = filter->GetShadingSurface();
  vtkPolyData* topology = filter->GetTopologySurface();
  status.Equal(topology->GetNumberOfPoints(), surfacePoints, name + " topology points");
  status.Equal(topology->GetNumberOfPolys(), triangles, name + " topology triangles");
  status.Equal(shading->GetNumberOfPolys(), triangles, name + " shading triangles");
  status.Equal(CountBoundaryEdges(topology), 0, name + " topology boundary edges");
  status.Check(shading->GetPointData()->GetNormals() != nullptr, name + " shading normals");
  status.Check(topology->GetPointData()->GetNormals() != nullptr, name + " topology normals");
}

void TestImage(toon_test::Status& status)
{
  // 5 x 5 x 5 points: 98 on the outside, 6 faces of 4 x 4 quads = 192 triangles.
  vtkNew<vtkRTAnalyticSource> wavelet;
  wavelet->SetWholeExtent(-2, 2, -2, 2, -2, 2);
  wavelet->Update();
  // The value range over the points on the outside of the extent, computed from the image.
  vtkImageData* waveletImage = wavelet->GetOutput();
  vtkDataArray* waveletData = waveletImage->GetPointData()->GetArray("RTData");
  double expectedRange[2] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MIN };
  for (vtkIdType id = 0; id < waveletImage->GetNumberOfPoints(); ++id)
  {
    double p[3];
    waveletImage->GetPoint(id, p);
    if (std::abs(p[0]) == 2.0 || std::abs(p[1]) == 2.0 || std::abs(p[2]) == 2.0)
    {
      expectedRange[0] = std::min(expectedRange[0], waveletData->GetComponent(id, 0));
      expectedRange[1] = std::max(expectedRange[1], waveletData->GetComponent(id, 0));
    }
  }

  vtkNew<vtkToonSurfaceFilter> filter;
  filter->SetInputConnection(wavelet->GetOutputPort());
  filter->Update();
  CheckClosedSurface(status, filter, "wavelet", 98, 192);
  for (vtkPolyData* surface : { filter->GetShadingSurface(), filter->GetTopologySurface() })
  {
    vtkDataArray* rt = surface->GetPointData()->GetArray("RTData");
    if (status.Check(rt != nullptr, "wavelet RTData passes through"))
    {
      status.Equal(rt->GetNumberOfTuples(), surface->GetNumberOfPoints(), "RTData tuples");
      double range[2];
      rt->GetRange(range);
      status.Near(range[0], expectedRange[0], 1e-3, "surface RTData minimum");
      status.Near(range[1], expectedRange[1], 1e-3, "surface RTData maximum");
    }
  }

  // 3 x 3 x 3 image with the point id as data: 26 surface points, the centre (13) is inside.
  vtkNew<vtkImageData> image;
  image->SetDimensions(3, 3, 3);
  image->SetSpacing(0.5, 1.0, 2.0);
  vtkNew<vtkIntArray> index;
  index->SetName("Index");
  index->SetNumberOfTuples(27);
  for (int i = 0; i < 27; ++i)
  {
    index->SetValue(i, i);
  }
  image->GetPointData()->SetScalars(index);
  vtkNew<vtkDoubleArray> cellValue;
  cellValue->SetName("CellValue");
  cellValue->SetNumberOfTuples(8);
  for (int i = 0; i < 8; ++i)
  {
    cellValue->SetValue(i, 10.0 + i);
  }
  image->GetCellData()->AddArray(cellValue);
  filter->SetInputData(image);
  filter->Update();
  CheckClosedSurface(status, filter, "3x3x3 image", 26, 48);
  vtkDataArray* passed = filter->GetTopologySurface()->GetPointData()->GetArray("Index");
  if (status.Check(passed != nullptr, "image point array Index passes through"))
  {
    std::set<int> values;
    for (vtkIdType i = 0; i < passed->GetNumberOfTuples(); ++i)
    {
      values.insert(static_cast<int>(passed->GetComponent(i, 0)));
    }
    status.Equal(values.size(), 26u, "distinct Index values on the surface");
    status.Check(values.count(13) == 0, "the centre point is not on the surface");
    status.Equal(*values.rbegin(), 26, "largest Index on the surface");
  }
  vtkDataArray* cells = filter->GetShadingSurface()->GetCellData()->GetArray("CellValue");
  if (status.Check(cells != nullptr, "image cell array CellValue passes through"))
  {
    double range[2];
    cells->GetRange(range);
    status.Near(range[0], 10.0, 0.0, "CellValue minimum");
    status.Near(range[1], 17.0, 0.0, "CellValue maximum");
  }
}

void TestUnstructuredGrid(toon_test::Status& status)
{
  // Two unit hexahedra side by side along x: 12 points, 10 outer quads, 20 triangles.
  vtkNew<vtkPoints> points;
  for (int z = 0; z < 2; ++z)
  {
    for (int y = 0; y < 2; ++y)
    {
      for (int x = 0; x < 3; ++x)
      {
        points->InsertNextPoint(x, y, z);
      }
    }
  }
  auto id = [](int x, int y, int z) { return static_cast<vtkIdType>(x + 3 * y + 6 * z); };
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  for (int x = 0; x < 2; ++x)
  {
    const vtkIdType hex[8] = { id(x, 0, 0),
      id(x + 1, 0, 0),
      id(x + 1, 1, 0),
      id(x, 1, 0),
      id(x, 0, 1),
      id(x + 1, 0, 1),
      id(x + 1, 1, 1),
      id(x, 1, 1) };
    grid->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
  }
  vtkNew<vtkIntArray> material;
  material->SetName("Material");
  material->InsertNextValue(7);
  material->InsertNextValue(9);
  grid->GetCellData()->AddArray(material);

  vtkNew<vtkToonSurfaceFilter> filter;
  filter->SetInputData(grid);
  filter->Update();
  CheckClosedSurface(status, filter, "two hexahedra", 12, 20);
  vtkDataArray* passed = filter->GetShadingSurface()->GetCellData()->GetArray("Material");
  if (status.Check(passed != nullptr, "hexahedra cell array Material passes through"))
  {
    int sevens = 0, nines = 0;
    for (vtkIdType i = 0; i < passed->GetNumberOfTuples(); ++i)
    {
      const int value = static_cast<int>(passed->GetComponent(i, 0));
      sevens += value == 7 ? 1 : 0;
      nines += value == 9 ? 1 : 0;
    }
    status.Equal(sevens, 10, "triangles of the first hexahedron");
    status.Equal(nines, 10, "triangles of the second hexahedron");
  }
  // The shading surface splits at the box's edges (90 degrees) but not between the two
  // coplanar quads of each long side: 4 sides of 6 points and 2 ends of 4.
  status.Equal(filter->GetShadingSurface()->GetNumberOfPoints(), 32, "hexahedra shading points");
}

void TestStructuredAndRectilinear(toon_test::Status& status)
{
  // Structured grid of 3 x 2 x 2 points, sheared: the same two cells as above.
  vtkNew<vtkStructuredGrid> structured;
  structured->SetDimensions(3, 2, 2);
  vtkNew<vtkPoints> points;
  for (int z = 0; z < 2; ++z)
  {
    for (int y = 0; y < 2; ++y)
    {
      for (int x = 0; x < 3; ++x)
      {
        points->InsertNextPoint(x + 0.25 * y, y, z);
      }
    }
  }
  structured->SetPoints(points);
  vtkNew<vtkFloatArray> height;
  height->SetName("Height");
  for (vtkIdType i = 0; i < 12; ++i)
  {
    height->InsertNextValue(static_cast<float>(points->GetPoint(i)[2]));
  }
  structured->GetPointData()->AddArray(height);
  vtkNew<vtkToonSurfaceFilter> filter;
  filter->SetInputData(structured);
  filter->Update();
  CheckClosedSurface(status, filter, "structured grid", 12, 20);
  status.Check(filter->GetShadingSurface()->GetPointData()->GetArray("Height") != nullptr,
    "structured grid point array passes through");

  // Rectilinear grid of 3 x 3 x 2 points: every point is on the surface; 16 quads.
  vtkNew<vtkRectilinearGrid> rectilinear;
  rectilinear->SetDimensions(3, 3, 2);
  vtkNew<vtkDoubleArray> xs, ys, zs;
  for (double v : { 0.0, 1.0, 3.0 })
  {
    xs->InsertNextValue(v);
    ys->InsertNextValue(2.0 * v);
  }
  zs->InsertNextValue(0.0);
  zs->InsertNextValue(0.5);
  rectilinear->SetXCoordinates(xs);
  rectilinear->SetYCoordinates(ys);
  rectilinear->SetZCoordinates(zs);
  filter->SetInputData(rectilinear);
  filter->Update();
  CheckClosedSurface(status, filter, "rectilinear grid", 18, 32);
  double bounds[6];
  filter->GetTopologySurface()->GetBounds(bounds);
  status.Near(bounds[1], 3.0, 0.0, "rectilinear surface x maximum");
  status.Near(bounds[3], 6.0, 0.0, "rectilinear surface y maximum");
}

void TestPointsLinesAndEmpty(toon_test::Status& status)
{
  vtkNew<vtkPointSource> cloud;
  cloud->SetNumberOfPoints(50);
  vtkNew<vtkToonSurfaceFilter> filter;
  filter->SetInputConnection(cloud->GetOutputPort());
  filter->Update();
  for (vtkPolyData* surface : { filter->GetShadingSurface(), filter->GetTopologySurface() })
  {
    status.Equal(surface->GetNumberOfPoints(), 50, "point cloud points");
    status.Equal(surface->GetNumberOfVerts(), 50, "point cloud vertices (one per point)");
    status.Equal(surface->GetNumberOfPolys(), 0, "point cloud triangles");
  }

  vtkNew<vtkLineSource> line;
  line->SetResolution(4);
  filter->SetInputConnection(line->GetOutputPort());
  filter->Update();
  for (vtkPolyData* surface : { filter->GetShadingSurface(), filter->GetTopologySurface() })
  {
    status.Equal(surface->GetNumberOfPoints(), 5, "line points");
    status.Equal(surface->GetNumberOfLines(), 4, "line segments");
    status.Equal(surface->GetNumberOfPolys(), 0, "line triangles");
  }

  vtkNew<vtkTest::ErrorObserver> errors;
  vtkNew<vtkPolyData> empty;
  filter->SetInputData(empty);
  filter->AddObserver(vtkCommand::ErrorEvent, errors);
  filter->AddObserver(vtkCommand::WarningEvent, errors);
  filter->Update();
  status.Check(!errors->GetError() && !errors->GetWarning(), "empty input: no error");
  for (vtkPolyData* surface : { filter->GetShadingSurface(), filter->GetTopologySurface() })
  {
    status.Equal(surface->GetNumberOfPoints(), 0, "empty input: no points");
    status.Equal(surface->GetNumberOfCells(), 0, "empty input: no cells");
  }

  vtkNew<vtkImageData> emptyImage;
  filter->SetInputData(emptyImage);
  filter->Update();
  status.Check(!errors->GetError(), "empty image: no error");
  status.Equal(filter->GetShadingSurface()->GetNumberOfPoints(), 0, "empty image: no points");
}

void TestRefusedInputs(toon_test::Status& status)
{
  vtkNew<vtkToonSurfaceFilter> filter;
  vtkNew<vtkTest::ErrorObserver> errors;
  vtkNew<vtkTest::ErrorObserver> executiveErrors;
  filter->AddObserver(vtkCommand::ErrorEvent, errors);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, executiveErrors);

  vtkNew<vtkTable> table;
  filter->SetInputData(table);
  const int ok = filter->GetExecutive()->Update();
  status.Equal(ok, 0, "table input: the update fails");
  status.Equal(errors->CheckErrorMessage("Cannot make a surface from a vtkTable"),
    0,
    "table input: error names the type");
  status.Equal(filter->GetShadingSurface()->GetNumberOfPoints(), 0, "table input: empty output");
  executiveErrors->Clear();

  // No input connection at all.
  vtkNew<vtkToonSurfaceFilter> unconnected;
  vtkNew<vtkTest::ErrorObserver> pipelineErrors;
  unconnected->AddObserver(vtkCommand::ErrorEvent, pipelineErrors);
  unconnected->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, pipelineErrors);
  unconnected->Update();
  status.Check(pipelineErrors->GetError(), "missing input: an error");
  status.Equal(pipelineErrors->CheckErrorMessage("Input port 0"),
    0,
    "missing input: the error is about input port 0");
}
}

int TestToonSurfaceFilterInputs(int, char*[])
{
  toon_test::Status status;
  TestImage(status);
  TestUnstructuredGrid(status);
  TestStructuredAndRectilinear(status);
  TestPointsLinesAndEmpty(status);
  TestRefusedInputs(status);
  return status.Result();
}
