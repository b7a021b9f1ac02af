// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkOFFReader on well-formed files: plain OFF, colours per vertex and per face, normals,
// comments and blank lines, counts on the header line, quads, CRLF line ends, CanReadFile.

#include "ToonFiltersTestSupport.h"
#include "vtkOFFReader.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <sstream>
#include <string>

namespace
{
/**
 * Reads path and fails the test on any error.
 */
vtkSmartPointer<vtkPolyData> Read(toon_test::Status& status, const std::string& path)
{
  vtkNew<vtkOFFReader> reader;
  vtkNew<vtkTest::ErrorObserver> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName(path.c_str());
  reader->Update();
  status.Check(!errors->GetError(), path + " reads without error: " + errors->GetErrorMessage());
  return reader->GetOutput();
}

std::string Colour(vtkDataArray* colors, vtkIdType i)
{
  std::ostringstream text;
  for (int k = 0; k < colors->GetNumberOfComponents(); ++k)
  {
    text << (k ? " " : "") << colors->GetComponent(i, k);
  }
  return text.str();
}

std::string CellPoints(vtkPolyData* mesh, vtkIdType cell)
{
  vtkNew<vtkIdList> ids;
  mesh->GetCellPoints(cell, ids);
  std::ostringstream text;
  for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
  {
    text << (i ? " " : "") << ids->GetId(i);
  }
  return text.str();
}

void TestTetrahedron(toon_test::Status& status, const std::string& directory)
{
  const std::string path = toon_test::WriteFile(directory,
    "tetrahedron.off",
    "OFF\n"
    "4 4 6\n"
    "0 0 0\n"
    "1 0 0\n"
    "0 1 0\n"
    "0 0 1.5\n"
    "3 0 2 1\n"
    "3 0 1 3\n"
    "3 1 2 3\n"
    "3 0 3 2\n");
  status.Equal(vtkOFFReader::CanReadFile(path.c_str()), 1, "CanReadFile(tetrahedron.off)");
  auto mesh = Read(status, path);
  status.Equal(mesh->GetNumberOfPoints(), 4, "tetrahedron points");
  status.Equal(mesh->GetNumberOfPolys(), 4, "tetrahedron faces");
  status.Equal(CellPoints(mesh, 2), std::string("1 2 3"), "tetrahedron face 2");
  double p[3];
  mesh->GetPoint(3, p);
  status.Near(p[2], 1.5, 0.0, "tetrahedron vertex 3 z");
  status.Check(mesh->GetPointData()->GetArray("Colors") == nullptr, "OFF: no point colours");
  status.Check(mesh->GetCellData()->GetArray("Colors") == nullptr, "OFF: no face colours");
  status.Check(mesh->GetPointData()->GetNormals() == nullptr, "OFF: no normals");
}

void TestVertexColours(toon_test::Status& status, const std::string& directory)
{
  // Integer colours 0-255 on two vertices, float colours 0-1 on the others, one with alpha.
  const std::string path = toon_test::WriteFile(directory,
    "colours.coff",
    "COFF\n"
    "4 2 0\n"
    "0 0 0 255 0 0\n"
    "1 0 0 0 128 0\n"
    "1 1 0 0.0 0.0 1.0\n"
    "0 1 0 1.0 1.0 1.0 0.5\n"
    "3 0 1 2\n"
    "3 0 2 3\n");
  auto mesh = Read(status, path);
  status.Equal(mesh->GetNumberOfPoints(), 4, "COFF points");
  auto colors = vtkUnsignedCharArray::SafeDownCast(mesh->GetPointData()->GetArray("Colors"));
  if (status.Check(colors != nullptr, "COFF: unsigned char point array Colors"))
  {
    status.Equal(colors->GetNumberOfComponents(), 4, "COFF colours have alpha (one vertex has)");
    status.Equal(Colour(colors, 0), std::string("255 0 0 255"), "COFF vertex 0 colour");
    status.Equal(Colour(colors, 1), std::string("0 128 0 255"), "COFF vertex 1 colour");
    status.Equal(Colour(colors, 2), std::string("0 0 255 255"), "COFF vertex 2 colour (floats)");
    status.Equal(Colour(colors, 3), std::string("255 255 255 128"), "COFF vertex 3 colour");
  }

  const std::string rgbPath = toon_test::WriteFile(directory,
    "colours3.coff",
    "COFF 3 1 0\n"
    "0 0 0 10 20 30\n"
    "1 0 0 40 50 60\n"
    "0 1 0 70 80 90\n"
    "3 0 1 2\n");
  auto rgb = Read(status, rgbPath);
  vtkDataArray* rgbColors = rgb->GetPointData()->GetArray("Colors");
  if (status.Check(rgbColors != nullptr, "COFF rgb: Colors"))
  {
    status.Equal(rgbColors->GetNumberOfComponents(), 3, "COFF without alpha: 3 components");
    status.Equal(Colour(rgbColors, 2), std::string("70 80 90"), "COFF rgb vertex 2 colour");
  }
}

void TestFaceColours(toon_test::Status& status, const std::string& directory)
{
  // A quad and two triangles; the second face has no colour, the third has alpha.
  const std::string path = toon_test::WriteFile(directory,
    "faces.off",
    "OFF\n"
    "5 3 0\n"
    "0 0 0\n"
    "1 0 0\n"
    "1 1 0\n"
    "0 1 0\n"
    "0.5 0.5 1\n"
    "4 0 1 2 3 0 0 255\n"
    "3 0 1 4\n"
    "3 1 2 4 1.0 0.5 0.0 0.25\n");
  auto mesh = Read(status, path);
  status.Equal(mesh->GetNumberOfPolys(), 3, "face-colour file faces");
  status.Equal(mesh->GetPolys()->GetMaxCellSize(), 4, "the quad stays a quad");
  status.Equal(CellPoints(mesh, 0), std::string("0 1 2 3"), "quad face");
  auto colors = vtkUnsignedCharArray::SafeDownCast(mesh->GetCellData()->GetArray("Colors"));
  if (status.Check(colors != nullptr, "OFF with face colours: cell array Colors"))
  {
    status.Equal(colors->GetNumberOfTuples(), 3, "a face colour per face");
    status.Equal(colors->GetNumberOfComponents(), 4, "face colours with alpha");
    status.Equal(Colour(colors, 0), std::string("0 0 255 255"), "face 0 colour");
    status.Equal(Colour(colors, 1), std::string("255 255 255 255"), "face 1 has no colour");
    status.Equal(Colour(colors, 2), std::string("255 128 0 64"), "face 2 colour");
  }
  status.Check(mesh->GetPointData()->GetArray("Colors") == nullptr, "no point colours");
}

void TestCommentsAndLayout(toon_test::Status& status, const std::string& directory)
{
  // Comments before the header and everywhere else, blank lines, tabs, counts on the header
  // line, CRLF line ends and no line break at the end.
  const std::string path = toon_test::WriteFile(directory,
    "comments.off",
    "# a comment before the header\r\n"
    "\r\n"
    "OFF 4 1 0 # counts on the header line\r\n"
    "# the vertices\r\n"
    "0 0 0\r\n"
    "\r\n"
    "  2\t0 0   # trailing comment\r\n"
    "2 2 0\r\n"
    "#\r\n"
    "0 2 0\r\n"
    "   # the face\r\n"
    "4  0 1 2 3");
  status.Equal(vtkOFFReader::CanReadFile(path.c_str()), 1, "CanReadFile after comments");
  auto mesh = Read(status, path);
  status.Equal(mesh->GetNumberOfPoints(), 4, "commented file points");
  status.Equal(mesh->GetNumberOfPolys(), 1, "commented file faces");
  status.Equal(CellPoints(mesh, 0), std::string("0 1 2 3"), "commented file quad");
  double bounds[6];
  mesh->GetBounds(bounds);
  status.Near(bounds[1], 2.0, 0.0, "commented file x maximum");
  status.Near(bounds[3], 2.0, 0.0, "commented file y maximum");
}

void TestNormals(toon_test::Status& status, const std::string& directory)
{
  const std::string path = toon_test::WriteFile(directory,
    "normals.cnoff",
    "CNOFF\n"
    "3 1\n"
    "0 0 0  0 0 1  255 0 0\n"
    "1 0 0  0 0 1  0 255 0\n"
    "0 1 0  0 0.6 0.8  0 0 255\n"
    "3 0 1 2\n");
  auto mesh = Read(status, path);
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  if (status.Check(normals != nullptr, "CNOFF: active point normals"))
  {
    status.Near(normals->GetComponent(2, 1), 0.6, 1e-6, "CNOFF normal 2 y");
    status.Near(normals->GetComponent(2, 2), 0.8, 1e-6, "CNOFF normal 2 z");
  }
  vtkDataArray* colors = mesh->GetPointData()->GetArray("Colors");
  if (status.Check(colors != nullptr, "CNOFF: point colours"))
  {
    status.Equal(Colour(colors, 1), std::string("0 255 0"), "CNOFF vertex 1 colour");
  }

  const std::string noffPath = toon_test::WriteFile(
    directory, "normals.noff", "NOFF\n3 1 0\n0 0 0 1 0 0\n1 0 0 1 0 0\n0 1 0 -1 0 0\n3 0 1 2\n");
  auto noff = Read(status, noffPath);
  vtkDataArray* noffNormals = noff->GetPointData()->GetNormals();
  if (status.Check(noffNormals != nullptr, "NOFF: active point normals"))
  {
    status.Near(noffNormals->GetComponent(2, 0), -1.0, 0.0, "NOFF normal 2 x");
  }
}

void TestPointsOnlyAndCanRead(toon_test::Status& status, const std::string& directory)
{
  const std::string path =
    toon_test::WriteFile(directory, "points.off", "OFF\n2 0 0\n1 2 3\n4 5 6\n");
  auto mesh = Read(status, path);
  status.Equal(mesh->GetNumberOfPoints(), 2, "points-only file points");
  status.Equal(mesh->GetNumberOfCells(), 0, "points-only file cells");

  const std::string notOff = toon_test::WriteFile(directory, "not.off", "ply\nformat ascii\n");
  status.Equal(vtkOFFReader::CanReadFile(notOff.c_str()), 0, "CanReadFile(a PLY file)");
  status.Equal(vtkOFFReader::CanReadFile((directory + "/missing.off").c_str()),
    0,
    "CanReadFile(missing file)");
  status.Equal(vtkOFFReader::CanReadFile(nullptr), 0, "CanReadFile(nullptr)");
  const std::string binary = toon_test::WriteFile(directory, "four.off", "4OFF\n1 0 0\n0 0 0 0\n");
  status.Equal(vtkOFFReader::CanReadFile(binary.c_str()), 0, "CanReadFile(4OFF)");

  vtkNew<vtkOFFReader> reader;
  reader->SetFileName("x.off");
  status.Equal(std::string(reader->GetFileName()), std::string("x.off"), "GetFileName");
  std::ostringstream printed;
  reader->Print(printed);
  status.Check(printed.str().find("FileName: x.off") != std::string::npos, "PrintSelf FileName");
}
}

int TestOFFReader(int argc, char* argv[])
{
  toon_test::Status status;
  const std::string directory = toon_test::TemporaryDirectory(argc, argv);
  TestTetrahedron(status, directory);
  TestVertexColours(status, directory);
  TestFaceColours(status, directory);
  TestCommentsAndLayout(status, directory);
  TestNormals(status, directory);
  TestPointsOnlyAndCanRead(status, directory);
  return status.Result();
}
