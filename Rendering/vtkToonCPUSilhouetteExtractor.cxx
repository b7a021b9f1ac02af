// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonCPUSilhouetteExtractor.h"
#include "vtkToonEdgeSegmentFilter.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataSetAttributes.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProp3D.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkToonLargeBuffer.h"
#include "vtkToonPointCoordinates.h"
#include "vtkToonTopologySurfaceFilter.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>
#include <vector>

// Why the per-view pass looks the way it does: vtkPolyDataSilhouette walks a std::map of edges
// and reads two points per edge through vtkPoints at every view. Here a view walks the edge
// table's flat arrays in order (the polygons and flags of each edge, its two point ids), reads
// the two points from the coordinates themselves and the polygon normals, which neighbouring
// edges share, computed once per surface and kept in float. The arithmetic is
// vtkPolyDataSilhouette's, in the same order and in double precision, and where a float
// normal leaves a sign in doubt the double normals are computed again (FloatRounding), so an
// edge on the edge of turning away is decided as it decides it.
//
// Why the per-surface work is so little (measured with toon-bench --only=view, llvmpipe, two
// cores of a virtual machine, where a first touch of a 4 KiB page cost about 11 us): an
// earlier version kept the candidate edges with their midpoints (48 bytes each), the polygons'
// usable-area flags and the kept edges in arrays of its own, built in serial loops through
// vtkPoints; at 2M triangles its first update on a surface with an edge table took 450 ms,
// mostly page faults, against vtkPolyDataSilhouette's 820 ms. Now a surface costs its polygon
// normals (one parallel pass over the coordinates, on 2 MiB pages) and one parallel pass over
// the edges for the creases and borders, whose usable-area test runs only for the few edges
// whose normals differ by more than the feature angle.

vtkStandardNewMacro(vtkToonCPUSilhouetteExtractor);

namespace
{
// The smooth silhouette of one view: its points (the zeros of n . v on the edges), their
// interpolated normals, and its segments, each between two of those points, with the
// direction that is outside the object on screen.
struct SmoothLines
{
  std::vector<glm::dvec3> Points;
  std::vector<glm::dvec3> Normals;
  std::vector<std::array<vtkIdType, 2>> Segments;
  std::vector<glm::dvec3> Outwards;
};

// Loops over fewer items than this run in the calling thread. On small surfaces (toon-bench's
// actors of 1,000 triangles, drawn by the thousand) handing a loop to vtkSMPTools's threads
// cost more than the loop: counted with scripts/count-actor-frames.sh (callgrind).
constexpr vtkIdType SerialBelow = 16384;

template <typename Body>
void ParallelFor(vtkIdType first, vtkIdType last, Body&& body)
{
  if (last - first < SerialBelow)
  {
    if (last > first)
    {
      body(first, last);
    }
    return;
  }
  vtkSMPTools::For(first, last, body);
}

// A polygon's normal as vtkPolygon::ComputeNormal gives it, from the coordinates x (the
// values of points) and the polygons' offsets and connectivity (either storage width).
template <typename P, typename Id>
struct ExactNormals
{
  const P* X;
  vtkPoints* Points;
  const Id* Offsets;
  const Id* Connectivity;

  glm::dvec3 operator()(vtkIdType f, std::vector<vtkIdType>& scratch) const
  {
    const vtkIdType first = static_cast<vtkIdType>(this->Offsets[f]);
    const vtkIdType n = static_cast<vtkIdType>(this->Offsets[f + 1]) - first;
    double normal[3] = { 0.0, 0.0, 0.0 };
    vtkToonPointCoordinates::PolygonNormal(
      this->X, this->Points, n, this->Connectivity + first, scratch, normal);
    return glm::dvec3(normal[0], normal[1], normal[2]);
  }
};

// Calls work(exact) with the ExactNormals of the polygons polys of points, whose coordinates
// are coordinates.
template <typename Work>
void DispatchExactNormals(
  const vtkToonPointCoordinates& coordinates, vtkPoints* points, vtkCellArray* polys, Work&& work)
{
  coordinates.Dispatch(
    [&](const auto* x)
    {
      using P = std::remove_cv_t<std::remove_pointer_t<decltype(x)>>;
      if (polys->IsStorage64Bit())
      {
        work(ExactNormals<P, vtkTypeInt64>{ x, points,
          polys->GetOffsetsArray64()->GetPointer(0),
          polys->GetConnectivityArray64()->GetPointer(0) });
      }
      else
      {
        work(ExactNormals<P, vtkTypeInt32>{ x, points,
          polys->GetOffsetsArray32()->GetPointer(0),
          polys->GetConnectivityArray32()->GetPointer(0) });
      }
    });
}

// The polygon normals are kept in single precision (12 bytes a polygon instead of 24: 12 MB
// of toon-render's peak at 1M triangles, against issue 9's memory target), but every decision
// is the one the double normals give: a value computed from the float normals decides only
// when it lies further from the threshold than the rounding can move it; otherwise the two
// polygons' double normals are computed again, as vtkPolyDataSilhouette computes them. Why
// the bound holds: the normals are unit (or zero), and rounding one to float moves each
// component by at most 2^-24 of it, so its dot with v moves by at most 2^-24 (|vx| + |vy| +
// |vz|); double arithmetic adds a few 2^-53 of that to either dot. One bound serves a whole
// view: the largest such sum over the surface's bounding box. Values under 1e-150 are
// computed again too, so that no product of two underflows. Few values fall within the
// bound (polygons seen within about 1e-7 radians of edge-on, times the surface's size over
// their distance from the eye), so few normals are computed again.
constexpr double FloatRounding = 1.0 / 8388608.0; // 2^-23: over 2^-24 plus double rounding

// How far from zero a dot of v with a float normal must lie to have the double normal's
// sign, for every v from a point in bounds to the eye (or for v = eye, when bounds is null).
double SignBound(const glm::dvec3& eye, const double* bounds)
{
  double sum = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    sum += bounds
      ? std::max(std::abs(eye[i] - bounds[2 * i]), std::abs(eye[i] - bounds[2 * i + 1]))
      : std::abs(eye[i]);
  }
  return std::max(FloatRounding * sum, 1e-150);
}

