// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonSilhouetteLineSplitter.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"
#include "vtkIdTypeArray.h"
#include "vtkToonCPUSilhouetteExtractor.h"
#include "vtkToonEdgeExtractor.h"
#include "vtkToonTopologySurfaceFilter.h"

#include <algorithm>
#include <array>
#include <limits>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkToonSilhouetteLineSplitter);

namespace
{
using Vector = std::array<double, 3>;

// A use of an edge (smaller point id first) by a polygon.
struct EdgeUse
{
  vtkIdType A;
  vtkIdType B;
  vtkIdType Polygon;

  bool operator<(const EdgeUse& other) const
  {
    return this->A < other.A || (this->A == other.A && this->B < other.B);
  }
};

EdgeUse MakeUse(vtkIdType a, vtkIdType b, vtkIdType polygon)
{
  return a < b ? EdgeUse{ a, b, polygon } : EdgeUse{ b, a, polygon };
}

// The silhouette lines meeting at each point: every segment end as (point, the segment's
// other end), sorted. The point beyond `here` seen from `from` is the other neighbour where
// exactly two lines meet, -1 otherwise.
using Ends = std::vector<std::pair<vtkIdType, vtkIdType>>;

vtkIdType Beyond(const Ends& ends, vtkIdType here, vtkIdType from)
{
  const auto first = std::lower_bound(
    ends.begin(), ends.end(), std::make_pair(here, std::numeric_limits<vtkIdType>::lowest()));
  if (ends.end() - first < 2 || first[0].first != here || first[1].first != here ||
    (ends.end() - first > 2 && first[2].first == here))
  {
    return -1;
  }
  return first[0].second == from ? first[1].second : first[0].second;
}
}

struct vtkToonSilhouetteLineSplitter::Internals
{
  // Per surface: the centre of each polygon and every polygon edge, sorted, with its
  // polygon; a point locator, made when line points must be matched by position.
  std::vector<Vector> Centres;
  std::vector<EdgeUse> Uses;
  vtkSmartPointer<vtkStaticPointLocator> Locator;
  vtkPolyData* TableInput = nullptr;
  vtkTimeStamp TableTime;
  // Per run, kept to reuse their memory: a split runs every frame the camera moves.
  std::vector<std::pair<vtkIdType, vtkIdType>> Segments;
  std::vector<vtkIdType> SegmentEdges; // the table edge of each segment (useTable)
  std::vector<vtkIdType> SegmentCells; // the line of each segment
  Ends Joints;
  // The silhouette output's points and point arrays, refilled by every run. Kept from frame
  // to frame, they keep their vertex buffers: VTK's buffer cache (9.1) is keyed by data
  // array and finds a released buffer by a search through all of them, so new arrays every
  // frame cost a search of every actor's buffers for every actor (counted with
  // scripts/count-actor-frames.sh).
  vtkNew<vtkPoints> Points;
  vtkNew<vtkFloatArray> OtherEnds;
  vtkNew<vtkFloatArray> Beyonds;
  vtkNew<vtkFloatArray> Outwards;
};

//------------------------------------------------------------------------------
vtkToonSilhouetteLineSplitter::vtkToonSilhouetteLineSplitter()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
vtkToonSilhouetteLineSplitter::~vtkToonSilhouetteLineSplitter() = default;

//------------------------------------------------------------------------------
const char* vtkToonSilhouetteLineSplitter::GetOtherEndArrayName()
{
  return "ToonSilhouetteOtherEnd";
}

//------------------------------------------------------------------------------
const char* vtkToonSilhouetteLineSplitter::GetBeyondArrayName()
{
  return "ToonSilhouetteBeyond";
}

//------------------------------------------------------------------------------
const char* vtkToonSilhouetteLineSplitter::GetOutwardArrayName()
{
  return "ToonSilhouetteOutward";
}

