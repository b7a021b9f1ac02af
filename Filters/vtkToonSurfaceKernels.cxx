// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
//
// Why these exist: on Debian's VTK 9.1, vtkPolyDataNormals and vtkTriangleFilter run on one
// thread and go through vtkIdList and virtual point access per cell. Profiled on a 2M-triangle
// sphere (2 cores, TBB), the surface filter spent most of its time in a consistency-only
// vtkPolyDataNormals (about 3 s), vtkStaticCleanPolyData on a mesh with nothing to merge
// (1 s) and, on image volumes, vtkTriangleFilter on quads (0.5 s for 240k quads). The kernels
// below give the same polygons, in the same order, with raw cell arrays and vtkSMPTools.
#include "vtkToonSurfaceKernels.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkToonPointCoordinates.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>

namespace vtkToonSurfaceKernels
{
namespace
{
/// Raw views of a cell array with 64-bit storage.
struct Cells
{
  const vtkTypeInt64* Offsets;
  vtkTypeInt64* Ids;
  vtkIdType Count;
  explicit Cells(vtkCellArray* polys)
    : Offsets(polys->GetOffsetsArray64()->GetPointer(0))
    , Ids(polys->GetConnectivityArray64()->GetPointer(0))
    , Count(polys->GetNumberOfCells())
  {
  }
  vtkIdType Size(vtkIdType c) const { return this->Offsets[c + 1] - this->Offsets[c]; }
  vtkTypeInt64* Begin(vtkIdType c) const { return this->Ids + this->Offsets[c]; }
};

static_assert(sizeof(vtkIdType) == sizeof(vtkTypeInt64), "64-bit vtkIdType expected");

}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkCellArray> With64BitStorage(vtkCellArray* polys)
{
  if (polys->IsStorage64Bit())
  {
    return polys;
  }
  auto copy = vtkSmartPointer<vtkCellArray>::New();
  copy->DeepCopy(polys);
  copy->ConvertTo64BitStorage();
  return copy;
}

//------------------------------------------------------------------------------
void PointPolygons::Build(vtkCellArray* polys, vtkIdType numberOfPoints)
{
  const Cells cells(polys);
  // Offsets[p] counts p's polygons, then (summed) ends p's list; the polygons are placed from
  // the last one down, each list filled from its end, so Offsets[p] ends at its start and
  // the lists run in increasing polygon id without a second array of positions.
  this->Offsets.assign(numberOfPoints + 1, 0);
  const vtkIdType total = cells.Offsets[cells.Count];
  for (vtkIdType k = 0; k < total; ++k)
  {
    ++this->Offsets[cells.Ids[k]];
  }
  for (vtkIdType p = 1; p <= numberOfPoints; ++p)
  {
    this->Offsets[p] += this->Offsets[p - 1];
  }
  this->Polygons.resize(total);
  for (vtkIdType c = cells.Count - 1; c >= 0; --c)
  {
    for (vtkIdType k = cells.Offsets[c]; k < cells.Offsets[c + 1]; ++k)
    {
      this->Polygons[--this->Offsets[cells.Ids[k]]] = c;
    }
  }
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> Triangulate(vtkPolyData* surface)
{
  if (surface->GetNumberOfVerts() + surface->GetNumberOfLines() + surface->GetNumberOfStrips() >
      0 ||
    !surface->GetPoints())
  {
    return nullptr;
  }
  vtkSmartPointer<vtkCellArray> polys = With64BitStorage(surface->GetPolys());
  const Cells in(polys);
  // Triangle t of the output comes from polygon source[t]; a polygon of n points gives n - 2
  // triangles (vtkPolygon's ear cut), checked below.
  std::vector<vtkIdType> first(in.Count + 1, 0);
  for (vtkIdType c = 0; c < in.Count; ++c)
  {
    const vtkIdType n = in.Size(c);
    if (n < 3)
    {
      return nullptr; // vtkTriangleFilter's own handling of degenerate polygons applies
    }
    first[c + 1] = first[c] + n - 2;
  }
  const vtkIdType triangleCount = first[in.Count];
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(triangleCount + 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(3 * triangleCount);
  vtkIdType* outOffsets = offsets->GetPointer(0);
  vtkIdType* outIds = connectivity->GetPointer(0);
  vtkNew<vtkIdList> source;
  source->SetNumberOfIds(triangleCount);
  vtkIdType* sourceIds = source->GetPointer(0);
  vtkPoints* points = surface->GetPoints();
  std::atomic<bool> failed(false);

  vtkSMPThreadLocalObject<vtkPolygon> polygons;
  vtkSMPThreadLocalObject<vtkIdList> localIds;
  vtkSMPTools::For(0,
    in.Count,
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkPolygon* polygon = polygons.Local();
      vtkIdList* local = localIds.Local();
      for (vtkIdType c = begin; c < end; ++c)
      {
        const vtkIdType n = in.Size(c);
        const vtkIdType* pts = in.Begin(c);
        vtkIdType t = first[c];
        if (n == 3)
        {
          std::copy(pts, pts + 3, outIds + 3 * t);
          sourceIds[t] = c;
          continue;
        }
        // Not vtkPolygon::Initialize(n, ids, points): it reads points through
        // vtkPoints::GetPoint(id), which returns a buffer shared by all threads.
        polygon->PointIds->SetNumberOfIds(n);
        polygon->Points->SetNumberOfPoints(n);
        for (vtkIdType k = 0; k < n; ++k)
        {
          double x[3];
          points->GetPoint(pts[k], x);
          polygon->PointIds->SetId(k, pts[k]);
          polygon->Points->SetPoint(k, x);
        }
        polygon->Triangulate(local);
        if (local->GetNumberOfIds() != 3 * (n - 2))
        {
          failed = true;
          continue;
        }
        for (vtkIdType k = 0; k < local->GetNumberOfIds(); ++k)
        {
          outIds[3 * t + k] = pts[local->GetId(k)];
        }
        for (vtkIdType k = 0; k < n - 2; ++k)
        {
          sourceIds[t + k] = c;
        }
      }
    });
  if (failed)
  {
    return nullptr;
  }
  for (vtkIdType t = 0; t <= triangleCount; ++t)
  {
    outOffsets[t] = 3 * t;
  }
  vtkNew<vtkCellArray> triangles;
  triangles->SetData(offsets, connectivity);

  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->SetPoints(points);
  output->GetPointData()->PassData(surface->GetPointData());
  output->SetPolys(triangles);
  vtkNew<vtkIdList> to;
  to->SetNumberOfIds(triangleCount);
  std::iota(to->begin(), to->end(), 0);
  output->GetCellData()->CopyAllocate(surface->GetCellData(), triangleCount);
  output->GetCellData()->CopyData(surface->GetCellData(), source, to);
  return output;
}

//------------------------------------------------------------------------------
bool IsCleanAlready(vtkPolyData* triangles)
{
  vtkPoints* points = triangles->GetPoints();
  if (!points || triangles->GetNumberOfCells() != triangles->GetNumberOfPolys() ||
    triangles->GetPolys()->IsHomogeneous() != 3)
  {
    return false;
  }
  const vtkIdType count = points->GetNumberOfPoints();
  vtkSmartPointer<vtkCellArray> polys = With64BitStorage(triangles->GetPolys());
  const Cells cells(polys);
  std::vector<unsigned char> used(count, 0);
  for (vtkIdType c = 0; c < cells.Count; ++c)
  {
    const vtkIdType* t = cells.Begin(c);
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
    {
      return false;
    }
    used[t[0]] = used[t[1]] = used[t[2]] = 1;
  }
  if (std::find(used.begin(), used.end(), 0) != used.end())
  {
    return false;
  }
  const vtkToonPointCoordinates xyz(points);
  std::vector<vtkIdType> order(count);
  std::iota(order.begin(), order.end(), 0);
  const auto less = [&xyz](vtkIdType a, vtkIdType b)
  {
    double p[3];
    double q[3];
    xyz.Get(a, p);
    xyz.Get(b, q);
    return std::lexicographical_compare(p, p + 3, q, q + 3);
  };
  vtkSMPTools::Sort(order.begin(), order.end(), less);
  std::atomic<bool> coincident(false);
  vtkSMPTools::For(1,
    count,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end && !coincident; ++i)
      {
        double p[3];
        double q[3];
        xyz.Get(order[i - 1], p);
        xyz.Get(order[i], q);
        if (p[0] == q[0] && p[1] == q[1] && p[2] == q[2])
        {
          coincident = true;
        }
      }
    });
  return !coincident;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkCellArray> OrientConsistently(vtkCellArray* input, const PointPolygons& links)
{
  vtkSmartPointer<vtkCellArray> polys = With64BitStorage(input);
  const Cells cells(polys);
  // The polygons are not turned as the waves go (that would need a copy of them all, while
  // most meshes turn none): turned[c] says that polygon c runs against its stored order, and
  // the corners of a turned polygon are read backwards, which is what reversing it in place
  // would give to read. Whether a polygon holds a point does not depend on its winding.
  std::vector<unsigned char> turned(cells.Count, 0);
  const auto corner = [&](vtkIdType c, vtkIdType n, vtkIdType j)
  { return cells.Begin(c)[turned[c] ? n - 1 - j : j]; };
  const auto holds = [&cells](vtkIdType c, vtkIdType p)
  {
    const vtkIdType* b = cells.Begin(c);
    return std::find(b, b + cells.Size(c), p) != b + cells.Size(c);
  };
  // Most meshes are wound consistently already. The waves below turn a polygon only where
  // it runs along an edge the same way as a polygon that holds both its points; when no
  // pair of polygons does that anywhere (checked in parallel, reading only), they turn none.
  std::atomic<bool> consistent(true);
  vtkSMPTools::For(0,
    cells.Count,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType cell = begin; cell < end && consistent; ++cell)
      {
        const vtkTypeInt64* pts = cells.Begin(cell);
        const vtkIdType n = cells.Size(cell);
        for (vtkIdType j = 0; j < n; ++j)
        {
          const vtkIdType p1 = pts[j];
          const vtkIdType p2 = pts[(j + 1) % n];
          for (vtkIdType l = links.Offsets[p1]; l < links.Offsets[p1 + 1]; ++l)
          {
            const vtkIdType neighbor = links.Polygons[l];
            if (neighbor == cell)
            {
              continue;
            }
            const vtkTypeInt64* nei = cells.Begin(neighbor);
            const vtkIdType m = cells.Size(neighbor);
            const vtkIdType at = std::find(nei, nei + m, p2) - nei;
            if (at < m && nei[(at + 1) % m] != p1)
            {
              consistent = false;
              return;
            }
          }
        }
      }
    });
  if (consistent)
  {
    return polys;
  }

  std::vector<unsigned char> visited(cells.Count, 0);
  std::vector<vtkIdType> queue;
  queue.reserve(cells.Count);
  vtkIdType flips = 0;
  for (vtkIdType seed = 0; seed < cells.Count; ++seed)
  {
    if (visited[seed])
    {
      continue;
    }
    visited[seed] = 1;
    queue.clear();
    queue.push_back(seed);
    // vtkPolyDataNormals' waves, one after the other, visit the polygons in this FIFO order.
    for (size_t head = 0; head < queue.size(); ++head)
    {
      const vtkIdType cell = queue[head];
      const vtkIdType n = cells.Size(cell);
      for (vtkIdType j = 0; j < n; ++j)
      {
        const vtkIdType p1 = corner(cell, n, j);
        const vtkIdType p2 = corner(cell, n, (j + 1) % n);
        // vtkPolyData::GetCellEdgeNeighbors(): the other polygons at p1 that hold p2.
        for (vtkIdType l = links.Offsets[p1]; l < links.Offsets[p1 + 1]; ++l)
        {
          const vtkIdType neighbor = links.Polygons[l];
          if (neighbor == cell || visited[neighbor] || !holds(neighbor, p2))
          {
            continue;
          }
          // Unvisited, so not turned yet: its stored order is its order.
          const vtkTypeInt64* nei = cells.Begin(neighbor);
          const vtkIdType m = cells.Size(neighbor);
          vtkIdType at = 0;
          while (at < m && nei[at] != p2)
          {
            ++at;
          }
          if (nei[(at + 1) % m] != p1)
          {
            turned[neighbor] = 1;
            ++flips;
          }
          visited[neighbor] = 1;
          queue.push_back(neighbor);
        }
      }
    }
  }
  if (flips == 0)
  {
    return polys;
  }
  auto oriented = vtkSmartPointer<vtkCellArray>::New();
  oriented->DeepCopy(polys);
  const Cells out(oriented);
  vtkSMPTools::For(0,
    out.Count,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType c = begin; c < end; ++c)
      {
        if (turned[c])
        {
          std::reverse(out.Begin(c), out.Begin(c) + out.Size(c));
        }
      }
    });
  return oriented;
}