// v . n in vtkPolyDataSilhouette's order, for a float or a double normal n.
template <typename N>
double Dot(const glm::dvec3& v, const N& n)
{
  return v.x * n.x + v.y * n.y + v.z * n.z;
}

// vtkPolyDataSilhouette's vector from the middle of the edge between points a and b (of the
// coordinates x) to the eye, in its order.
template <typename P, typename Id>
glm::dvec3 MiddleToEye(const glm::dvec3& eye, const P* x, Id a, Id b)
{
  const P* pa = x + 3 * a;
  const P* pb = x + 3 * b;
  return glm::dvec3(eye.x - ((static_cast<double>(pa[0]) + static_cast<double>(pb[0])) * 0.5),
    eye.y - ((static_cast<double>(pa[1]) + static_cast<double>(pb[1])) * 0.5),
    eye.z - ((static_cast<double>(pa[2]) + static_cast<double>(pb[2])) * 0.5));
}

// The silhouette edges among edges [begin, end) of the table, appended to found: those whose
// two polygons lie on opposite sides of the viewer, as seen from the edge's middle (x, the
// point coordinates; view, the eye) or along the view (facing, each polygon's dot with the
// view direction, view). Not candidates: one-way edges (vtkPolyDataSilhouette sees one polygon
// there) and edges of ghost polygons only. An edge without two polygons, or with a polygon
// without a normal (vtkPolyDataSilhouette's "winged" test), has a zero d1 or d2, so
// d1 * d2 < 0 fails there. Id: the edge table's id type (vtkTypeInt32 or vtkIdType).
// Edges whose decision the float normals leave in doubt go to doubtful, for
// DecideExactly(): a loop without that work in it ran faster (a camera change at 1M
// triangles, 3.3 ms against 3.9 with the double normals computed in the loop; 2.9 with the
// double normals kept).
template <bool Parallel, typename P, typename Id>
void FindSilhouettes(vtkIdType begin, vtkIdType end, const P* x, const Id* pointIds,
  const Id* faceIds, const unsigned char* flags, const glm::vec3* normals,
  const double* facing, const glm::dvec3 view, double bound, std::vector<vtkIdType>& found,
  std::vector<vtkIdType>& doubtful)
{
  constexpr unsigned char notCandidate =
    vtkToonTopologySurfaceFilter::OneWayEdge | vtkToonTopologySurfaceFilter::GhostEdge;
  for (vtkIdType e = begin; e < end; ++e)
  {
    const vtkIdType left = faceIds[2 * e];
    const vtkIdType right = faceIds[2 * e + 1];
    if (left < 0 || right < 0 || (flags[e] & notCandidate))
    {
      continue;
    }
    double d1, d2;
    if (Parallel)
    {
      // Each is certain in sign (and over 1e-150) or made from the double normal; a product
      // that may have underflowed is left to the double normals.
      d1 = facing[left];
      d2 = facing[right];
      if (d1 != 0.0 && d2 != 0.0 && std::abs(d1 * d2) < 1e-280)
      {
        doubtful.push_back(e);
        continue;
      }
    }
    else
    {
      const glm::dvec3 v = MiddleToEye(view, x, pointIds[2 * e], pointIds[2 * e + 1]);
      d1 = Dot(v, normals[left]);
      d2 = Dot(v, normals[right]);
      if (!(std::min(std::abs(d1), std::abs(d2)) > bound))
      {
        doubtful.push_back(e);
        continue;
      }
    }
    if (d1 * d2 < 0)
    {
      found.push_back(e);
    }
  }
}

// FindSilhouettes() for the edges [first, last), on the double normals (exact).
template <bool Parallel, typename P, typename Id, typename Exact>
void DecideExactly(const vtkIdType* first, const vtkIdType* last, const P* x, const Id* pointIds,
  const Id* faceIds, const Exact& exact, const glm::dvec3 view,
  std::vector<vtkIdType>& found)
{
  std::vector<vtkIdType> scratch;
  for (const vtkIdType* edge = first; edge < last; ++edge)
  {
    const vtkIdType e = *edge;
    const glm::dvec3 v =
      Parallel ? view : MiddleToEye(view, x, pointIds[2 * e], pointIds[2 * e + 1]);
    const double d1 = Dot(v, exact(faceIds[2 * e], scratch));
    const double d2 = Dot(v, exact(faceIds[2 * e + 1], scratch));
    if (d1 * d2 < 0)
    {
      found.push_back(e);
    }
  }
}
}

