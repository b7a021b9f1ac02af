// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonEdgeSegmentFilter.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkToonTopologySurfaceFilter.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

// The per-polygon values (normal, whether the crease test may use it, centre) are computed once,
// in parallel, then each edge reads its two table polygons; nothing here depends on a camera or
// a feature angle, so a GPU extraction uploads this once per surface.

vtkStandardNewMacro(vtkToonEdgeSegmentFilter);

namespace
{
// A polygon whose area vector is shorter than this fraction of its longest edge squared
// has no usable normal (ComputeUsableArea()).
constexpr double DegenerateAreaRatio = 1e-10;

using Vector = std::array<double, 3>;

struct Polygon
{
  Vector Normal;
  Vector Centre;
  bool HasNormal;
  bool Usable;
};

Polygon Describe(vtkPoints* points, vtkIdType n, const vtkIdType* pts)
{
  Polygon polygon;
  vtkPolygon::ComputeNormal(points, static_cast<int>(n), pts, polygon.Normal.data());
  polygon.HasNormal = vtkMath::Norm(polygon.Normal.data()) > 0.5;
  double area[3];
  polygon.Usable = vtkToonEdgeSegmentFilter::ComputeUsableArea(points, n, pts, area);
  polygon.Centre = { 0.0, 0.0, 0.0 };
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    points->GetPoint(pts[i], p);
    for (int c = 0; c < 3; ++c)
    {
      polygon.Centre[c] += p[c] / n;
    }
  }
  return polygon;
}
}

//------------------------------------------------------------------------------
const char* vtkToonEdgeSegmentFilter::GetOtherEndArrayName()
{
  return "ToonEdgeOtherEnd";
}

//------------------------------------------------------------------------------
const char* vtkToonEdgeSegmentFilter::GetNormalAArrayName()
{
  return "ToonEdgeNormalA";
}

//------------------------------------------------------------------------------
const char* vtkToonEdgeSegmentFilter::GetNormalBArrayName()
{
  return "ToonEdgeNormalB";
}

//------------------------------------------------------------------------------
const char* vtkToonEdgeSegmentFilter::GetOutwardArrayName()
{
  return "ToonEdgeOutward";
}

//------------------------------------------------------------------------------
const char* vtkToonEdgeSegmentFilter::GetFlagsArrayName()
{
  return "ToonEdgeFlags";
}

//------------------------------------------------------------------------------
bool vtkToonEdgeSegmentFilter::ComputeUsableArea(
  vtkPoints* points, vtkIdType npts, const vtkIdType* pts, double area[3])
{
  area[0] = area[1] = area[2] = 0.0;
  double longest = 0.0;
  for (vtkIdType i = 0; i < npts; ++i)
  {
    double p[3], q[3];
    points->GetPoint(pts[i], p);
    points->GetPoint(pts[(i + 1) % npts], q);
    area[0] += (p[1] - q[1]) * (p[2] + q[2]);
    area[1] += (p[2] - q[2]) * (p[0] + q[0]);
    area[2] += (p[0] - q[0]) * (p[1] + q[1]);
    longest = std::max(longest, vtkMath::Distance2BetweenPoints(p, q));
  }
  const double length = vtkMath::Norm(area);
  return npts >= 3 && length > DegenerateAreaRatio * longest && std::isfinite(length);
}