//------------------------------------------------------------------------------
std::vector<float> PolygonNormals(vtkPoints* points, vtkCellArray* input)
{
  vtkSmartPointer<vtkCellArray> polys = With64BitStorage(input);
  const Cells cells(polys);
  const vtkToonPointCoordinates xyz(points);
  std::vector<float> cellNormals(3 * cells.Count);
  xyz.Dispatch(
    [&](const auto* x)
    {
      vtkSMPTools::For(0,
        cells.Count,
        [&](vtkIdType begin, vtkIdType end)
        {
          std::vector<vtkIdType> scratch;
          double n[3];
          for (vtkIdType c = begin; c < end; ++c)
          {
            vtkToonPointCoordinates::PolygonNormal(
              x, points, cells.Size(c), cells.Begin(c), scratch, n);
            for (int k = 0; k < 3; ++k)
            {
              cellNormals[3 * c + k] = static_cast<float>(n[k]);
            }
          }
        });
    });
  return cellNormals;
}

namespace
{
/// A new "Normals" array of count float triples.
vtkSmartPointer<vtkFloatArray> NewNormals(vtkIdType count)
{
  auto normals = vtkSmartPointer<vtkFloatArray>::New();
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(count);
  return normals;
}

/// vtkPolyDataNormals' point normal at p: its polygons' normals summed in polygon order, in
/// float, as vtkPolyDataNormals accumulates them, then normalised.
void SumAt(vtkIdType p, const PointPolygons& links, const std::vector<float>& cellNormals,
  float out[3])
{
  float sum[3] = { 0.0f, 0.0f, 0.0f };
  for (vtkIdType l = links.Offsets[p]; l < links.Offsets[p + 1]; ++l)
  {
    const float* n = cellNormals.data() + 3 * links.Polygons[l];
    sum[0] += n[0];
    sum[1] += n[1];
    sum[2] += n[2];
  }
  const double length = std::sqrt(static_cast<double>(sum[0]) * sum[0] +
    static_cast<double>(sum[1]) * sum[1] + static_cast<double>(sum[2]) * sum[2]);
  for (int k = 0; k < 3; ++k)
  {
    out[k] = length != 0.0 ? static_cast<float>(sum[k] / length) : sum[k];
  }
}

vtkSmartPointer<vtkFloatArray> SumNormals(
  vtkIdType count, const PointPolygons& links, const std::vector<float>& cellNormals)
{
  vtkSmartPointer<vtkFloatArray> normals = NewNormals(count);
  float* out = normals->GetPointer(0);
  vtkSMPTools::For(0,
    count,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType p = begin; p < end; ++p)
      {
        SumAt(p, links, cellNormals, out + 3 * p);
      }
    });
  return normals;
}