struct vtkToonCPUSilhouetteExtractor::Internals
{
  // What the per-surface arrays were made from.
  vtkPolyData* Input = nullptr; // compared only
  vtkMTimeType InputTime = 0;
  // The surface with its edge table: the input, or a shallow copy given a table.
  vtkSmartPointer<vtkPolyData> Surface;
  // The edge table's id arrays, of either width: read with VisitEdgeIds().
  vtkSmartPointer<vtkDataArray> EdgePoints;
  vtkSmartPointer<vtkDataArray> EdgeFaces;
  vtkSmartPointer<vtkUnsignedCharArray> EdgeFlags;
  // Per polygon: vtkPolygon::ComputeNormal's normal, rounded to float (see FloatRounding).
  vtkToonLargeBuffer::Pointer<glm::vec3> Normals;
  vtkIdType Faces = 0;
  vtkIdType Edges = 0;
  vtkToonPointCoordinates Coordinates;

  // The view-independent edges (sorted by edge id) and what they were made for.
  std::vector<vtkIdType> StaticEdges;
  std::vector<unsigned char> StaticKinds;
  double StaticAngle = -1.0;
  vtkMTimeType StaticTime = 0; // InputTime of the surface they were made for
  bool StaticValid = false;

  // Per view: the silhouettes each thread found.
  vtkSMPThreadLocal<std::vector<vtkIdType>> Found;
  // Per view: the edges whose float normals left the decision in doubt, per thread and all.
  vtkSMPThreadLocal<std::vector<vtkIdType>> Doubtful;
  std::vector<vtkIdType> AllDoubtful;
  std::vector<double> Facing; // parallel projection: each polygon's dot with the view

  // Smooth silhouettes, per input surface (made at the first smooth view): the points and
  // their unit normals, the polygons (offsets and point ids) and, per polygon corner, the
  // edge from it to the next corner (-1 for a repeated point), and which polygons are ghosts.
  bool SmoothValid = false;
  std::vector<glm::dvec3> Points;
  std::vector<glm::dvec3> PointNormals;
  std::vector<vtkIdType> PolygonOffsets;
  std::vector<vtkIdType> PolygonPoints;
  std::vector<vtkIdType> CornerEdges;
  std::vector<unsigned char> Ghosts;
  // Per smooth view: each point's n . v, the polygons that the silhouette crosses, and per
  // edge the output point of its zero (-1 when none; put back to -1 after each view).
  std::vector<double> PointFacing;
  vtkSMPThreadLocal<std::vector<vtkIdType>> FoundPolygons;
  std::vector<vtkIdType> EdgeZeros;
  // Per smooth view: each input point's output point (-1; put back after each view).
  std::vector<vtkIdType> PointMap;

  void Build(vtkPolyData* input);
  void BuildStatic(double featureAngle);
  void BuildSmooth(vtkPolyData* input);
  void ExtractEdges(const glm::dvec3& origin, const glm::dvec3& vector, bool parallel,
    std::vector<vtkIdType>& silhouettes);
  void ExtractSmooth(const glm::dvec3& origin, const glm::dvec3& vector, bool parallel,
    double liftEdges, SmoothLines& lines);

  // Calls work(exact, pointIds, faceIds) with the surface's ExactNormals and its edge table's
  // point and polygon ids, each of its stored type.
  template <typename Work>
  void DispatchSurface(Work&& work)
  {
    DispatchExactNormals(this->Coordinates, this->Surface->GetPoints(), this->Surface->GetPolys(),
      [&](const auto& exact)
      {
        vtkToonTopologySurfaceFilter::VisitEdgeIds(this->EdgePoints, this->EdgeFaces,
          [&](const auto* pointIds, const auto* faceIds) { work(exact, pointIds, faceIds); });
      });
  }
};

//------------------------------------------------------------------------------
void vtkToonCPUSilhouetteExtractor::Internals::Build(vtkPolyData* input)
{
  this->Normals.reset();
  this->Faces = 0;
  this->Edges = 0;
  this->StaticValid = false;
  this->SmoothValid = false;
  this->Surface = input;
  if (!vtkToonTopologySurfaceFilter::HasEdgeTable(input))
  {
    this->Surface = vtkSmartPointer<vtkPolyData>::New();
    this->Surface->ShallowCopy(input);
    vtkToonTopologySurfaceFilter::AddEdgeTable(this->Surface);
  }
  this->EdgePoints = vtkToonTopologySurfaceFilter::GetEdgePoints(this->Surface);
  this->EdgeFaces = vtkToonTopologySurfaceFilter::GetEdgeFaces(this->Surface);
  this->EdgeFlags = vtkToonTopologySurfaceFilter::GetEdgeFlags(this->Surface);
  vtkPoints* points = input->GetPoints();
  vtkCellArray* polys = input->GetPolys();
  if (!points || !polys || polys->GetNumberOfCells() == 0 || !this->EdgePoints)
  {
    return;
  }

  const vtkIdType faces = polys->GetNumberOfCells();
  this->Normals = vtkToonLargeBuffer::Make<glm::vec3>(faces);
  if (!this->Normals)
  {
    return;
  }
  this->Coordinates.Set(points);
  glm::vec3* normals = this->Normals.get();
  DispatchExactNormals(this->Coordinates, points, polys,
    [&](const auto& exact)
    {
      ParallelFor(0, faces,
        [&](vtkIdType begin, vtkIdType end)
        {
          std::vector<vtkIdType> scratch;
          for (vtkIdType f = begin; f < end; ++f)
          {
            normals[f] = glm::vec3(exact(f, scratch));
          }
        });
    });
  this->Faces = faces;
  this->Edges = this->EdgePoints->GetNumberOfTuples();
}