//------------------------------------------------------------------------------
int vtkToonSilhouetteLineSplitter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
void vtkToonSilhouetteLineSplitter::BuildTables(vtkPolyData* surface)
{
  ++this->TableBuildCount;
  Internals& internal = *this->Internal;
  internal.Centres.clear();
  internal.Uses.clear();
  internal.Locator = nullptr;
  vtkPoints* points = surface->GetPoints();
  vtkCellArray* polys = surface->GetPolys();
  if (!points || !polys)
  {
    return;
  }
  internal.Centres.reserve(polys->GetNumberOfCells());
  internal.Uses.reserve(3 * polys->GetNumberOfCells());
  auto cells = vtk::TakeSmartPointer(polys->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* pts;
    cells->GetCurrentCell(npts, pts);
    const vtkIdType polygon = static_cast<vtkIdType>(internal.Centres.size());
    Vector centre = { 0.0, 0.0, 0.0 };
    for (vtkIdType i = 0; i < npts; ++i)
    {
      double p[3];
      points->GetPoint(pts[i], p);
      for (int c = 0; c < 3; ++c)
      {
        centre[c] += p[c] / npts;
      }
      if (pts[i] != pts[(i + 1) % npts])
      {
        internal.Uses.push_back(MakeUse(pts[i], pts[(i + 1) % npts], polygon));
      }
    }
    internal.Centres.push_back(centre);
  }
  std::sort(internal.Uses.begin(), internal.Uses.end());
}

//------------------------------------------------------------------------------
int vtkToonSilhouetteLineSplitter::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  return this->Split(vtkPolyData::GetData(inputVector[LinesPort]),
           vtkPolyData::GetData(inputVector[SurfacePort]),
           vtkPolyData::GetData(outputVector, SilhouettePort),
           vtkPolyData::GetData(outputVector, OtherPort))
    ? 1
    : 0;
}