/**
 * WeightNormalsByAngle()'s normal at point, into sum: its triangles' unit normals, each
 * weighted by the triangle's angle there, summed in triangle order (so the sum is the one a
 * serial pass over the triangles makes, whatever the threads) and normalised. False when only
 * triangles without area use the point.
 */
bool AngleWeightedAt(vtkIdType point,
  const Cells& cells,
  const PointPolygons& links,
  const vtkToonPointCoordinates& xyz,
  double sum[3])
{
  sum[0] = sum[1] = sum[2] = 0.0;
  for (vtkIdType l = links.Offsets[point]; l < links.Offsets[point + 1]; ++l)
  {
    const vtkIdType c = links.Polygons[l];
    // A triangle that uses the point twice is listed twice; its corners count once.
    if (cells.Size(c) != 3 || (l > links.Offsets[point] && links.Polygons[l - 1] == c))
    {
      continue;
    }
    const vtkTypeInt64* pts = cells.Begin(c);
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      xyz.Get(pts[k], p[k]);
    }
    double e[3][3]; // e[k]: from corner k to corner k + 1
    for (int k = 0; k < 3; ++k)
    {
      for (int i = 0; i < 3; ++i)
      {
        e[k][i] = p[(k + 1) % 3][i] - p[k][i];
      }
    }
    double n[3];
    vtkMath::Cross(e[0], e[1], n);
    // Twice the triangle's area: the length of the cross product of any two of its edges.
    const double doubleArea = vtkMath::Normalize(n);
    if (doubleArea <= 0.0)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      if (pts[k] != point)
      {
        continue;
      }
      // The angle at corner k, between the edges to corners k + 1 and k - 1.
      const double angle = std::atan2(doubleArea, -vtkMath::Dot(e[k], e[(k + 2) % 3]));
      for (int i = 0; i < 3; ++i)
      {
        sum[i] += angle * n[i];
      }
    }
  }
  return vtkMath::Normalize(sum) > 0.0;
}

