// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// The edge table's point and polygon ids are 32-bit (vtkTypeInt32Array) on an ordinary
// surface and vtkIdTypeArray when AddEdgeTable() is told to use wide ids, as it does by itself
// past 2^31 points or polygons. On closed, open, creased and non-manifold meshes both tables
// hold the same values (the -1 of a missing polygon included), VisitEdgeIds() hands each
// its own pointer type, and every reader of the table (the CPU silhouette extractor with mesh
// and smooth silhouettes, the edge segment filter, the silhouette line splitter) gives the
// same output from either. HasEdgeTable() takes a table a reader made of vtkIntArray, and
// refuses one whose two id arrays differ in type.
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTeapotSource.h"
#include "vtkToonCPUSilhouetteExtractor.h"
#include "vtkToonEdgeSegmentFilter.h"
#include "vtkToonSilhouetteLineSplitter.h"
#include "vtkToonTestUtilities.h"
#include "vtkToonTopologySurfaceFilter.h"
#include "vtkTypeInt32Array.h"

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace
{
using Table = vtkToonTopologySurfaceFilter;

using toontest::Check;

// Whether two arrays (of any types) hold the same values, tuple by tuple.
bool SameValues(vtkDataArray* a, vtkDataArray* b)
{
  if (!a || !b || a->GetNumberOfTuples() != b->GetNumberOfTuples() ||
    a->GetNumberOfComponents() != b->GetNumberOfComponents())
  {
    return false;
  }
  for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < a->GetNumberOfComponents(); ++c)
    {
      if (a->GetComponent(t, c) != b->GetComponent(t, c))
      {
        return false;
      }
    }
  }
  return true;
}

// Whether two outputs have the same points, cells and point and cell arrays.
bool SameOutput(vtkPolyData* a, vtkPolyData* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints() ||
    a->GetNumberOfCells() != b->GetNumberOfCells() ||
    (a->GetNumberOfPoints() > 0 && !SameValues(a->GetPoints()->GetData(), b->GetPoints()->GetData())))
  {
    return false;
  }
  if (a->GetLines()->GetNumberOfCells() > 0 &&
    (!SameValues(a->GetLines()->GetOffsetsArray(), b->GetLines()->GetOffsetsArray()) ||
      !SameValues(a->GetLines()->GetConnectivityArray(), b->GetLines()->GetConnectivityArray())))
  {
    return false;
  }
  using Attributes = std::pair<vtkDataSetAttributes*, vtkDataSetAttributes*>;
  for (const Attributes& data : { Attributes(a->GetPointData(), b->GetPointData()),
         Attributes(a->GetCellData(), b->GetCellData()) })
  {
    if (data.first->GetNumberOfArrays() != data.second->GetNumberOfArrays())
    {
      return false;
    }
    for (int i = 0; i < data.first->GetNumberOfArrays(); ++i)
    {
      vtkDataArray* array = data.first->GetArray(i);
      if (!array || !SameValues(array, data.second->GetArray(array->GetName())))
      {
        return false;
      }
    }
  }
  return true;
}

// The size of the ids VisitEdgeIds() hands over, 0 when it calls nothing.
size_t VisitedIdSize(vtkPolyData* surface)
{
  size_t size = 0;
  Table::VisitEdgeIds(surface,
    [&](const auto* pointIds, const auto* faceIds)
    {
      static_assert(sizeof(*pointIds) == sizeof(*faceIds), "one id type");
      size = sizeof(*pointIds);
    });
  return size;
}

// Three triangles on one edge (non-manifold) and a pair that runs the same way along theirs.
vtkSmartPointer<vtkPolyData> Fins()
{
  vtkNew<vtkPoints> points;
  const double coordinates[][3] = { { 0, 0, 0 }, { 0, 0, 1 }, { 1, 0, 0.5 }, { -1, 0.2, 0.5 },
    { 0, 1, 0.5 }, { 3, 0, 0 }, { 3, 1, 0 }, { 4, 0, 0 }, { 2, 0, 0.5 } };
  for (const auto& c : coordinates)
  {
    points->InsertNextPoint(c);
  }
  vtkNew<vtkCellArray> polys;
  for (const std::vector<vtkIdType>& c : std::vector<std::vector<vtkIdType>>{
         { 0, 2, 1 }, { 1, 3, 0 }, { 0, 4, 1 }, { 5, 6, 7 }, { 5, 6, 8 } })
  {
    polys->InsertNextCell(static_cast<vtkIdType>(c.size()), c.data());
  }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(points);
  surface->SetPolys(polys);
  return surface;
}

