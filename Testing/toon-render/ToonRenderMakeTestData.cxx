// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Writes the small files the toon-render tests read, into the folder given as the only
// argument: one good file per format toon-render reads, each written by VTK's own writer
// (OFF by hand: VTK has no OFF writer), and the bad files of the error tests.
//
//   sphere.vtp     vtkXMLPolyDataWriter, a sphere with point "Elevation" and cell "CellIndex"
//   ball.vtu       vtkXMLUnstructuredGridWriter, a ball of tetrahedra (vtkDelaunay3D)
//   shell.vts      vtkXMLStructuredGridWriter, half a thick cylinder shell
//   slab.vtr       vtkXMLRectilinearGridWriter, a slab with uneven spacing and point "Wave"
//   block.vti      vtkXMLImageDataWriter, a block with point "Density"
//   parts.vtm      vtkXMLMultiBlockDataWriter, a sphere, a cone and a block (three leaves)
//   torus.vtk      vtkPolyDataWriter (ASCII), a superquadric torus
//   ball.vtk       vtkDataSetWriter (binary), the ball of tetrahedra
//   teapot.stl     vtkSTLWriter (binary), the Utah teapot (vtkTeapotSource)
//   cylinder.ply   vtkPLYWriter (binary), a cylinder with per-vertex colours
//   scan.ply       vtkPLYWriter (binary), a stand-in for a scanned statue: a lumpy sphere of
//                  81,920 near-equal triangles with per-point noise (vtkToonBumpySpheres.h)
//   sphere.obj     vtkOBJWriter, a sphere with normals
//   icosahedron.off  by hand, the 12 vertices and 20 faces of vtkPlatonicSolidSource
//   fem.vtk        vtkUnstructuredGridWriter (ASCII), a finite-element export: tetrahedra of
//                  two materials, their boundary triangles, the interface triangles, lines
//                  along edges and vertices at corners (vtkToonFiniteElementGrids.h)
//   fem-volume.vtk the same tetrahedra alone, the reference fem.vtk must look like
//
// Bad files: truncated.vtp (ASCII XML cut in half), truncated.vtk (cut in half),
// truncated.stl (a binary STL whose header counts more triangles than follow), corrupt.ply
// (a header counting more vertices than follow), corrupt.off (a face naming vertex 99),
// garbage.vtu (bytes that are not XML), wrongtype.vtp (image data in a .vtp), empty.vtp and
// empty.vtk (no points), points.vtp (points and vertex cells only), lines.vtp (lines only),
// model.xyz (an unknown extension) and nothing.stl (0 bytes).
#include "vtkToonBumpySpheres.h"
#include "vtkToonFiniteElementGrids.h"

#include "vtkCell.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkConeSource.h"
#include "vtkCylinderSource.h"
#include "vtkDataSetWriter.h"
#include "vtkDelaunay3D.h"
#include "vtkDoubleArray.h"
#include "vtkElevationFilter.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkOBJWriter.h"
#include "vtkPLYWriter.h"
#include "vtkPlatonicSolidSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkPolyDataWriter.h"
#include "vtkRectilinearGrid.h"
#include "vtkSTLWriter.h"
#include "vtkSphereSource.h"
#include "vtkStructuredGrid.h"
#include "vtkSuperquadricSource.h"
#include "vtkTeapotSource.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridWriter.h"
#include "vtkXMLImageDataWriter.h"
#include "vtkXMLMultiBlockDataWriter.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLRectilinearGridWriter.h"
#include "vtkXMLStructuredGridWriter.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <vtksys/SystemTools.hxx>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