/**
 * The point normals of polys (64-bit storage) on points, weighted by angle (AngleWeightedAt()),
 * and vtkPolyDataNormals' (SumAt()) at the points that only triangles without area use.
 */
vtkSmartPointer<vtkFloatArray> AngleWeightedNormals(vtkPoints* points,
  vtkCellArray* polys,
  const PointPolygons& links,
  const std::vector<float>& cellNormals)
{
  const Cells cells(polys);
  const vtkToonPointCoordinates xyz(points);
  const vtkIdType count = points->GetNumberOfPoints();
  vtkSmartPointer<vtkFloatArray> normals = NewNormals(count);
  float* out = normals->GetPointer(0);
  vtkSMPTools::For(0,
    count,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType point = begin; point < end; ++point)
      {
        double sum[3];
        if (AngleWeightedAt(point, cells, links, xyz, sum))
        {
          for (int i = 0; i < 3; ++i)
          {
            out[3 * point + i] = static_cast<float>(sum[i]);
          }
        }
        else
        {
          SumAt(point, links, cellNormals, out + 3 * point);
        }
      }
    });
  return normals;
}
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkFloatArray> AveragedNormals(vtkPoints* points,
  vtkCellArray* polys,
  const PointPolygons& links,
  const std::vector<float>* polygonNormals)
{
  if (polygonNormals)
  {
    return SumNormals(points->GetNumberOfPoints(), links, *polygonNormals);
  }
  return SumNormals(points->GetNumberOfPoints(), links, PolygonNormals(points, polys));
}