// The two tables of one topology surface: as the filter makes it, and with wide ids.
std::pair<vtkSmartPointer<vtkPolyData>, vtkSmartPointer<vtkPolyData>> BothTables(
  vtkPolyData* input)
{
  vtkNew<vtkToonTopologySurfaceFilter> topology;
  topology->SetInputData(input);
  topology->Update();
  auto narrow = vtkSmartPointer<vtkPolyData>::New();
  narrow->ShallowCopy(topology->GetOutput());
  auto wide = vtkSmartPointer<vtkPolyData>::New();
  wide->ShallowCopy(narrow);
  Table::AddEdgeTable(wide, true);
  return { narrow, wide };
}

// Every reader of the table gives the same output from either table.
bool SameReadings(vtkPolyData* narrow, vtkPolyData* wide, const std::string& name)
{
  bool ok = true;
  vtkNew<vtkCamera> camera;
  camera->SetPosition(2.0, 3.0, 6.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  for (bool smooth : { false, true })
  {
    vtkNew<vtkToonCPUSilhouetteExtractor> fromNarrow;
    vtkNew<vtkToonCPUSilhouetteExtractor> fromWide;
    vtkNew<vtkPolyData> narrowLines;
    vtkNew<vtkPolyData> wideLines;
    for (vtkToonCPUSilhouetteExtractor* extractor : { fromNarrow.Get(), fromWide.Get() })
    {
      extractor->SetCamera(camera);
      extractor->SetCreases(true);
      extractor->SetBorders(true);
      extractor->SetSmoothSilhouettes(smooth);
    }
    fromNarrow->Extract(narrow, narrowLines);
    fromWide->Extract(wide, wideLines);
    const std::string kind = smooth ? "smooth" : "mesh";
    ok &= Check(narrowLines->GetNumberOfLines() > 0 && SameOutput(narrowLines, wideLines),
      name + ": the " + kind + " silhouette extractor's lines (" +
        std::to_string(narrowLines->GetNumberOfLines()) + ") are the same from both tables");

    vtkNew<vtkToonSilhouetteLineSplitter> splitter;
    vtkNew<vtkPolyData> narrowSilhouettes, narrowOthers, wideSilhouettes, wideOthers;
    splitter->Split(narrowLines, narrow, narrowSilhouettes, narrowOthers);
    vtkNew<vtkToonSilhouetteLineSplitter> wideSplitter;
    wideSplitter->Split(wideLines, wide, wideSilhouettes, wideOthers);
    ok &= Check(SameOutput(narrowSilhouettes, wideSilhouettes) &&
        SameOutput(narrowOthers, wideOthers),
      name + ": the line splitter's outputs of the " + kind +
        " lines are the same from both tables");
  }
  vtkNew<vtkToonEdgeSegmentFilter> segments;
  segments->SetInputData(narrow);
  segments->Update();
  vtkNew<vtkPolyData> narrowSegments;
  narrowSegments->ShallowCopy(segments->GetOutput());
  segments->SetInputData(wide);
  segments->Update();
  ok &= Check(narrowSegments->GetNumberOfLines() > 0 &&
      SameOutput(narrowSegments, segments->GetOutput()),
    name + ": the edge segment filter's segments (" +
      std::to_string(narrowSegments->GetNumberOfLines()) + ") are the same from both tables");
  return ok;
}
}