namespace
{
std::string Folder;

std::string Path(const std::string& name)
{
  return Folder + "/" + name;
}

bool Ok = true;

template<class Writer>
void Write(Writer* writer, const std::string& name)
{
  writer->SetFileName(Path(name).c_str());
  if (writer->Write() != 1)
  {
    std::cerr << "could not write " << name << std::endl;
    Ok = false;
  }
}

void WriteText(const std::string& name, const std::string& text)
{
  std::ofstream out(Path(name), std::ios::binary);
  out << text;
  Ok &= static_cast<bool>(out);
}

/// Keeps the first `fraction` of a file's bytes.
void Truncate(const std::string& from, const std::string& to, double fraction)
{
  std::ifstream in(Path(from), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  WriteText(to, bytes.substr(0, static_cast<std::size_t>(bytes.size() * fraction)));
}

vtkSmartPointer<vtkPolyData> Sphere(int resolution)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  vtkNew<vtkElevationFilter> elevation;
  elevation->SetInputConnection(sphere->GetOutputPort());
  elevation->SetLowPoint(0.0, -0.5, 0.0);
  elevation->SetHighPoint(0.0, 0.5, 0.0);
  elevation->Update();
  vtkSmartPointer<vtkPolyData> data = vtkPolyData::SafeDownCast(elevation->GetOutput());
  vtkNew<vtkIdTypeArray> index;
  index->SetName("CellIndex");
  for (vtkIdType i = 0; i < data->GetNumberOfCells(); ++i)
  {
    index->InsertNextValue(i);
  }
  data->GetCellData()->AddArray(index);
  return data;
}

vtkSmartPointer<vtkImageData> Block()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(9, 6, 5);
  image->SetSpacing(0.25, 0.25, 0.25);
  image->SetOrigin(-1.0, -0.625, -0.5);
  vtkNew<vtkFloatArray> density;
  density->SetName("Density");
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    double p[3];
    image->GetPoint(i, p);
    density->InsertNextValue(static_cast<float>(vtkMath::Norm(p)));
  }
  image->GetPointData()->SetScalars(density);
  return image;
}

vtkSmartPointer<vtkUnstructuredGrid> Ball()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  sphere->Update();
  // Points exactly on one sphere make Delaunay3D meet degenerate tetrahedra; move each a
  // little in or out (deterministically), and add the centre.
  vtkNew<vtkPolyData> cloud;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0.0, 0.0, 0.0);
  vtkPoints* onSphere = sphere->GetOutput()->GetPoints();
  for (vtkIdType i = 0; i < onSphere->GetNumberOfPoints(); ++i)
  {
    double p[3];
    onSphere->GetPoint(i, p);
    const double scale = 1.0 + 0.01 * std::sin(12.9898 * static_cast<double>(i));
    points->InsertNextPoint(scale * p[0], scale * p[1], scale * p[2]);
  }
  cloud->SetPoints(points);
  vtkNew<vtkDelaunay3D> tetrahedra;
  tetrahedra->SetInputData(cloud);
  vtkNew<vtkElevationFilter> elevation;
  elevation->SetInputConnection(tetrahedra->GetOutputPort());
  elevation->Update();
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->ShallowCopy(elevation->GetOutput());
  return grid;
}