//------------------------------------------------------------------------------
void vtkToonCPUSilhouetteExtractor::Internals::BuildStatic(double featureAngle)
{
  this->StaticEdges.clear();
  this->StaticKinds.clear();
  this->StaticAngle = featureAngle;
  this->StaticValid = true;
  if (this->Edges == 0 || this->Faces == 0)
  {
    return;
  }
  const double creaseCos = std::cos(vtkMath::RadiansFromDegrees(featureAngle));
  const unsigned char* flags = this->EdgeFlags->GetPointer(0);
  const glm::vec3* normals = this->Normals.get();
  vtkPoints* points = this->Surface->GetPoints();
  vtkCellArray* polys = this->Surface->GetPolys();
  // Each thread's kept edges, as (edge, kind); a crease's polygons are tested for a usable
  // area (the crease test's degeneracy rule, on Newell's area vector) only when their normals
  // differ by more than the angle, which few do.
  vtkSMPThreadLocal<std::vector<std::pair<vtkIdType, unsigned char>>> kept;
  vtkSMPThreadLocal<vtkSmartPointer<vtkIdList>> scratch;
  auto usable = [&](vtkIdType f)
  {
    vtkSmartPointer<vtkIdList>& ids = scratch.Local();
    if (!ids)
    {
      ids = vtkSmartPointer<vtkIdList>::New();
    }
    polys->GetCellAtId(f, ids);
    double area[3];
    return vtkToonEdgeSegmentFilter::ComputeUsableArea(
      points, ids->GetNumberOfIds(), ids->GetPointer(0), area);
  };
  this->DispatchSurface(
    [&](const auto& exact, const auto*, const auto* faceIds)
    {
      // Whether polygons p and q meet at more than the feature angle, as their double normals
      // decide it (see FloatRounding: the dot of two rounded unit normals moves by at most twice
      // 2^-24).
      auto steep = [&](vtkIdType p, vtkIdType q, std::vector<vtkIdType>& ids)
      {
        const double dot = glm::dot(glm::dvec3(normals[p]), glm::dvec3(normals[q]));
        const double bound = 2.0 * FloatRounding;
        if (dot < creaseCos - bound || dot > creaseCos + bound)
        {
          return dot < creaseCos;
        }
        return glm::dot(exact(p, ids), exact(q, ids)) < creaseCos;
      };
      ParallelFor(0, this->Edges,
        [&](vtkIdType begin, vtkIdType end)
        {
          auto& mine = kept.Local();
          std::vector<vtkIdType> ids;
          for (vtkIdType e = begin; e < end; ++e)
          {
            if (flags[e] & vtkToonTopologySurfaceFilter::GhostEdge)
            {
              // The ghost-cell rule: an edge of ghost polygons only is the neighbour's to draw.
              continue;
            }
            const int count = flags[e] & vtkToonTopologySurfaceFilter::FaceCountMask;
            unsigned char kind = 255;
            if (count == 1)
            {
              kind = BorderEdge;
            }
            else if (count >= 3)
            {
              kind = NonManifoldEdge;
            }
            else
            {
              const vtkIdType p = faceIds[2 * e];
              const vtkIdType q = faceIds[2 * e + 1];
              if (p >= 0 && q >= 0 && steep(p, q, ids) && usable(p) && usable(q))
              {
                kind = CreaseEdge;
              }
            }
            if (kind != 255)
            {
              mine.emplace_back(e, kind);
            }
          }
        });
    });
  std::vector<std::pair<vtkIdType, unsigned char>> all;
  for (auto& mine : kept)
  {
    all.insert(all.end(), mine.begin(), mine.end());
  }
  std::sort(all.begin(), all.end());
  this->StaticEdges.reserve(all.size());
  this->StaticKinds.reserve(all.size());
  for (const auto& edge : all)
  {
    this->StaticEdges.push_back(edge.first);
    this->StaticKinds.push_back(edge.second);
  }
}

