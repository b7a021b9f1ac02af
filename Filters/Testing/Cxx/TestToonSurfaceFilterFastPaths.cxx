// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkToonSurfaceFilter's fast paths (vtkToonSurfaceKernels: parallel triangulation, skipping
// a merge with nothing to merge, consistent winding and averaged normals without
// vtkPolyDataNormals, parallel angle weights) give both outputs exactly as VTK's filters do:
// the same points, the same triangles with the same winding, the same point and cell arrays,
// and normals equal to float rounding. Each input is run both ways and compared.

#include "ToonFiltersTestSupport.h"
#include "vtkToonFiniteElementGrids.h"
#include "vtkToonSurfaceFilter.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"

#include <cmath>
#include <functional>
#include <numeric>
#include <string>

namespace
{
/// The filter with its fast paths off: the VTK filters alone.
class GeneralPathSurfaceFilter : public vtkToonSurfaceFilter
{
public:
  static GeneralPathSurfaceFilter* New();
  vtkTypeMacro(GeneralPathSurfaceFilter, vtkToonSurfaceFilter);

protected:
  GeneralPathSurfaceFilter() { this->UseFastPaths = false; }
};
vtkStandardNewMacro(GeneralPathSurfaceFilter);

/// The filter as it ships, saying how many data sets took the direct image path.
class FastPathSurfaceFilter : public vtkToonSurfaceFilter
{
public:
  static FastPathSurfaceFilter* New();
  vtkTypeMacro(FastPathSurfaceFilter, vtkToonSurfaceFilter);
  int GetDirectImageSurfaces() const { return this->DirectImageSurfaces; }
};
vtkStandardNewMacro(FastPathSurfaceFilter);

void CompareArrays(toon_test::Status& status,
  vtkDataSetAttributes* fast,
  vtkDataSetAttributes* general,
  const std::string& what,
  bool allowFloatFromClean = false)
{
  if (!status.Equal(fast->GetNumberOfArrays(), general->GetNumberOfArrays(), what + " arrays"))
  {
    return;
  }
  for (int a = 0; a < general->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* g = general->GetArray(a);
    if (!g || !g->GetName())
    {
      continue;
    }
    const std::string name = what + " array " + g->GetName();
    vtkDataArray* f = fast->GetArray(g->GetName());
    if (!status.Check(f != nullptr, name + " present") ||
      !status.Equal(f->GetNumberOfValues(), g->GetNumberOfValues(), name + " size"))
    {
      continue;
    }
    // vtkStaticCleanPolyData (VTK 9.1) turns point arrays into float ones; where nothing
    // merges the fast path skips it, and the arrays keep their type, as the input has it.
    const bool cleanedToFloat = g->GetDataType() == VTK_FLOAT && allowFloatFromClean;
    status.Check(f->GetDataType() == g->GetDataType() || cleanedToFloat, name + " type");
    const bool normals = g == general->GetNormals();
    status.Check(!normals || f == fast->GetNormals(), name + " is the active normals");
    // Normals are sums of float normals: equal to rounding. Everything else is copied.
    const double tolerance = normals ? 1e-5 : 0.0;
    double worst = 0.0;
    for (vtkIdType i = 0; i < g->GetNumberOfValues(); ++i)
    {
      worst = std::max(worst,
        std::abs(f->GetComponent(i / g->GetNumberOfComponents(), i % g->GetNumberOfComponents()) -
          g->GetComponent(i / g->GetNumberOfComponents(), i % g->GetNumberOfComponents())));
    }
    status.Near(worst, 0.0, tolerance, name + " largest difference");
  }
}

/// Whether a and b list the same corners in the same cyclic order (the same winding), with
/// the same first corner unless anyFirst.
bool SameCell(vtkIdList* a, vtkIdList* b, bool anyFirst)
{
  const vtkIdType n = a->GetNumberOfIds();
  if (n != b->GetNumberOfIds())
  {
    return false;
  }
  for (vtkIdType shift = 0; shift < (anyFirst ? n : 1); ++shift)
  {
    bool same = true;
    for (vtkIdType k = 0; same && k < n; ++k)
    {
      same = a->GetId(k) == b->GetId((k + shift) % n);
    }
    if (same)
    {
      return true;
    }
  }
  return false;
}

void CompareSurfaces(toon_test::Status& status,
  vtkPolyData* fast,
  vtkPolyData* general,
  const std::string& what,
  bool topology,
  bool anyFirstCorner)
{
  if (!status.Equal(fast->GetNumberOfPoints(), general->GetNumberOfPoints(), what + " points") ||
    !status.Equal(fast->GetNumberOfPolys(), general->GetNumberOfPolys(), what + " triangles") ||
    !status.Equal(fast->GetNumberOfCells(), general->GetNumberOfCells(), what + " cells"))
  {
    return;
  }
  bool samePoints = true;
  for (vtkIdType p = 0; p < general->GetNumberOfPoints() && samePoints; ++p)
  {
    double a[3], b[3];
    fast->GetPoint(p, a);
    general->GetPoint(p, b);
    samePoints = a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
  }
  status.Check(samePoints, what + ": the same points in the same order");
  // The same triangles, in the same order, each with the same winding and (but on the direct
  // image path, where vtkPolygon's ear cut of a rectangle starts at a corner that rounding
  // decides) the same first point.
  vtkNew<vtkIdList> a;
  vtkNew<vtkIdList> b;
  vtkIdType differing = 0;
  for (vtkIdType c = 0; c < general->GetNumberOfPolys(); ++c)
  {
    fast->GetPolys()->GetCellAtId(c, a);
    general->GetPolys()->GetCellAtId(c, b);
    differing += SameCell(a, b, anyFirstCorner) ? 0 : 1;
  }
  status.Equal(differing, vtkIdType(0), what + ": triangles that differ (points or winding)");
  CompareArrays(status, fast->GetPointData(), general->GetPointData(), what + " point",
    topology);
  CompareArrays(status, fast->GetCellData(), general->GetCellData(), what + " cell");
}

/// Compares both ways; returns how many data sets the fast filter took the image path for.
int CompareBothWays(toon_test::Status& status,
  vtkDataObject* input,
  const std::string& what,
  const std::function<void(vtkToonSurfaceFilter*)>& configure = nullptr)
{
  vtkNew<FastPathSurfaceFilter> fast;
  vtkNew<GeneralPathSurfaceFilter> general;
  for (vtkToonSurfaceFilter* filter : { static_cast<vtkToonSurfaceFilter*>(fast),
         static_cast<vtkToonSurfaceFilter*>(general) })
  {
    if (configure)
    {
      configure(filter);
    }
    filter->SetInputData(input);
    filter->Update();
  }
  status.Check(fast->GetShadingSurface()->GetNumberOfPolys() > 0, what + ": has triangles");
  const bool image = fast->GetDirectImageSurfaces() > 0;
  CompareSurfaces(status,
    fast->GetShadingSurface(),
    general->GetShadingSurface(),
    what + ", shading surface",
    false,
    image);
  CompareSurfaces(status,
    fast->GetTopologySurface(),
    general->GetTopologySurface(),
    what + ", topology surface",
    true,
    image);
  return fast->GetDirectImageSurfaces();
}

vtkSmartPointer<vtkPolyData> Sphere(int resolution)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->Update();
  vtkSmartPointer<vtkPolyData> output = sphere->GetOutput();
  vtkNew<vtkIntArray> ids;
  ids->SetName("CellIndex");
  ids->SetNumberOfTuples(output->GetNumberOfCells());
  for (vtkIdType c = 0; c < output->GetNumberOfCells(); ++c)
  {
    ids->SetValue(c, static_cast<int>(c));
  }
  output->GetCellData()->AddArray(ids);
  return output;
}