void WriteGoodFiles()
{
  vtkNew<vtkXMLPolyDataWriter> vtp;
  vtp->SetInputData(Sphere(48));
  Write(vtp.Get(), "sphere.vtp");

  vtkNew<vtkXMLUnstructuredGridWriter> vtu;
  vtu->SetInputData(Ball());
  Write(vtu.Get(), "ball.vtu");

  // Half a cylinder shell: angle around, height up, radius out.
  vtkNew<vtkStructuredGrid> shell;
  const int dims[3] = { 33, 9, 3 };
  shell->SetDimensions(dims[0], dims[1], dims[2]);
  vtkNew<vtkPoints> shellPoints;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        const double angle = vtkMath::Pi() * i / (dims[0] - 1);
        const double radius = 1.0 + 0.15 * k;
        shellPoints->InsertNextPoint(
          radius * std::cos(angle), 0.2 * j - 0.8, -radius * std::sin(angle));
      }
    }
  }
  shell->SetPoints(shellPoints);
  vtkNew<vtkXMLStructuredGridWriter> vts;
  vts->SetInputData(shell);
  Write(vts.Get(), "shell.vts");

  vtkNew<vtkRectilinearGrid> slab;
  vtkNew<vtkDoubleArray> xs, ys, zs;
  for (double x : { -1.5, -1.0, -0.6, -0.3, 0.0, 0.2, 0.4, 0.8, 1.5 })
  {
    xs->InsertNextValue(x);
  }
  for (double y : { -0.5, 0.0, 0.5 })
  {
    ys->InsertNextValue(y);
  }
  for (double z : { -0.8, -0.2, 0.3, 0.8 })
  {
    zs->InsertNextValue(z);
  }
  slab->SetDimensions(xs->GetNumberOfTuples(), ys->GetNumberOfTuples(), zs->GetNumberOfTuples());
  slab->SetXCoordinates(xs);
  slab->SetYCoordinates(ys);
  slab->SetZCoordinates(zs);
  vtkNew<vtkFloatArray> wave;
  wave->SetName("Wave");
  for (vtkIdType i = 0; i < slab->GetNumberOfPoints(); ++i)
  {
    double p[3];
    slab->GetPoint(i, p);
    wave->InsertNextValue(static_cast<float>(std::sin(3.0 * p[0]) * std::cos(2.0 * p[2])));
  }
  slab->GetPointData()->AddArray(wave);
  vtkNew<vtkXMLRectilinearGridWriter> vtr;
  vtr->SetInputData(slab);
  Write(vtr.Get(), "slab.vtr");

  vtkNew<vtkXMLImageDataWriter> vti;
  vti->SetInputData(Block());
  Write(vti.Get(), "block.vti");

  vtkNew<vtkMultiBlockDataSet> parts;
  vtkNew<vtkSphereSource> partSphere;
  partSphere->SetCenter(-1.4, 0.0, 0.0);
  partSphere->SetThetaResolution(32);
  partSphere->SetPhiResolution(24);
  partSphere->Update();
  vtkNew<vtkConeSource> partCone;
  partCone->SetResolution(32);
  partCone->SetDirection(0.0, 1.0, 0.0);
  partCone->Update();
  auto partBlock = Block();
  partBlock->SetOrigin(0.6, -0.625, -0.5);
  parts->SetNumberOfBlocks(3);
  parts->SetBlock(0, partSphere->GetOutput());
  parts->SetBlock(1, partCone->GetOutput());
  parts->SetBlock(2, partBlock);
  vtkNew<vtkXMLMultiBlockDataWriter> vtm;
  vtm->SetInputData(parts);
  Write(vtm.Get(), "parts.vtm");

  vtkNew<vtkSuperquadricSource> torus;
  torus->ToroidalOn();
  torus->SetThetaResolution(48);
  torus->SetPhiResolution(24);
  torus->SetThickness(0.4);
  vtkNew<vtkPolyDataWriter> legacyPolyData;
  legacyPolyData->SetInputConnection(torus->GetOutputPort());
  legacyPolyData->SetFileTypeToASCII();
  Write(legacyPolyData.Get(), "torus.vtk");

  vtkNew<vtkDataSetWriter> legacyGrid;
  legacyGrid->SetInputData(Ball());
  legacyGrid->SetFileTypeToBinary();
  Write(legacyGrid.Get(), "ball.vtk");

  vtkNew<vtkTeapotSource> teapot;
  vtkNew<vtkSTLWriter> stl;
  stl->SetInputConnection(teapot->GetOutputPort());
  stl->SetFileTypeToBinary();
  Write(stl.Get(), "teapot.stl");

  vtkNew<vtkCylinderSource> cylinder;
  cylinder->SetResolution(32);
  vtkNew<vtkTriangleFilter> cylinderTriangles;
  cylinderTriangles->SetInputConnection(cylinder->GetOutputPort());
  cylinderTriangles->Update();
  vtkNew<vtkPolyData> coloured;
  coloured->ShallowCopy(cylinderTriangles->GetOutput());
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("Colors");
  colors->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < coloured->GetNumberOfPoints(); ++i)
  {
    double p[3];
    coloured->GetPoint(i, p);
    const bool top = p[1] > 0.0;
    colors->InsertNextTuple3(top ? 60 : 230, top ? 140 : 190, top ? 220 : 60);
  }
  coloured->GetPointData()->SetScalars(colors);
  vtkNew<vtkPLYWriter> ply;
  ply->SetInputData(coloured);
  ply->SetArrayName("Colors");
  ply->SetFileTypeToBinary();
  Write(ply.Get(), "cylinder.ply");

  vtkNew<vtkPLYWriter> scan;
  scan->SetInputData(toontest::MakeBumpySphere(6, 0.12, 0.003));
  scan->SetFileTypeToBinary();
  Write(scan.Get(), "scan.ply");

  vtkNew<vtkSphereSource> objSphere;
  objSphere->SetThetaResolution(32);
  objSphere->SetPhiResolution(20);
  vtkNew<vtkOBJWriter> obj;
  obj->SetInputConnection(objSphere->GetOutputPort());
  Write(obj.Get(), "sphere.obj");

  vtkNew<vtkPlatonicSolidSource> icosahedron;
  icosahedron->SetSolidTypeToIcosahedron();
  icosahedron->Update();
  vtkPolyData* solid = icosahedron->GetOutput();
  std::string off = "OFF\n# an icosahedron, written by ToonRenderMakeTestData\n" +
    std::to_string(solid->GetNumberOfPoints()) + " " + std::to_string(solid->GetNumberOfCells()) +
    " 0\n";
  for (vtkIdType i = 0; i < solid->GetNumberOfPoints(); ++i)
  {
    double p[3];
    solid->GetPoint(i, p);
    off += std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + "\n";
  }
  for (vtkIdType i = 0; i < solid->GetNumberOfCells(); ++i)
  {
    vtkCell* face = solid->GetCell(i);
    off += std::to_string(face->GetNumberOfPoints());
    for (vtkIdType k = 0; k < face->GetNumberOfPoints(); ++k)
    {
      off += " " + std::to_string(face->GetPointId(k));
    }
    off += "\n";
  }
  WriteText("icosahedron.off", off);

  vtkNew<vtkUnstructuredGridWriter> fem;
  auto exported = toonfem::MakeBlock(toonfem::Cells::Tetrahedra);
  toonfem::AddFaceCells(exported, true, true);
  toonfem::AddCurvesAndCorners(exported);
  fem->SetInputData(exported);
  Write(fem.Get(), "fem.vtk");
  vtkNew<vtkUnstructuredGridWriter> femVolume;
  femVolume->SetInputData(toonfem::MakeBlock(toonfem::Cells::Tetrahedra));
  Write(femVolume.Get(), "fem-volume.vtk");
}