//------------------------------------------------------------------------------
//------------------------------------------------------------------------------
vtkIdType MarkDuplicateTriangles(vtkCellArray* input,
  const PointPolygons& links,
  std::vector<unsigned char>& duplicate)
{
  vtkSmartPointer<vtkCellArray> polys = With64BitStorage(input);
  const Cells cells(polys);
  duplicate.assign(cells.Count, 0);
  if (polys->IsHomogeneous() != 3)
  {
    return -1;
  }
  const auto sorted = [&cells](vtkIdType c, vtkIdType out[3])
  {
    const vtkIdType* t = cells.Begin(c);
    std::copy(t, t + 3, out);
    std::sort(out, out + 3);
  };
  // A copy of triangle t uses t's smallest point, so it is among that point's polygons; the
  // links list them in increasing id, so the first equal one is found before t.
  std::atomic<vtkIdType> marked(0);
  vtkSMPTools::For(0,
    cells.Count,
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkIdType found = 0;
      for (vtkIdType t = begin; t < end; ++t)
      {
        vtkIdType mine[3];
        sorted(t, mine);
        for (vtkIdType l = links.Offsets[mine[0]]; l < links.Offsets[mine[0] + 1]; ++l)
        {
          const vtkIdType other = links.Polygons[l];
          if (other >= t)
          {
            break;
          }
          vtkIdType theirs[3];
          sorted(other, theirs);
          if (std::equal(mine, mine + 3, theirs))
          {
            duplicate[t] = 1;
            ++found;
            break;
          }
        }
      }
      marked += found;
    });
  return marked;
}