//------------------------------------------------------------------------------
bool vtkToonSilhouetteLineSplitter::Split(vtkPolyData* lines,
  vtkPolyData* surface,
  vtkPolyData* silhouettes,
  vtkPolyData* others)
{
  if (!lines || !surface || !silhouettes || !others)
  {
    vtkErrorMacro("Split: the lines, the surface and both outputs must be vtkPolyData.");
    return false;
  }
  Internals& internal = *this->Internal;
  silhouettes->Initialize();
  // An empty output is not cleared again (the other lines of a closed smooth surface, every
  // frame): with a small actor's lines, clearing it cost a tenth of the split.
  if (others->GetNumberOfPoints() > 0 || others->GetNumberOfCells() > 0)
  {
    others->Initialize();
  }
  // Lines that name their edges in the surface's edge table need no table of their own.
  auto* lineEdgeIds = vtkIdTypeArray::SafeDownCast(
    lines->GetCellData()->GetArray(vtkToonCPUSilhouetteExtractor::GetEdgeIdArrayName()));
  vtkDataArray* tableFaces = vtkToonTopologySurfaceFilter::GetEdgeFaces(surface);
  vtkDataArray* tablePoints = vtkToonTopologySurfaceFilter::GetEdgePoints(surface);
  const bool useTable = lineEdgeIds && tableFaces && tablePoints &&
    lines->GetPoints() == surface->GetPoints() &&
    lineEdgeIds->GetNumberOfTuples() == lines->GetNumberOfLines();
  // Lines that say their outward side themselves (smooth silhouettes inside the polygons)
  // need neither.
  vtkDataArray* givenOutward =
    lines->GetCellData()->GetArray(vtkToonEdgeExtractor::GetOutwardArrayName());
  if (givenOutward &&
    (givenOutward->GetNumberOfComponents() != 3 ||
      givenOutward->GetNumberOfTuples() != lines->GetNumberOfCells()))
  {
    givenOutward = nullptr;
  }
  if (!useTable && !givenOutward &&
    (surface != internal.TableInput || surface->GetMTime() > internal.TableTime.GetMTime()))
  {
    this->BuildTables(surface);
    internal.TableInput = surface;
    internal.TableTime.Modified();
  }
  vtkPoints* points = lines->GetPoints();
  vtkCellArray* cells = lines->GetLines();
  if (!points || !cells || cells->GetNumberOfCells() == 0)
  {
    return true;
  }

  // Sort the lines by kind; the silhouette lines as segments, with the silhouette lines
  // meeting at each point.
  vtkDataArray* kinds =
    lines->GetCellData()->GetArray(vtkToonEdgeExtractor::GetEdgeKindArrayName());
  vtkSmartPointer<vtkCellArray> otherCells; // made at the first line that is not a silhouette
  std::vector<std::pair<vtkIdType, vtkIdType>>& segments = internal.Segments;
  std::vector<vtkIdType>& segmentEdges = internal.SegmentEdges;
  std::vector<vtkIdType>& segmentCells = internal.SegmentCells;
  Ends& joints = internal.Joints;
  segments.clear();
  segmentEdges.clear();
  segmentCells.clear();
  joints.clear();
  auto iterator = vtk::TakeSmartPointer(cells->NewIterator());
  vtkIdType cell = 0;
  for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal();
       iterator->GoToNextCell(), ++cell)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    iterator->GetCurrentCell(npts, pts);
    const bool silhouette = kinds && cell < kinds->GetNumberOfTuples() &&
      kinds->GetComponent(cell, 0) == vtkToonEdgeExtractor::SilhouetteEdge;
    if (!silhouette)
    {
      if (!otherCells)
      {
        otherCells = vtkSmartPointer<vtkCellArray>::New();
      }
      otherCells->InsertNextCell(npts, pts);
      continue;
    }
    for (vtkIdType i = 1; i < npts; ++i)
    {
      if (pts[i - 1] != pts[i])
      {
        segments.emplace_back(pts[i - 1], pts[i]);
        segmentEdges.push_back(useTable && npts == 2 ? lineEdgeIds->GetValue(cell) : -1);
        segmentCells.push_back(cell);
        joints.emplace_back(pts[i - 1], pts[i]);
        joints.emplace_back(pts[i], pts[i - 1]);
      }
    }
  }
  if (otherCells)
  {
    others->SetPoints(points);
    others->SetLines(otherCells);
  }
  if (segments.empty())
  {
    return true;
  }
  std::sort(joints.begin(), joints.end());

  // The surface point of a line point: the same id, or the nearest point.
  vtkPoints* surfacePoints = surface->GetPoints();
  const vtkIdType surfaceSize = surfacePoints ? surfacePoints->GetNumberOfPoints() : 0;
  const bool shared = points == surfacePoints;
  if (!shared && !givenOutward && surfaceSize > 0 && !internal.Locator)
  {
    internal.Locator = vtkSmartPointer<vtkStaticPointLocator>::New();
    internal.Locator->SetDataSet(surface);
    internal.Locator->BuildLocator();
  }
  auto surfaceId = [&](vtkIdType id) -> vtkIdType
  {
    if (shared)
    {
      return id < surfaceSize ? id : -1;
    }
    return surfaceSize > 0 ? internal.Locator->FindClosestPoint(points->GetPoint(id)) : -1;
  };

  // Which side of a segment is outside: for each polygon on its edge, the unit vector
  // square to the edge from the polygon's centre towards the edge, summed.
  vtkCellArray* surfacePolys = surface->GetPolys();
  vtkNew<vtkIdList> polygonIds;
  auto centreOf = [&](vtkIdType polygon)
  {
    Vector centre = { 0.0, 0.0, 0.0 };
    surfacePolys->GetCellAtId(polygon, polygonIds);
    const vtkIdType npts = polygonIds->GetNumberOfIds();
    for (vtkIdType i = 0; i < npts; ++i)
    {
      double p[3];
      surfacePoints->GetPoint(polygonIds->GetId(i), p);
      for (int c = 0; c < 3; ++c)
      {
        centre[c] += p[c] / npts;
      }
    }
    return centre;
  };
  auto outwardOf = [&](vtkIdType a, vtkIdType b, vtkIdType edge)
  {
    Vector outward = { 0.0, 0.0, 0.0 };
    const vtkIdType sa = surfaceId(a);
    const vtkIdType sb = surfaceId(b);
    if (sa < 0 || sb < 0 || sa == sb)
    {
      return outward;
    }
    double pa[3], pb[3], along[3], middle[3];
    surfacePoints->GetPoint(sa, pa);
    surfacePoints->GetPoint(sb, pb);
    vtkMath::Subtract(pb, pa, along);
    if (!(vtkMath::Normalize(along) > 0.0))
    {
      return outward;
    }
    for (int c = 0; c < 3; ++c)
    {
      middle[c] = 0.5 * (pa[c] + pb[c]);
    }
    auto add = [&](const Vector& centre)
    {
      double away[3];
      vtkMath::Subtract(middle, centre.data(), away);
      const double d = vtkMath::Dot(away, along);
      for (int c = 0; c < 3; ++c)
      {
        away[c] -= d * along[c];
      }
      if (vtkMath::Normalize(away) > 0.0)
      {
        for (int c = 0; c < 3; ++c)
        {
          outward[c] += away[c];
        }
      }
    };
    if (edge >= 0)
    {
      // The edge's two polygons in the table (the silhouette's left and right), read as
      // double whichever the table's id width: exact for ids below 2^53.
      for (int side = 0; side < 2; ++side)
      {
        const vtkIdType polygon = static_cast<vtkIdType>(tableFaces->GetComponent(edge, side));
        if (polygon >= 0)
        {
          add(centreOf(polygon));
        }
      }
      return outward;
    }
    const auto range =
      std::equal_range(internal.Uses.begin(), internal.Uses.end(), MakeUse(sa, sb, 0));
    for (auto use = range.first; use != range.second; ++use)
    {
      add(internal.Centres[use->Polygon]);
    }
    return outward;
  };

  const vtkIdType n = 2 * static_cast<vtkIdType>(segments.size());
  vtkPoints* own = internal.Points;
  own->SetDataType(points->GetDataType());
  own->SetNumberOfPoints(n);
  vtkFloatArray* otherEnds = internal.OtherEnds;
  otherEnds->SetName(GetOtherEndArrayName());
  vtkFloatArray* beyonds = internal.Beyonds;
  beyonds->SetName(GetBeyondArrayName());
  vtkFloatArray* outwards = internal.Outwards;
  outwards->SetName(GetOutwardArrayName());
  for (vtkFloatArray* array : { otherEnds, beyonds, outwards })
  {
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(n);
  }
  vtkNew<vtkCellArray> silhouetteCells;
  silhouetteCells->AllocateExact(static_cast<vtkIdType>(segments.size()), n);
  vtkIdType next = 0;
  for (size_t s = 0; s < segments.size(); ++s)
  {
    const auto& segment = segments[s];
    Vector outward;
    if (givenOutward)
    {
      givenOutward->GetTuple(segmentCells[s], outward.data());
    }
    else
    {
      outward = outwardOf(segment.first, segment.second, segmentEdges[s]);
    }
    const vtkIdType ends[2] = { segment.first, segment.second };
    const vtkIdType ids[2] = { next, next + 1 };
    for (int e = 0; e < 2; ++e)
    {
      const vtkIdType here = ends[e];
      const vtkIdType other = ends[1 - e];
      const vtkIdType beyond = Beyond(joints, here, other);
      double p[3], q[3], r[3];
      points->GetPoint(here, p);
      points->GetPoint(other, q);
      points->GetPoint(beyond >= 0 ? beyond : here, r);
      own->SetPoint(ids[e], p);
      for (int c = 0; c < 3; ++c)
      {
        otherEnds->SetTypedComponent(ids[e], c, static_cast<float>(q[c]));
        beyonds->SetTypedComponent(ids[e], c, static_cast<float>(r[c]));
        outwards->SetTypedComponent(ids[e], c, static_cast<float>(outward[c]));
      }
    }
    silhouetteCells->InsertNextCell(2, ids);
    next += 2;
  }
  own->GetData()->Modified();
  own->Modified();
  silhouettes->SetPoints(own);
  silhouettes->SetLines(silhouetteCells);
  for (vtkFloatArray* array : { otherEnds, beyonds, outwards })
  {
    array->Modified();
    silhouettes->GetPointData()->AddArray(array);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkToonSilhouetteLineSplitter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TableBuildCount: " << this->TableBuildCount << "\n";
}