//------------------------------------------------------------------------------
int vtkToonEdgeSegmentFilter::RequestData(vtkInformation*,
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
  ++this->BuildCount;
  output->Initialize();
  vtkPoints* points = input->GetPoints();
  vtkCellArray* polys = input->GetPolys();
  if (!points || !polys || polys->GetNumberOfCells() == 0)
  {
    return 1;
  }
  vtkSmartPointer<vtkPolyData> surface = input;
  if (!vtkToonTopologySurfaceFilter::HasEdgeTable(input))
  {
    surface = vtkSmartPointer<vtkPolyData>::New();
    surface->ShallowCopy(input);
    vtkToonTopologySurfaceFilter::AddEdgeTable(surface);
  }
  vtkDataArray* edgePoints = vtkToonTopologySurfaceFilter::GetEdgePoints(surface);
  vtkDataArray* edgeFaces = vtkToonTopologySurfaceFilter::GetEdgeFaces(surface);
  vtkUnsignedCharArray* edgeFlags = vtkToonTopologySurfaceFilter::GetEdgeFlags(surface);
  if (!edgePoints || !edgeFaces || !edgeFlags)
  {
    return 1;
  }

  const vtkIdType faces = polys->GetNumberOfCells();
  std::vector<Polygon> polygons(faces);
  vtkSMPTools::For(0,
    faces,
    [&](vtkIdType begin, vtkIdType end)
    {
      // A list of its own per thread: VTK 9.1's pointer-returning GetCellAtId() shares one.
      vtkNew<vtkIdList> ids;
      for (vtkIdType f = begin; f < end; ++f)
      {
        polys->GetCellAtId(f, ids);
        polygons[f] = Describe(points, ids->GetNumberOfIds(), ids->GetPointer(0));
      }
    });

  // Which edges can ever be drawn, and where each one's segment goes.
  const vtkIdType edges = edgePoints->GetNumberOfTuples();
  const unsigned char* tableFlags = edgeFlags->GetPointer(0);
  std::vector<unsigned char> flags(edges, 0);
  vtkToonTopologySurfaceFilter::VisitEdgeIds(edgePoints,
    edgeFaces,
    [&](const auto*, const auto* faceIds)
    {
      vtkSMPTools::For(0,
        edges,
        [&](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType e = begin; e < end; ++e)
          {
            if (tableFlags[e] & vtkToonTopologySurfaceFilter::GhostEdge)
            {
              // The ghost-cell rule: only ghost polygons on it, so no line of any kind.
              flags[e] = 0;
              continue;
            }
            const int count = tableFlags[e] & vtkToonTopologySurfaceFilter::FaceCountMask;
            const vtkIdType left = faceIds[2 * e];
            const vtkIdType right = faceIds[2 * e + 1];
            unsigned char flag = 0;
            if (left >= 0 && right >= 0 &&
              !(tableFlags[e] & vtkToonTopologySurfaceFilter::OneWayEdge) &&
              polygons[left].HasNormal && polygons[right].HasNormal)
            {
              flag |= SilhouetteCandidate;
            }
            if (count == 1)
            {
              flag |= Border;
            }
            else if (count >= 3)
            {
              flag |= NonManifold;
            }
            else if (left >= 0 && right >= 0 && polygons[left].Usable && polygons[right].Usable)
            {
              flag |= CreaseCandidate;
            }
            flags[e] = flag;
          }
        });
    });
  std::vector<vtkIdType> segmentOf(edges + 1, 0);
  for (vtkIdType e = 0; e < edges; ++e)
  {
    segmentOf[e + 1] = segmentOf[e] + (flags[e] ? 1 : 0);
  }
  const vtkIdType segments = segmentOf[edges];

  vtkNew<vtkPoints> ends;
  ends->SetDataTypeToFloat();
  ends->SetNumberOfPoints(2 * segments);
  auto* endValues = vtkFloatArray::SafeDownCast(ends->GetData())->GetPointer(0);
  auto makeArray = [&](const char* name, int components)
  {
    vtkNew<vtkFloatArray> array;
    array->SetName(name);
    array->SetNumberOfComponents(components);
    array->SetNumberOfTuples(2 * segments);
    output->GetPointData()->AddArray(array);
    return array->GetPointer(0);
  };
  float* otherEnds = makeArray(GetOtherEndArrayName(), 3);
  float* normalsA = makeArray(GetNormalAArrayName(), 3);
  float* normalsB = makeArray(GetNormalBArrayName(), 3);
  float* outwards = makeArray(GetOutwardArrayName(), 3);
  float* flagValues = makeArray(GetFlagsArrayName(), 1);
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(segments + 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(2 * segments);
  vtkIdType* offsetValues = offsets->GetPointer(0);
  vtkIdType* connectivityValues = connectivity->GetPointer(0);
  offsetValues[segments] = 2 * segments;

  vtkToonTopologySurfaceFilter::VisitEdgeIds(edgePoints,
    edgeFaces,
    [&](const auto* pointIds, const auto* faceIds)
    {
      vtkSMPTools::For(0,
        edges,
        [&](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType e = begin; e < end; ++e)
          {
            if (!flags[e])
            {
              continue;
            }
            const vtkIdType s = segmentOf[e];
            double a[3], b[3], along[3], middle[3];
            points->GetPoint(pointIds[2 * e], a);
            points->GetPoint(pointIds[2 * e + 1], b);
            vtkMath::Subtract(b, a, along);
            const bool hasLength = vtkMath::Normalize(along) > 0.0;
            Vector outward = { 0.0, 0.0, 0.0 };
            Vector normals[2] = { { 0.0, 0.0, 0.0 }, { 0.0, 0.0, 0.0 } };
            for (int c = 0; c < 3; ++c)
            {
              middle[c] = 0.5 * (a[c] + b[c]);
            }
            for (int side = 0; side < 2; ++side)
            {
              const vtkIdType polygon = faceIds[2 * e + side];
              if (polygon < 0)
              {
                continue;
              }
              normals[side] = polygons[polygon].Normal;
              double away[3];
              vtkMath::Subtract(middle, polygons[polygon].Centre.data(), away);
              const double d = vtkMath::Dot(away, along);
              for (int c = 0; c < 3; ++c)
              {
                away[c] -= d * along[c];
              }
              if (hasLength && vtkMath::Normalize(away) > 0.0)
              {
                for (int c = 0; c < 3; ++c)
                {
                  outward[c] += away[c];
                }
              }
            }
            const double* here[2] = { a, b };
            for (int k = 0; k < 2; ++k)
            {
              const vtkIdType p = 2 * s + k;
              for (int c = 0; c < 3; ++c)
              {
                endValues[3 * p + c] = static_cast<float>(here[k][c]);
                otherEnds[3 * p + c] = static_cast<float>(here[1 - k][c]);
                normalsA[3 * p + c] = static_cast<float>(normals[0][c]);
                normalsB[3 * p + c] = static_cast<float>(normals[1][c]);
                outwards[3 * p + c] = static_cast<float>(outward[c]);
              }
              flagValues[p] = static_cast<float>(flags[e]);
              connectivityValues[p] = p;
            }
            offsetValues[s] = 2 * s;
          }
        });
    });

  vtkNew<vtkCellArray> lines;
  lines->SetData(offsets, connectivity);
  output->SetPoints(ends);
  output->SetLines(lines);
  return 1;
}

//------------------------------------------------------------------------------
void vtkToonEdgeSegmentFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BuildCount: " << this->BuildCount << "\n";
}