//------------------------------------------------------------------------------
void vtkToonCPUSilhouetteExtractor::Internals::BuildSmooth(vtkPolyData* input)
{
  this->SmoothValid = true;
  this->Points.clear();
  this->PointNormals.clear();
  this->PolygonOffsets.clear();
  this->PolygonPoints.clear();
  this->CornerEdges.clear();
  this->Ghosts.clear();
  this->EdgeZeros.clear();
  vtkPoints* points = input->GetPoints();
  vtkCellArray* polys = input->GetPolys();
  if (!points || !polys || this->Faces == 0 || !this->EdgePoints)
  {
    return;
  }
  const vtkIdType pointCount = points->GetNumberOfPoints();
  const vtkIdType faces = polys->GetNumberOfCells();
  const vtkIdType edges = this->EdgePoints->GetNumberOfTuples();

  this->Points.resize(pointCount);
  this->PointNormals.assign(pointCount, glm::dvec3(0.0));
  vtkDataArray* normals = input->GetPointData()->GetNormals();
  const bool given = normals && normals->GetNumberOfComponents() == 3 &&
    normals->GetNumberOfTuples() == pointCount;
  ParallelFor(0, pointCount,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType p = begin; p < end; ++p)
      {
        double x[3];
        points->GetPoint(p, x);
        this->Points[p] = glm::dvec3(x[0], x[1], x[2]);
        if (given)
        {
          normals->GetTuple(p, x);
          this->PointNormals[p] = glm::dvec3(x[0], x[1], x[2]);
        }
      }
    });

  // The polygons' offsets and point ids, copied from the cell array's own arrays.
  const vtkIdType corners = polys->GetNumberOfConnectivityIds();
  this->PolygonOffsets.resize(faces + 1);
  this->PolygonPoints.resize(corners);
  this->CornerEdges.resize(corners);
  auto copy = [this, faces, corners](auto* offsets, auto* connectivity)
  {
    ParallelFor(0, corners,
      [&](vtkIdType begin, vtkIdType end)
      {
        std::copy(connectivity + begin, connectivity + end, this->PolygonPoints.begin() + begin);
      });
    std::copy(offsets, offsets + faces + 1, this->PolygonOffsets.begin());
  };
  if (polys->IsStorage64Bit())
  {
    copy(polys->GetOffsetsArray64()->GetPointer(0), polys->GetConnectivityArray64()->GetPointer(0));
  }
  else
  {
    copy(polys->GetOffsetsArray32()->GetPointer(0), polys->GetConnectivityArray32()->GetPointer(0));
  }
  if (!given)
  {
    // Each point's polygon normals summed (unit normals: every polygon counts once).
    for (vtkIdType f = 0; f < faces; ++f)
    {
      for (vtkIdType c = this->PolygonOffsets[f]; c < this->PolygonOffsets[f + 1]; ++c)
      {
        this->PointNormals[this->PolygonPoints[c]] += glm::dvec3(this->Normals[f]);
      }
    }
  }
  ParallelFor(0, pointCount,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType p = begin; p < end; ++p)
      {
        const double length = glm::length(this->PointNormals[p]);
        this->PointNormals[p] = length > 0.0 && std::isfinite(length)
          ? this->PointNormals[p] / length
          : glm::dvec3(0.0);
      }
    });

  // Each corner's edge: the table lists edges by smaller point id, then larger, so the edges
  // of one smaller id are a sorted run.
  vtkToonTopologySurfaceFilter::VisitEdgeIds(this->EdgePoints, this->EdgeFaces,
    [&](const auto* edgePoints, const auto*)
    {
      std::vector<vtkIdType> runs(pointCount + 1, 0);
      for (vtkIdType e = 0; e < edges; ++e)
      {
        ++runs[edgePoints[2 * e] + 1];
      }
      for (vtkIdType p = 0; p < pointCount; ++p)
      {
        runs[p + 1] += runs[p];
      }
      ParallelFor(0, faces,
        [&](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType f = begin; f < end; ++f)
          {
            const vtkIdType first = this->PolygonOffsets[f];
            const vtkIdType n = this->PolygonOffsets[f + 1] - first;
            for (vtkIdType i = 0; i < n; ++i)
            {
              const vtkIdType a = this->PolygonPoints[first + i];
              const vtkIdType b = this->PolygonPoints[first + (i + 1) % n];
              vtkIdType edge = -1;
              if (a != b)
              {
                const vtkIdType low = std::min(a, b);
                const vtkIdType high = std::max(a, b);
                vtkIdType lo = runs[low];
                vtkIdType hi = runs[low + 1];
                while (lo < hi)
                {
                  const vtkIdType mid = (lo + hi) / 2;
                  if (edgePoints[2 * mid + 1] < high)
                  {
                    lo = mid + 1;
                  }
                  else
                  {
                    hi = mid;
                  }
                }
                edge = lo < runs[low + 1] && edgePoints[2 * lo + 1] == high ? lo : -1;
              }
              this->CornerEdges[first + i] = edge;
            }
          }
        });
    });

  this->Ghosts.assign(faces, 0);
  if (vtkUnsignedCharArray* ghosts = input->GetCellGhostArray())
  {
    // Polygons follow the vertices and lines in cell ids.
    const vtkIdType offset = input->GetNumberOfVerts() + input->GetNumberOfLines();
    for (vtkIdType f = 0; f < faces && offset + f < ghosts->GetNumberOfValues(); ++f)
    {
      this->Ghosts[f] =
        (ghosts->GetValue(offset + f) & vtkDataSetAttributes::DUPLICATECELL) ? 1 : 0;
    }
  }
  this->EdgeZeros.assign(edges, -1);
}