/// sphere with every third triangle turned, so that orientation has work to do.
vtkSmartPointer<vtkPolyData> Scrambled(vtkPolyData* sphere)
{
  auto scrambled = vtkSmartPointer<vtkPolyData>::New();
  scrambled->DeepCopy(sphere);
  for (vtkIdType c = 0; c < scrambled->GetNumberOfPolys(); c += 3)
  {
    scrambled->GetPolys()->ReverseCellAtId(c);
  }
  return scrambled;
}

/// sphere with copies of every seventh triangle (the same points, turned or rotated) after it.
vtkSmartPointer<vtkPolyData> WithCopies(vtkPolyData* sphere)
{
  auto doubled = vtkSmartPointer<vtkPolyData>::New();
  doubled->DeepCopy(sphere);
  vtkCellArray* polys = doubled->GetPolys();
  vtkIntArray* index = vtkIntArray::SafeDownCast(doubled->GetCellData()->GetArray("CellIndex"));
  vtkNew<vtkIdList> ids;
  const vtkIdType count = polys->GetNumberOfCells();
  for (vtkIdType c = 0; c < count; c += 7)
  {
    sphere->GetPolys()->GetCellAtId(c, ids);
    const vtkIdType turned[3] = { ids->GetId(2), ids->GetId(1), ids->GetId(0) };
    const vtkIdType rotated[3] = { ids->GetId(1), ids->GetId(2), ids->GetId(0) };
    polys->InsertNextCell(3, c % 2 ? turned : rotated);
    index->InsertNextValue(static_cast<int>(-c));
  }
  return doubled;
}