int TestToonEdgeTableWidths(int, char*[])
{
  bool ok = true;
  std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>> meshes;
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(48);
    sphere->SetPhiResolution(32);
    sphere->Update();
    meshes.emplace_back("closed sphere", sphere->GetOutput());
    vtkNew<vtkSphereSource> open;
    open->SetThetaResolution(40);
    open->SetPhiResolution(30);
    open->SetEndTheta(250.0);
    open->Update();
    meshes.emplace_back("open sphere", open->GetOutput());
    vtkNew<vtkTeapotSource> teapot;
    teapot->Update();
    meshes.emplace_back("teapot", teapot->GetOutput());
    meshes.emplace_back("non-manifold and one-way fins", Fins());
  }

  for (const auto& mesh : meshes)
  {
    const std::string& name = mesh.first;
    auto tables = BothTables(mesh.second);
    vtkPolyData* narrow = tables.first;
    vtkPolyData* wide = tables.second;
    ok &= Check(Table::HasEdgeTable(narrow) && Table::HasEdgeTable(wide),
      name + ": both surfaces have a current edge table");
    vtkDataArray* narrowPoints = Table::GetEdgePoints(narrow);
    vtkDataArray* narrowFaces = Table::GetEdgeFaces(narrow);
    vtkDataArray* widePoints = Table::GetEdgePoints(wide);
    vtkDataArray* wideFaces = Table::GetEdgeFaces(wide);
    if (!Check(narrowPoints && narrowFaces && widePoints && wideFaces,
          name + ": both tables have their id arrays"))
    {
      ok = false;
      continue;
    }
    ok &= Check(vtkTypeInt32Array::SafeDownCast(narrowPoints) &&
        vtkTypeInt32Array::SafeDownCast(narrowFaces),
      name + ": an ordinary surface's id arrays are vtkTypeInt32Array");
    ok &= Check(vtkIdTypeArray::SafeDownCast(widePoints) && vtkIdTypeArray::SafeDownCast(wideFaces),
      name + ": with wide ids they are vtkIdTypeArray");
    ok &= Check(VisitedIdSize(narrow) == 4 && VisitedIdSize(wide) == sizeof(vtkIdType),
      name + ": VisitEdgeIds() hands over 32-bit ids, and vtkIdType ids");
    ok &= Check(narrowPoints->GetNumberOfTuples() > 0 && SameValues(narrowPoints, widePoints) &&
        SameValues(narrowFaces, wideFaces) &&
        SameValues(Table::GetEdgeFlags(narrow), Table::GetEdgeFlags(wide)),
      name + ": the tables' " + std::to_string(narrowPoints->GetNumberOfTuples()) +
        " edges have the same points, polygons and flags");
    if (name != "closed sphere")
    {
      const double left = narrowFaces->GetRange(0)[0];
      const double right = narrowFaces->GetRange(1)[0];
      ok &= Check(std::min(left, right) == -1.0,
        name + ": the 32-bit table holds -1 for a missing polygon");
    }
    ok &= SameReadings(narrow, wide, name);
  }

  // A table read back by a reader: vtkIntArray, not vtkTypeInt32Array, is still a table.
  auto tables = BothTables(meshes[0].second);
  vtkPolyData* surface = tables.first;
  vtkFieldData* field = surface->GetFieldData();
  for (const char* name : { Table::GetEdgePointsArrayName(), Table::GetEdgeFacesArrayName() })
  {
    vtkNew<vtkIntArray> read;
    read->DeepCopy(field->GetArray(name));
    read->SetName(name);
    field->RemoveArray(name);
    field->AddArray(read);
  }
  ok &= Check(Table::HasEdgeTable(surface) && VisitedIdSize(surface) == 4,
    "a table whose id arrays are vtkIntArray is current, and visited as 32-bit ids");

  // Id arrays of two types are no table.
  field->RemoveArray(Table::GetEdgeFacesArrayName());
  field->AddArray(tables.second->GetFieldData()->GetArray(Table::GetEdgeFacesArrayName()));
  ok &= Check(!Table::HasEdgeTable(surface) && !Table::GetEdgePoints(surface) &&
      VisitedIdSize(surface) == 0,
    "a table with 32-bit points and 64-bit polygons is not current, and not visited");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