//------------------------------------------------------------------------------
void vtkToonCPUSilhouetteExtractor::Internals::ExtractSmooth(const glm::dvec3& origin,
  const glm::dvec3& vector,
  bool parallel,
  double liftEdges,
  SmoothLines& lines)
{
  const vtkIdType pointCount = static_cast<vtkIdType>(this->Points.size());
  const vtkIdType faces = static_cast<vtkIdType>(this->Ghosts.size());
  if (pointCount == 0 || faces == 0)
  {
    return;
  }
  // n . v at every point, v from the point to the eye (or against the view direction).
  this->PointFacing.resize(pointCount);
  ParallelFor(0, pointCount,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType p = begin; p < end; ++p)
      {
        const glm::dvec3 toEye = parallel ? -vector : origin - this->Points[p];
        this->PointFacing[p] = glm::dot(this->PointNormals[p], toEye);
      }
    });
  // The polygons whose points do not all face the same way.
  for (auto& found : this->FoundPolygons)
  {
    found.clear();
  }
  ParallelFor(0, faces,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<vtkIdType>& found = this->FoundPolygons.Local();
      for (vtkIdType f = begin; f < end; ++f)
      {
        if (this->Ghosts[f])
        {
          continue;
        }
        int front = 0;
        const vtkIdType first = this->PolygonOffsets[f];
        const vtkIdType last = this->PolygonOffsets[f + 1];
        for (vtkIdType c = first; c < last; ++c)
        {
          front += this->PointFacing[this->PolygonPoints[c]] > 0.0 ? 1 : 0;
        }
        if (front > 0 && front < last - first)
        {
          found.push_back(f);
        }
      }
    });
  std::vector<vtkIdType> crossed;
  for (auto& found : this->FoundPolygons)
  {
    crossed.insert(crossed.end(), found.begin(), found.end());
  }
  std::sort(crossed.begin(), crossed.end());

  // One segment per pair of sign changes around each polygon, between the zeros on its
  // edges; an edge's zero is made once, by the first polygon that reaches it.
  std::vector<vtkIdType> touched;
  auto zeroOf = [&](vtkIdType edge)
  {
    vtkIdType& zero = this->EdgeZeros[edge];
    if (zero < 0)
    {
      // Read as double (exact for ids below 2^53), whichever the table's id width: a view
      // reads few edges.
      const vtkIdType a = static_cast<vtkIdType>(this->EdgePoints->GetComponent(edge, 0));
      const vtkIdType b = static_cast<vtkIdType>(this->EdgePoints->GetComponent(edge, 1));
      const double ga = this->PointFacing[a];
      const double gb = this->PointFacing[b];
      const double t = ga / (ga - gb);
      zero = static_cast<vtkIdType>(lines.Points.size());
      // Lifted towards the eye along its view ray, which leaves it where it is on screen.
      const glm::dvec3 point = glm::mix(this->Points[a], this->Points[b], t);
      const glm::dvec3 toEye = parallel ? -vector : origin - point;
      const double toEyeLength = glm::length(toEye);
      const double height = liftEdges * glm::distance(this->Points[a], this->Points[b]);
      lines.Points.push_back(
        toEyeLength > 0.0 ? point + (height / toEyeLength) * toEye : point);
      lines.Normals.push_back(glm::mix(this->PointNormals[a], this->PointNormals[b], t));
      touched.push_back(edge);
    }
    return zero;
  };
  // Which side is out: at a silhouette the surface lies on the side its normal points away
  // from where it curves away from the normal along the view, that is where its front-facing
  // part is nearer to the eye than its back-facing part (the curve y = -k x^2 / 2 with normal
  // (k x, 1): n . v changes sign at x = 0, and the front side is the near one when k > 0). So
  // the outward vector is the normal, turned round where the back-facing points are the near
  // ones: right whatever the winding, since turning the normals round swaps front and back.
  auto depthOf = [&](const glm::dvec3& p)
  { return parallel ? glm::dot(p, vector) : glm::length(p - origin); };
  std::vector<vtkIdType> zeros;
  for (vtkIdType f : crossed)
  {
    zeros.clear();
    const vtkIdType first = this->PolygonOffsets[f];
    const vtkIdType n = this->PolygonOffsets[f + 1] - first;
    double depth[2] = { 0.0, 0.0 };
    int counts[2] = { 0, 0 };
    for (vtkIdType i = 0; i < n; ++i)
    {
      const vtkIdType p = this->PolygonPoints[first + i];
      const int side = this->PointFacing[p] > 0.0 ? 1 : 0;
      depth[side] += depthOf(this->Points[p]);
      ++counts[side];
    }
    const double turn = depth[1] / counts[1] <= depth[0] / counts[0] ? 1.0 : -1.0;
    for (vtkIdType i = 0; i < n; ++i)
    {
      const vtkIdType a = this->PolygonPoints[first + i];
      const vtkIdType b = this->PolygonPoints[first + (i + 1) % n];
      const vtkIdType edge = this->CornerEdges[first + i];
      if (edge >= 0 && (this->PointFacing[a] > 0.0) != (this->PointFacing[b] > 0.0))
      {
        zeros.push_back(zeroOf(edge));
      }
    }
    for (size_t z = 0; z + 1 < zeros.size(); z += 2)
    {
      if (zeros[z] != zeros[z + 1])
      {
        lines.Segments.push_back({ zeros[z], zeros[z + 1] });
        lines.Outwards.push_back(turn * (lines.Normals[zeros[z]] + lines.Normals[zeros[z + 1]]));
      }
    }
  }
  for (vtkIdType edge : touched)
  {
    this->EdgeZeros[edge] = -1;
  }
}

// Why smooth silhouette points are lifted (SmoothSilhouetteLift): the curve lies inside the
// triangles, and where the mesh's own silhouette reaches past it on screen (on a noisy
// surface, by up to a triangle), the triangles there are in front of the curve at depths that
// differ from it by up to about a triangle's size, far more than the lines' coincident
// offset, so they hid the inner part of the shifted line. Measured on TestToonOutlineSmooth's
// noisy sphere (3.6 pixel lines, llvmpipe), the ink's thickness across the contour in 120
// directions: on the surface, at least 1.5 pixels and under 3 in 19 directions; lifted by one
// edge length, at least 2.5 and under 3 in 11 (OpenGL's wide lines are thinner on diagonals).
// The lift is along the view ray, so the line keeps its place on screen, and a surface further
// in front (another part of the object) still hides it.

//------------------------------------------------------------------------------
vtkToonCPUSilhouetteExtractor::vtkToonCPUSilhouetteExtractor()
  : Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkToonCPUSilhouetteExtractor::~vtkToonCPUSilhouetteExtractor() = default;

//------------------------------------------------------------------------------
const char* vtkToonCPUSilhouetteExtractor::GetEdgeIdArrayName()
{
  return "ToonEdgeId";
}

//------------------------------------------------------------------------------
int vtkToonCPUSilhouetteExtractor::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!input || !output)
  {
    vtkErrorMacro("RequestData: the input and output must be vtkPolyData.");
    return 0;
  }
  return this->Execute(input, output) ? 1 : 0;
}