/// Three triangles on one edge, and a Moebius strip: non-manifold and non-orientable.
vtkSmartPointer<vtkPolyData> NonManifold()
{
  vtkNew<vtkPoints> points;
  const double fin[5][3] = { { 0, 0, 0 }, { 0, 0, 1 }, { 1, 0, 0 }, { -1, 0.2, 0 }, { 0, 1, 0 } };
  for (const auto& p : fin)
  {
    points->InsertNextPoint(p);
  }
  vtkNew<vtkCellArray> polys;
  const vtkIdType fins[3][3] = { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } };
  for (const auto& t : fins)
  {
    polys->InsertNextCell(3, t);
  }
  const int segments = 24;
  const vtkIdType first = points->GetNumberOfPoints();
  for (int i = 0; i < segments; ++i)
  {
    const double u = 2.0 * vtkMath::Pi() * i / segments;
    for (int side = 0; side < 2; ++side)
    {
      const double v = side ? 0.3 : -0.3;
      points->InsertNextPoint((2 + v * std::cos(u / 2)) * std::cos(u) + 5,
        (2 + v * std::cos(u / 2)) * std::sin(u), v * std::sin(u / 2));
    }
  }
  for (int i = 0; i < segments; ++i)
  {
    const vtkIdType a = first + 2 * i;
    const bool last = i == segments - 1;
    // The strip closes with a half turn: the last quad joins side 0 to side 1.
    const vtkIdType c = last ? first + 1 : first + 2 * (i + 1);
    const vtkIdType d = last ? first : first + 2 * (i + 1) + 1;
    const vtkIdType t1[3] = { a, a + 1, d };
    const vtkIdType t2[3] = { a, d, c };
    polys->InsertNextCell(3, t1);
    polys->InsertNextCell(3, t2);
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

/// Quads and a concave hexagon with a cell array: the triangulation has work to do.
vtkSmartPointer<vtkPolyData> Polygons()
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(7, 5);
  plane->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(plane->GetOutput());
  vtkPoints* points = mesh->GetPoints();
  const double hexagon[6][3] = { { 2, 0, 0 }, { 3, 0, 0 }, { 3, 1, 0 }, { 2.5, 0.3, 0 },
    { 2, 1, 0 }, { 1.8, 0.5, 0.1 } };
  vtkIdType ids[6];
  for (int k = 0; k < 6; ++k)
  {
    ids[k] = points->InsertNextPoint(hexagon[k]);
  }
  mesh->GetPolys()->InsertNextCell(6, ids);
  // A point array of the right size (the plane's normals and texture coordinates are not).
  mesh->GetPointData()->Initialize();
  vtkNew<vtkIntArray> index;
  index->SetName("PointIndex");
  index->SetNumberOfTuples(points->GetNumberOfPoints());
  for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
  {
    index->SetValue(p, static_cast<int>(p));
  }
  mesh->GetPointData()->AddArray(index);
  vtkNew<vtkIntArray> material;
  material->SetName("Material");
  material->SetNumberOfTuples(mesh->GetNumberOfCells());
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    material->SetValue(c, static_cast<int>(c % 5));
  }
  mesh->GetCellData()->AddArray(material);
  return mesh;
}
}