void WriteBadFiles()
{
  vtkNew<vtkXMLPolyDataWriter> ascii;
  ascii->SetInputData(Sphere(16));
  ascii->SetDataModeToAscii();
  Write(ascii.Get(), "sphere-ascii.vtp");
  Truncate("sphere-ascii.vtp", "truncated.vtp", 0.5);
  Truncate("torus.vtk", "truncated.vtk", 0.5);

  // A binary STL: 80 header bytes, a triangle count, then 50 bytes per triangle.
  std::string stl(80, ' ');
  const std::uint32_t count = 1000;
  stl.append(reinterpret_cast<const char*>(&count), sizeof(count));
  stl.append(50 * 10, '\0');
  WriteText("truncated.stl", stl);

  WriteText("corrupt.ply",
    "ply\nformat ascii 1.0\nelement vertex 100\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n");
  WriteText("corrupt.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 99\n");
  WriteText("garbage.vtu", "\x89PNG\r\n\x1a\n this is not XML at all \x01\x02\x03");

  vtkNew<vtkXMLImageDataWriter> wrongType;
  wrongType->SetInputData(Block());
  Write(wrongType.Get(), "wrongtype.vtp");

  vtkNew<vtkPolyData> empty;
  vtkNew<vtkXMLPolyDataWriter> emptyWriter;
  emptyWriter->SetInputData(empty);
  Write(emptyWriter.Get(), "empty.vtp");
  vtkNew<vtkPoints> noPoints;
  empty->SetPoints(noPoints);
  vtkNew<vtkPolyDataWriter> emptyLegacy;
  emptyLegacy->SetInputData(empty);
  Write(emptyLegacy.Get(), "empty.vtk");

  vtkNew<vtkPolyData> points;
  vtkNew<vtkPoints> cloud;
  vtkNew<vtkCellArray> vertices;
  vtkNew<vtkPolyData> lines;
  vtkNew<vtkCellArray> segments;
  for (int i = 0; i < 100; ++i)
  {
    const double angle = 0.3 * i;
    cloud->InsertNextPoint(std::cos(angle), 0.02 * i, std::sin(angle));
    const vtkIdType id = i;
    vertices->InsertNextCell(1, &id);
    if (i > 0)
    {
      const vtkIdType segment[2] = { i - 1, i };
      segments->InsertNextCell(2, segment);
    }
  }
  points->SetPoints(cloud);
  points->SetVerts(vertices);
  vtkNew<vtkXMLPolyDataWriter> pointsWriter;
  pointsWriter->SetInputData(points);
  Write(pointsWriter.Get(), "points.vtp");
  lines->SetPoints(cloud);
  lines->SetLines(segments);
  vtkNew<vtkXMLPolyDataWriter> linesWriter;
  linesWriter->SetInputData(lines);
  Write(linesWriter.Get(), "lines.vtp");

  WriteText("model.xyz", "0 0 0\n1 0 0\n0 1 0\n");
  WriteText("nothing.stl", "");
}
}

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: ToonRenderMakeTestData FOLDER" << std::endl;
    return EXIT_FAILURE;
  }
  Folder = argv[1];
  if (!vtksys::SystemTools::MakeDirectory(Folder))
  {
    std::cerr << "could not make the folder " << Folder << std::endl;
    return EXIT_FAILURE;
  }
  WriteGoodFiles();
  WriteBadFiles();
  if (!Ok)
  {
    return EXIT_FAILURE;
  }
  std::cout << "wrote the toon-render test files into " << Folder << std::endl;
  return EXIT_SUCCESS;
}