namespace
{
/// A polygon of a point's fan that gets a new point: the region it is in, after the first.
struct Replacement
{
  vtkIdType Point;
  vtkIdType Cell;
  int Region;
};

/**
 * Whether the count polygons around point are triangles that hold it once and two other
 * points; if so, sides[2 j] and sides[2 j + 1] are the points after and before point in
 * polygon around[j].
 */
bool TriangleFan(const Cells& cells,
  vtkIdType point,
  const vtkIdType* around,
  vtkIdType count,
  std::vector<vtkIdType>& sides)
{
  sides.resize(2 * count);
  for (vtkIdType j = 0; j < count; ++j)
  {
    const vtkIdType c = around[j];
    if (cells.Size(c) != 3)
    {
      return false;
    }
    const vtkTypeInt64* t = cells.Begin(c);
    const int at = t[0] == point ? 0 : (t[1] == point ? 1 : 2);
    const vtkIdType after = t[(at + 1) % 3];
    const vtkIdType before = t[(at + 2) % 3];
    if (after == point || before == point || after == before)
    {
      return false;
    }
    sides[2 * j] = after;
    sides[2 * j + 1] = before;
  }
  return true;
}

/**
 * vtkPolyDataNormals::MarkAndSplit's regions around point for any polygons: region[j] (all
 * -1 on entry) gets the region of the point's j-th polygon; smooth(a, b) says whether
 * polygons a and b meet below the feature angle. Returns the number of regions.
 */
template <typename Smooth>
int GeneralRegions(const Cells& cells,
  vtkIdType point,
  const vtkIdType* around,
  vtkIdType count,
  const Smooth& smooth,
  std::vector<int>& region)
{
  const auto indexOf = [&](vtkIdType cell)
  { return std::find(around, around + count, cell) - around; };
  // The one other polygon at point that holds other, or -1 when none or several.
  const auto edgeNeighbor = [&](vtkIdType cell, vtkIdType other)
  {
    vtkIdType found = -1;
    int number = 0;
    for (vtkIdType j = 0; j < count; ++j)
    {
      const vtkIdType c = around[j];
      if (c == cell)
      {
        continue;
      }
      const vtkIdType* b = cells.Begin(c);
      if (std::find(b, b + cells.Size(c), other) != b + cells.Size(c))
      {
        found = c;
        ++number;
      }
    }
    return number == 1 ? found : -1;
  };
  // Where point is in cell (the first place when it is there twice).
  const auto spotOf = [&](vtkIdType cell)
  {
    const vtkIdType* b = cells.Begin(cell);
    return std::find(b, b + cells.Size(cell), point) - b;
  };
  int regions = 0;
  for (vtkIdType j = 0; j < count; ++j)
  {
    if (region[j] >= 0)
    {
      continue;
    }
    region[j] = regions;
    const vtkIdType seed = around[j];
    const vtkIdType* pts = cells.Begin(seed);
    const vtkIdType n = cells.Size(seed);
    const vtkIdType spot = spotOf(seed);
    vtkIdType neighbors[2];
    if (spot == 0)
    {
      neighbors[0] = pts[1];
      neighbors[1] = pts[n - 1];
    }
    else if (spot == n - 1)
    {
      neighbors[0] = pts[spot - 1];
      neighbors[1] = pts[0];
    }
    else
    {
      neighbors[0] = pts[spot + 1];
      neighbors[1] = pts[spot - 1];
    }
    for (const vtkIdType start : neighbors)
    {
      vtkIdType cell = seed;
      vtkIdType nei = start;
      while (cell >= 0)
      {
        const vtkIdType next = edgeNeighbor(cell, nei);
        const vtkIdType at = next >= 0 ? indexOf(next) : -1;
        if (next < 0 || region[at] >= 0 || !smooth(cell, next))
        {
          break; // a border, a non-manifold edge, visited already, or a feature edge
        }
        region[at] = regions;
        cell = next;
        const vtkIdType* q = cells.Begin(cell);
        const vtkIdType m = cells.Size(cell);
        const vtkIdType s = spotOf(cell);
        if (s == 0)
        {
          nei = q[1] != nei ? q[1] : q[m - 1];
        }
        else if (s == m - 1)
        {
          nei = q[s - 1] != nei ? q[s - 1] : q[0];
        }
        else
        {
          nei = q[s + 1] != nei ? q[s + 1] : q[s - 1];
        }
      }
    }
    ++regions;
  }
  return regions;
}
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> SplitNormals(vtkPolyData* surface,
  bool splitting,
  double featureAngle,
  bool angleWeighted,
  const PointPolygons* surfaceLinks,
  const std::vector<float>* polygonNormals)
{
  vtkPoints* inPoints = surface->GetPoints();
  if (!inPoints || surface->GetNumberOfCells() != surface->GetNumberOfPolys())
  {
    return nullptr;
  }
  const vtkIdType numPoints = surface->GetNumberOfPoints();
  // The polygons are copied only when points split (most smooth meshes split none).
  vtkSmartPointer<vtkCellArray> polys = With64BitStorage(surface->GetPolys());
  const Cells cells(polys);
  PointPolygons built;
  if (!surfaceLinks)
  {
    built.Build(polys, numPoints);
    surfaceLinks = &built;
  }
  const PointPolygons& links = *surfaceLinks;

  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->GetCellData()->PassData(surface->GetCellData());
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyNormalsOff();
  // Splitting moves no point, so the polygons keep these normals on the split points.
  std::vector<float> ownNormals;
  if (!polygonNormals)
  {
    ownNormals = PolygonNormals(inPoints, polys);
  }
  const std::vector<float>& cellNormals = polygonNormals ? *polygonNormals : ownNormals;
  const auto finish =
    [&](vtkPoints* points, vtkCellArray* finalPolys, const PointPolygons& finalLinks)
  {
    output->SetPoints(points);
    output->SetPolys(finalPolys);
    vtkSmartPointer<vtkFloatArray> normals = angleWeighted
      ? AngleWeightedNormals(points, finalPolys, finalLinks, cellNormals)
      : SumNormals(points->GetNumberOfPoints(), finalLinks, cellNormals);
    outPD->SetNormals(normals);
    return output;
  };
  if (!splitting)
  {
    outPD->PassData(surface->GetPointData());
    return finish(inPoints, polys, links);
  }

  const double cosAngle = std::cos(vtkMath::RadiansFromDegrees(featureAngle));

  // vtkPolyDataNormals::MarkAndSplit: around each point, the polygons are grouped into
  // regions that meet across manifold edges whose normals differ by less than the feature
  // angle; region[j] is the region of the point's j-th polygon. Regions after the first get
  // new points.
  // Each thread lists, in point order, every polygon of a region after the first.
  vtkSMPThreadLocal<std::vector<Replacement>> replacements;
  const auto smooth = [&](vtkIdType cell, vtkIdType next)
  {
    const float* a = cellNormals.data() + 3 * cell;
    const float* b = cellNormals.data() + 3 * next;
    return static_cast<double>(a[0]) * b[0] + static_cast<double>(a[1]) * b[1] +
      static_cast<double>(a[2]) * b[2] >
      cosAngle;
  };
  vtkSMPTools::For(0,
    numPoints,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<Replacement>& found = replacements.Local();
      std::vector<int> region;
      std::vector<vtkIdType> sides;
      for (vtkIdType point = begin; point < end; ++point)
      {
        const vtkIdType* around = links.Polygons.data() + links.Offsets[point];
        const vtkIdType count = links.Offsets[point + 1] - links.Offsets[point];
        if (count <= 1)
        {
          continue;
        }
        region.assign(count, -1);
        int regions = 0;
        if (TriangleFan(cells, point, around, count, sides))
        {
          // The walk below, on the fan's sides: the polygons that hold a point are the
          // ones whose sides hold it, and the fan's polygons are distinct.
          const auto sideNeighbor = [&](vtkIdType j, vtkIdType other)
          {
            vtkIdType at = -1;
            int number = 0;
            for (vtkIdType k = 0; k < count; ++k)
            {
              if (k != j && (sides[2 * k] == other || sides[2 * k + 1] == other))
              {
                at = k;
                ++number;
              }
            }
            return number == 1 ? at : -1;
          };
          for (vtkIdType j = 0; j < count; ++j)
          {
            if (region[j] >= 0)
            {
              continue;
            }
            region[j] = regions;
            for (int side = 0; side < 2; ++side)
            {
              vtkIdType at = j;
              vtkIdType nei = sides[2 * j + side];
              for (;;)
              {
                const vtkIdType next = sideNeighbor(at, nei);
                if (next < 0 || region[next] >= 0 || !smooth(around[at], around[next]))
                {
                  break;
                }
                region[next] = regions;
                at = next;
                nei = sides[2 * at] != nei ? sides[2 * at] : sides[2 * at + 1];
              }
            }
            ++regions;
          }
        }
        else
        {
          regions = GeneralRegions(cells, point, around, count, smooth, region);
        }
        if (regions <= 1)
        {
          continue;
        }
        for (vtkIdType j = 0; j < count; ++j)
        {
          if (region[j] > 0)
          {
            found.push_back({ point, around[j], region[j] });
          }
        }
      }
    });