int TestToonSurfaceFilterFastPaths(int, char*[])
{
  toon_test::Status status;

  vtkSmartPointer<vtkPolyData> sphere = Sphere(40);
  CompareBothWays(status, sphere, "sphere");
  CompareBothWays(status, Scrambled(sphere), "sphere with turned triangles");
  CompareBothWays(status, NonManifold(), "fins and a Moebius strip");
  vtkSmartPointer<vtkPolyData> copies = WithCopies(sphere);
  CompareBothWays(status, copies, "sphere with copies of triangles");
  vtkNew<vtkToonSurfaceFilter> once;
  once->SetInputData(copies);
  once->Update();
  status.Equal(once->GetShadingSurface()->GetNumberOfPolys(),
    sphere->GetNumberOfPolys(),
    "sphere with copies of triangles: each triangle once");
  CompareBothWays(status, Polygons(), "quads and a concave hexagon");
  CompareBothWays(status, sphere, "sphere, normals off",
    [](vtkToonSurfaceFilter* f) { f->ComputeNormalsOff(); });
  CompareBothWays(status, Scrambled(sphere), "sphere, no angle weights, no splitting",
    [](vtkToonSurfaceFilter* f)
    {
      f->AngleWeightedNormalsOff();
      f->SplittingOff();
    });
  CompareBothWays(status, Scrambled(sphere), "sphere, auto-oriented",
    [](vtkToonSurfaceFilter* f) { f->AutoOrientNormalsOn(); });

  toonfem::Block block;
  block.Nx = 5;
  block.Ny = 4;
  block.Nz = 3;
  CompareBothWays(status, toonfem::MakeBlock(toonfem::Cells::Tetrahedra, block), "tetrahedra");
  CompareBothWays(
    status, toonfem::MakeBlock(toonfem::Cells::HexahedraAndWedges, block), "hexahedra, wedges");

  // Images take the direct path (vtkToonImageSurface), which must give what the general path
  // gives: the same points in the same order, triangles, winding, arrays and normals.
  vtkNew<vtkImageData> image;
  image->SetDimensions(7, 6, 5);
  image->SetSpacing(0.5, 1.0, 2.0);
  status.Equal(CompareBothWays(status, image, "image volume"), 1, "image volume: direct path");
  vtkNew<vtkImageData> dressed;
  dressed->SetExtent(2, 5, -1, 1, 3, 9);
  dressed->SetOrigin(-1.5, 0.25, 3.0);
  dressed->SetSpacing(0.3, 2.5, 0.7);
  vtkNew<vtkIntArray> pointIndex;
  pointIndex->SetName("PointIndex");
  pointIndex->SetNumberOfTuples(dressed->GetNumberOfPoints());
  std::iota(pointIndex->Begin(), pointIndex->End(), 0);
  dressed->GetPointData()->AddArray(pointIndex);
  vtkNew<vtkIntArray> cellIndex;
  cellIndex->SetName("CellIndex");
  cellIndex->SetNumberOfComponents(2);
  cellIndex->SetNumberOfTuples(dressed->GetNumberOfCells());
  std::iota(cellIndex->Begin(), cellIndex->End(), 0);
  dressed->GetCellData()->AddArray(cellIndex);
  status.Equal(CompareBothWays(status, dressed, "image with extent, origin and arrays"),
    1,
    "image with arrays: direct path");
  status.Equal(CompareBothWays(status,
                 dressed,
                 "image, normals off, no splitting",
                 [](vtkToonSurfaceFilter* f)
                 {
                   f->ComputeNormalsOff();
                   f->SplittingOff();
                 }),
    1,
    "image, normals off: direct path");
  vtkNew<vtkImageData> thin;
  thin->SetDimensions(2, 2, 3);
  status.Equal(CompareBothWays(status, thin, "image one cell thick"), 1, "thin image: direct path");
  // A flat image has no volume: the general path's.
  vtkNew<vtkImageData> flat;
  flat->SetDimensions(4, 3, 1);
  status.Equal(CompareBothWays(status, flat, "flat image"), 0, "flat image: general path");

  return status.Result();
}