//------------------------------------------------------------------------------
bool vtkToonCPUSilhouetteExtractor::Extract(vtkPolyData* input, vtkPolyData* output)
{
  if (!input || !output)
  {
    vtkErrorMacro("Extract: the input and output must be vtkPolyData.");
    return false;
  }
  this->InvokeEvent(vtkCommand::StartEvent);
  const bool done = this->Execute(input, output);
  this->InvokeEvent(vtkCommand::EndEvent);
  return done;
}

//------------------------------------------------------------------------------
bool vtkToonCPUSilhouetteExtractor::Execute(vtkPolyData* input, vtkPolyData* output)
{
  Internals& internal = *this->Internal;
  output->Initialize();
  vtkPoints* points = input->GetPoints();
  if (!points)
  {
    return true;
  }

  if (input != internal.Input || input->GetMTime() != internal.InputTime)
  {
    ++this->EdgeTableBuildCount;
    internal.Build(input);
    internal.Input = input;
    internal.InputTime = input->GetMTime();
  }
  if (!internal.StaticValid || internal.StaticAngle != this->FeatureAngle)
  {
    internal.BuildStatic(this->FeatureAngle);
  }

  // Silhouette edges for this view, as vtkPolyDataSilhouette finds them, or the smooth
  // silhouette's segments.
  std::vector<vtkIdType> silhouettes;
  SmoothLines smooth;
  const bool smoothMode = this->SmoothSilhouettes;
  vtkCamera* camera = this->Camera;
  if (this->Silhouettes && camera &&
    internal.Faces > 0 && internal.Edges > 0)
  {
    double position[3], focal[3];
    camera->GetPosition(position);
    camera->GetFocalPoint(focal);
    if (vtkProp3D* prop = this->Prop3D)
    {
      // vtkPolyDataSilhouette's computation: the camera taken into the input's coordinates.
      // (n . v is the same in both for any affine matrix: normals go by its inverse transpose.)
      // The inverse and its products as vtkTransform computes them, without making one.
      double inverse[16];
      vtkMatrix4x4::Invert(prop->GetMatrix()->GetData(), inverse);
      for (double* point : { focal, position })
      {
        const double in[4] = { point[0], point[1], point[2], 1.0 };
        double out[4];
        vtkMatrix4x4::MultiplyPoint(inverse, in, out);
        std::copy(out, out + 3, point);
      }
    }
    const glm::dvec3 origin(position[0], position[1], position[2]);
    const glm::dvec3 vector(
      focal[0] - position[0], focal[1] - position[1], focal[2] - position[2]);
    const bool parallel = camera->GetParallelProjection() != 0;
    if (smoothMode)
    {
      if (!internal.SmoothValid)
      {
        internal.BuildSmooth(input);
      }
      internal.ExtractSmooth(origin, vector, parallel, this->SmoothSilhouetteLift, smooth);
    }
    else
    {
      internal.ExtractEdges(origin, vector, parallel, silhouettes);
    }
  }

  // The lines: silhouettes, then the kept edges that are not silhouettes.
  std::vector<vtkIdType> lineEdges = silhouettes;
  std::vector<unsigned char> lineKinds(silhouettes.size(), SilhouetteEdge);
  for (size_t i = 0; i < internal.StaticEdges.size(); ++i)
  {
    const unsigned char kind = internal.StaticKinds[i];
    const bool wanted = kind == BorderEdge ? this->Borders : this->Creases;
    if (wanted &&
      !std::binary_search(silhouettes.begin(), silhouettes.end(), internal.StaticEdges[i]))
    {
      lineEdges.push_back(internal.StaticEdges[i]);
      lineKinds.push_back(kind);
    }
  }
  const vtkIdType smoothCount = static_cast<vtkIdType>(smooth.Segments.size());
  const vtkIdType count = smoothCount + static_cast<vtkIdType>(lineEdges.size());
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(count + 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(2 * count);
  vtkNew<vtkUnsignedCharArray> kinds;
  kinds->SetName(GetEdgeKindArrayName());
  kinds->SetNumberOfValues(count);
  vtkNew<vtkIdTypeArray> edgeIds;
  edgeIds->SetName(GetEdgeIdArrayName());
  edgeIds->SetNumberOfValues(count);
  for (vtkIdType i = 0; i <= count; ++i)
  {
    offsets->SetValue(i, 2 * i);
  }
  if (!smoothMode)
  {
    vtkToonTopologySurfaceFilter::VisitEdgeIds(internal.EdgePoints, internal.EdgeFaces,
      [&](const auto* pointIds, const auto*)
      {
        for (vtkIdType i = 0; i < count; ++i)
        {
          const vtkIdType e = lineEdges[i];
          connectivity->SetValue(2 * i, pointIds[2 * e]);
          connectivity->SetValue(2 * i + 1, pointIds[2 * e + 1]);
          kinds->SetValue(i, lineKinds[i]);
          edgeIds->SetValue(i, e);
        }
      });
    output->SetPoints(points);
  }
  else
  {
    // Points of the output's own: the zeros, then the mesh edges' points, each once.
    vtkNew<vtkPoints> own;
    own->SetDataType(points->GetDataType());
    own->Allocate(static_cast<vtkIdType>(smooth.Points.size() + 2 * lineEdges.size()));
    for (const glm::dvec3& p : smooth.Points)
    {
      own->InsertNextPoint(p.x, p.y, p.z);
    }
    vtkNew<vtkFloatArray> outward;
    outward->SetName(GetOutwardArrayName());
    outward->SetNumberOfComponents(3);
    outward->SetNumberOfTuples(count);
    outward->FillValue(0.0f);
    for (vtkIdType i = 0; i < smoothCount; ++i)
    {
      const auto& segment = smooth.Segments[i];
      connectivity->SetValue(2 * i, segment[0]);
      connectivity->SetValue(2 * i + 1, segment[1]);
      kinds->SetValue(i, SilhouetteEdge);
      edgeIds->SetValue(i, -1);
      for (int c = 0; c < 3; ++c)
      {
        outward->SetTypedComponent(i, c, static_cast<float>(smooth.Outwards[i][c]));
      }
    }
    internal.PointMap.resize(points->GetNumberOfPoints(), -1);
    std::vector<vtkIdType> mapped;
    auto mapPoint = [&](vtkIdType id)
    {
      vtkIdType& to = internal.PointMap[id];
      if (to < 0)
      {
        double x[3];
        points->GetPoint(id, x);
        to = own->InsertNextPoint(x);
        mapped.push_back(id);
      }
      return to;
    };
    vtkToonTopologySurfaceFilter::VisitEdgeIds(internal.EdgePoints, internal.EdgeFaces,
      [&](const auto* pointIds, const auto*)
      {
        for (size_t l = 0; l < lineEdges.size(); ++l)
        {
          const vtkIdType i = smoothCount + static_cast<vtkIdType>(l);
          const vtkIdType e = lineEdges[l];
          connectivity->SetValue(2 * i, mapPoint(pointIds[2 * e]));
          connectivity->SetValue(2 * i + 1, mapPoint(pointIds[2 * e + 1]));
          kinds->SetValue(i, lineKinds[l]);
          edgeIds->SetValue(i, e);
        }
      });
    for (vtkIdType id : mapped)
    {
      internal.PointMap[id] = -1;
    }
    output->SetPoints(own);
    output->GetCellData()->AddArray(outward);
  }
  vtkNew<vtkCellArray> lines;
  lines->SetData(offsets, connectivity);
  output->SetLines(lines);
  output->GetCellData()->AddArray(kinds);
  output->GetCellData()->AddArray(edgeIds);
  return true;
}

//------------------------------------------------------------------------------
void vtkToonCPUSilhouetteExtractor::Internals::ExtractEdges(const glm::dvec3& origin,
  const glm::dvec3& vector,
  bool parallel,
  std::vector<vtkIdType>& silhouettes)
{
  const glm::vec3* normals = this->Normals.get();
  const unsigned char* flags = this->EdgeFlags->GetPointer(0);
  for (auto& found : this->Found)
  {
    found.clear();
  }
  this->DispatchSurface(
    [&](const auto& exact, const auto* pointIds, const auto* faceIds)
    {
      if (parallel)
      {
        // Each polygon's dot with the view direction, from the double normal where the float
        // one leaves its sign in doubt.
        this->Facing.resize(this->Faces);
        double* facing = this->Facing.data();
        const double bound = SignBound(vector, nullptr);
        ParallelFor(0, this->Faces,
          [&](vtkIdType begin, vtkIdType end)
          {
            std::vector<vtkIdType> scratch;
            for (vtkIdType f = begin; f < end; ++f)
            {
              facing[f] = Dot(vector, normals[f]);
              if (!(std::abs(facing[f]) > bound))
              {
                facing[f] = Dot(vector, exact(f, scratch));
              }
            }
          });
      }
      const double* facing = this->Facing.data();
      const double bound = SignBound(origin, this->Surface->GetPoints()->GetBounds());
      for (auto& doubtful : this->Doubtful)
      {
        doubtful.clear();
      }
      ParallelFor(0, this->Edges,
        [&](vtkIdType begin, vtkIdType end)
        {
          std::vector<vtkIdType>& found = this->Found.Local();
          std::vector<vtkIdType>& doubtful = this->Doubtful.Local();
          if (parallel)
          {
            FindSilhouettes<true>(begin, end, exact.X, pointIds, faceIds, flags, normals,
              facing, vector, 0.0, found, doubtful);
          }
          else
          {
            FindSilhouettes<false>(begin, end, exact.X, pointIds, faceIds, flags, normals,
              facing, origin, bound, found, doubtful);
          }
        });
      // Usually a handful, but every edge of a plane seen edge-on: in parallel.
      std::vector<vtkIdType>& doubtful = this->AllDoubtful;
      doubtful.clear();
      for (auto& mine : this->Doubtful)
      {
        doubtful.insert(doubtful.end(), mine.begin(), mine.end());
      }
      ParallelFor(0, static_cast<vtkIdType>(doubtful.size()),
        [&](vtkIdType begin, vtkIdType end)
        {
          const vtkIdType* first = doubtful.data() + begin;
          const vtkIdType* last = doubtful.data() + end;
          std::vector<vtkIdType>& found = this->Found.Local();
          if (parallel)
          {
            DecideExactly<true>(first, last, exact.X, pointIds, faceIds, exact, vector, found);
          }
          else
          {
            DecideExactly<false>(first, last, exact.X, pointIds, faceIds, exact, origin, found);
          }
        });
    });
  size_t total = 0;
  for (auto& found : this->Found)
  {
    total += found.size();
  }
  silhouettes.reserve(total);
  for (auto& found : this->Found)
  {
    silhouettes.insert(silhouettes.end(), found.begin(), found.end());
  }
  std::sort(silhouettes.begin(), silhouettes.end());
}

//------------------------------------------------------------------------------
void vtkToonCPUSilhouetteExtractor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "EdgeTableBuildCount: " << this->EdgeTableBuildCount << "\n";
  os << indent << "SmoothSilhouettes: " << this->SmoothSilhouettes << "\n";
  os << indent << "SmoothSilhouetteLift: " << this->SmoothSilhouetteLift << "\n";
}