  std::vector<Replacement> replace;
  for (const std::vector<Replacement>& found : replacements)
  {
    replace.insert(replace.end(), found.begin(), found.end());
  }
  if (replace.empty())
  {
    outPD->PassData(surface->GetPointData());
    return finish(inPoints, polys, links);
  }
  // Point order; a point's polygons stay in the order the thread listed them.
  std::stable_sort(replace.begin(),
    replace.end(),
    [](const Replacement& a, const Replacement& b) { return a.Point < b.Point; });
  vtkNew<vtkCellArray> splitPolys;
  splitPolys->DeepCopy(polys);
  const Cells split(splitPolys);

  // New points in point order, as vtkPolyDataNormals numbers them.
  std::vector<vtkIdType> from(numPoints);
  std::iota(from.begin(), from.end(), 0);
  vtkIdType last = numPoints;
  for (size_t r = 0; r < replace.size(); ++r)
  {
    const Replacement& entry = replace[r];
    if (r == 0 || replace[r - 1].Point != entry.Point)
    {
      last = static_cast<vtkIdType>(from.size());
    }
    const vtkIdType id = last + entry.Region - 1;
    if (id >= static_cast<vtkIdType>(from.size()))
    {
      from.resize(id + 1, entry.Point);
    }
    vtkTypeInt64* b = split.Begin(entry.Cell);
    *std::find(b, b + split.Size(entry.Cell), entry.Point) = id;
  }
  const vtkIdType numNew = static_cast<vtkIdType>(from.size());
  vtkNew<vtkPoints> newPoints;
  newPoints->SetDataType(inPoints->GetDataType());
  newPoints->SetNumberOfPoints(numNew);
  vtkDataArray* inData = inPoints->GetData();
  vtkDataArray* outData = newPoints->GetData();
  vtkSMPTools::For(0,
    numNew,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType p = begin; p < end; ++p)
      {
        outData->SetTuple(p, from[p], inData);
      }
    });
  vtkNew<vtkIdList> fromIds;
  fromIds->SetNumberOfIds(numNew);
  std::copy(from.begin(), from.end(), fromIds->begin());
  vtkNew<vtkIdList> toIds;
  toIds->SetNumberOfIds(numNew);
  std::iota(toIds->begin(), toIds->end(), 0);
  outPD->CopyAllocate(surface->GetPointData(), numNew);
  outPD->CopyData(surface->GetPointData(), fromIds, toIds);
  splitPolys->Modified();
  PointPolygons newLinks;
  newLinks.Build(splitPolys, numNew);
  return finish(newPoints, splitPolys, newLinks);
}

namespace
{
/**
 * WeightNormalsByAngle() on polys (64-bit storage) with their links, writing into weighted,
 * where the points that only triangles without area use keep what they hold.
 */
void WeightByAngle(vtkPoints* points,
  vtkCellArray* polys,
  const PointPolygons& links,
  vtkDataArray* weighted)
{
  const Cells cells(polys);
  const vtkToonPointCoordinates xyz(points);
  vtkSMPTools::For(0,
    points->GetNumberOfPoints(),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType point = begin; point < end; ++point)
      {
        double sum[3];
        if (AngleWeightedAt(point, cells, links, xyz, sum))
        {
          weighted->SetTuple(point, sum);
        }
      }
    });
}
}

//------------------------------------------------------------------------------
void WeightNormalsByAngle(vtkPolyData* triangles, const PointPolygons* links)
{
  vtkDataArray* normals = triangles->GetPointData()->GetNormals();
  vtkPoints* points = triangles->GetPoints();
  if (!normals || !points || normals->GetNumberOfComponents() != 3)
  {
    return;
  }
  vtkSmartPointer<vtkCellArray> polys = With64BitStorage(triangles->GetPolys());
  PointPolygons built;
  if (!links)
  {
    built.Build(polys, triangles->GetNumberOfPoints());
    links = &built;
  }
  // A copy: the normals may be shared with another data set.
  vtkSmartPointer<vtkDataArray> weighted =
    vtkSmartPointer<vtkDataArray>::Take(normals->NewInstance());
  weighted->DeepCopy(normals);
  WeightByAngle(points, polys, *links, weighted);
  triangles->GetPointData()->SetNormals(weighted);
}
}
