// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonCPUSilhouetteExtractor.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkProp3D.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkToonTopologySurfaceFilter.h"
#include "vtkTransform.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

// Why the per-view pass looks the way it does (measured with BenchmarkToonSilhouette on
// llvmpipe, two loaded cores): vtkPolyDataSilhouette walks a std::map of edges and reads two
// points per edge through vtkPoints at every view. Here the edges that can be silhouettes
// (two polygons, opposite windings, both with a normal) are kept in one flat array with their
// midpoints, computed once, and their two polygons' indices, so a view reads 40 bytes per
// candidate edge in order plus the polygon normals, which neighbouring edges share. The
// arithmetic is vtkPolyDataSilhouette's, in the same order and in double precision, so an
// edge on the edge of turning away is decided as it decides it.

vtkStandardNewMacro(vtkToonCPUSilhouetteExtractor);

namespace
{
// A polygon whose area vector is shorter than this fraction of its longest edge squared
// has no usable normal for the crease test (vtkToonPolyDataSilhouetteExtractor's rule).
constexpr double DegenerateAreaRatio = 1e-10;

struct Candidate
{
  glm::dvec3 Middle;
  vtkIdType Left;
  vtkIdType Right;
};

// Calls visit(face, npts, pts) for every polygon, in parallel.
template <typename Visit>
void ForEachPolygon(vtkCellArray* polys, Visit&& visit)
{
  const vtkIdType count = polys->GetNumberOfCells();
  auto run = [&](auto* offsets, auto* connectivity)
  {
    vtkSMPTools::For(0, count,
      [&](vtkIdType begin, vtkIdType end)
      {
        std::vector<vtkIdType> ids;
        for (vtkIdType f = begin; f < end; ++f)
        {
          const vtkIdType first = static_cast<vtkIdType>(offsets[f]);
          const vtkIdType n = static_cast<vtkIdType>(offsets[f + 1]) - first;
          ids.assign(connectivity + first, connectivity + first + n);
          visit(f, n, ids.data());
        }
      });
  };
  if (polys->IsStorage64Bit())
  {
    run(polys->GetOffsetsArray64()->GetPointer(0), polys->GetConnectivityArray64()->GetPointer(0));
  }
  else
  {
    run(polys->GetOffsetsArray32()->GetPointer(0), polys->GetConnectivityArray32()->GetPointer(0));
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
  vtkSmartPointer<vtkIdTypeArray> EdgePoints;
  vtkSmartPointer<vtkIdTypeArray> EdgeFaces;
  vtkSmartPointer<vtkUnsignedCharArray> EdgeFlags;
  // Per polygon: vtkPolygon::ComputeNormal's normal, and whether it is usable for creases.
  std::vector<glm::dvec3> Normals;
  std::vector<unsigned char> Usable;
  // The edges that can be silhouettes, and their edge ids.
  std::vector<Candidate> Candidates;
  std::vector<vtkIdType> CandidateEdges;

  // The view-independent edges (sorted by edge id) and what they were made for.
  std::vector<vtkIdType> StaticEdges;
  std::vector<unsigned char> StaticKinds;
  double StaticAngle = -1.0;
  vtkMTimeType StaticTime = 0; // InputTime of the surface they were made for
  bool StaticValid = false;

  // Per view: the silhouettes each thread found.
  vtkSMPThreadLocal<std::vector<vtkIdType>> Found;
  std::vector<double> Facing; // parallel projection: each polygon's dot with the view

  void Build(vtkPolyData* input);
  void BuildStatic(double featureAngle);
};

//------------------------------------------------------------------------------
void vtkToonCPUSilhouetteExtractor::Internals::Build(vtkPolyData* input)
{
  this->Normals.clear();
  this->Usable.clear();
  this->Candidates.clear();
  this->CandidateEdges.clear();
  this->StaticValid = false;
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
  this->Normals.resize(faces);
  this->Usable.resize(faces);
  ForEachPolygon(polys,
    [&](vtkIdType f, vtkIdType n, const vtkIdType* pts)
    {
      double normal[3] = { 0.0, 0.0, 0.0 };
      vtkPolygon::ComputeNormal(points, static_cast<int>(n), pts, normal);
      this->Normals[f] = glm::dvec3(normal[0], normal[1], normal[2]);
      // The crease test's own degeneracy rule, on Newell's area vector.
      glm::dvec3 area(0.0);
      double longest = 0.0;
      for (vtkIdType i = 0; i < n; ++i)
      {
        double pd[3], qd[3];
        points->GetPoint(pts[i], pd);
        points->GetPoint(pts[(i + 1) % n], qd);
        const glm::dvec3 p(pd[0], pd[1], pd[2]);
        const glm::dvec3 q(qd[0], qd[1], qd[2]);
        area += glm::dvec3((p.y - q.y) * (p.z + q.z), (p.z - q.z) * (p.x + q.x),
          (p.x - q.x) * (p.y + q.y));
        const glm::dvec3 side = p - q;
        longest = std::max(longest, glm::dot(side, side));
      }
      const double length = glm::length(area);
      this->Usable[f] =
        n >= 3 && length > DegenerateAreaRatio * longest && std::isfinite(length) ? 1 : 0;
    });

  // The candidates: two polygons of opposite windings, both with a normal.
  const vtkIdType edges = this->EdgePoints->GetNumberOfTuples();
  const vtkIdType* pointIds = this->EdgePoints->GetPointer(0);
  const vtkIdType* faceIds = this->EdgeFaces->GetPointer(0);
  const unsigned char* flags = this->EdgeFlags->GetPointer(0);
  // Reserved: growing these by doubling touches every page several times, and page faults
  // are what a first update on a large surface waits for most on a virtual machine.
  this->Candidates.reserve(edges);
  this->CandidateEdges.reserve(edges);
  auto hasNormal = [this](vtkIdType f)
  {
    const glm::dvec3& n = this->Normals[f];
    return std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z) > 0.5;
  };
  for (vtkIdType e = 0; e < edges; ++e)
  {
    const vtkIdType left = faceIds[2 * e];
    const vtkIdType right = faceIds[2 * e + 1];
    if (left < 0 || right < 0 || (flags[e] & vtkToonTopologySurfaceFilter::OneWayEdge) ||
      !hasNormal(left) || !hasNormal(right))
    {
      continue;
    }
    double a[3], b[3];
    points->GetPoint(pointIds[2 * e], a);
    points->GetPoint(pointIds[2 * e + 1], b);
    Candidate candidate;
    candidate.Middle =
      glm::dvec3((a[0] + b[0]) * 0.5, (a[1] + b[1]) * 0.5, (a[2] + b[2]) * 0.5);
    candidate.Left = left;
    candidate.Right = right;
    this->Candidates.push_back(candidate);
    this->CandidateEdges.push_back(e);
  }
}

//------------------------------------------------------------------------------
void vtkToonCPUSilhouetteExtractor::Internals::BuildStatic(double featureAngle)
{
  this->StaticEdges.clear();
  this->StaticKinds.clear();
  this->StaticAngle = featureAngle;
  this->StaticValid = true;
  if (!this->EdgePoints || this->Normals.empty())
  {
    return;
  }
  const double creaseCos = std::cos(vtkMath::RadiansFromDegrees(featureAngle));
  const vtkIdType edges = this->EdgePoints->GetNumberOfTuples();
  const vtkIdType* faceIds = this->EdgeFaces->GetPointer(0);
  const unsigned char* flags = this->EdgeFlags->GetPointer(0);
  for (vtkIdType e = 0; e < edges; ++e)
  {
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
      if (p >= 0 && q >= 0 && this->Usable[p] && this->Usable[q] &&
        glm::dot(this->Normals[p], this->Normals[q]) < creaseCos)
      {
        kind = CreaseEdge;
      }
    }
    if (kind != 255)
    {
      this->StaticEdges.push_back(e);
      this->StaticKinds.push_back(kind);
    }
  }
}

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
  Internals& internal = *this->Internal;
  output->Initialize();
  vtkPoints* points = input->GetPoints();
  if (!points)
  {
    return 1;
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

  // Silhouette edges for this view, as vtkPolyDataSilhouette finds them.
  std::vector<vtkIdType> silhouettes;
  vtkCamera* camera = this->Camera;
  if (this->Silhouettes && camera && !internal.Candidates.empty())
  {
    double position[3], focal[3];
    camera->GetPosition(position);
    camera->GetFocalPoint(focal);
    if (vtkProp3D* prop = this->Prop3D)
    {
      // vtkPolyDataSilhouette's computation: the camera taken into the input's coordinates.
      vtkNew<vtkTransform> transform;
      transform->SetMatrix(prop->GetMatrix());
      transform->Inverse();
      transform->TransformPoint(focal, focal);
      transform->TransformPoint(position, position);
    }
    const glm::dvec3 origin(position[0], position[1], position[2]);
    const glm::dvec3 vector(
      focal[0] - position[0], focal[1] - position[1], focal[2] - position[2]);
    const bool parallel = camera->GetParallelProjection() != 0;
    const glm::dvec3* normals = internal.Normals.data();
    const Candidate* candidates = internal.Candidates.data();
    const vtkIdType* candidateEdges = internal.CandidateEdges.data();
    auto dot = [](const glm::dvec3& a, const glm::dvec3& b)
    { return a.x * b.x + a.y * b.y + a.z * b.z; };
    if (parallel)
    {
      internal.Facing.resize(internal.Normals.size());
      double* facing = internal.Facing.data();
      vtkSMPTools::For(0, static_cast<vtkIdType>(internal.Normals.size()),
        [&](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType f = begin; f < end; ++f)
          {
            facing[f] = dot(vector, normals[f]);
          }
        });
    }
    const double* facing = internal.Facing.data();
    for (auto& found : internal.Found)
    {
      found.clear();
    }
    vtkSMPTools::For(0, static_cast<vtkIdType>(internal.Candidates.size()),
      [&](vtkIdType begin, vtkIdType end)
      {
        std::vector<vtkIdType>& found = internal.Found.Local();
        for (vtkIdType c = begin; c < end; ++c)
        {
          const Candidate& candidate = candidates[c];
          double d1, d2;
          if (parallel)
          {
            d1 = facing[candidate.Left];
            d2 = facing[candidate.Right];
          }
          else
          {
            const glm::dvec3 toOrigin = origin - candidate.Middle;
            d1 = dot(toOrigin, normals[candidate.Left]);
            d2 = dot(toOrigin, normals[candidate.Right]);
          }
          if (d1 * d2 < 0)
          {
            found.push_back(candidateEdges[c]);
          }
        }
      });
    size_t total = 0;
    for (auto& found : internal.Found)
    {
      total += found.size();
    }
    silhouettes.reserve(total);
    for (auto& found : internal.Found)
    {
      silhouettes.insert(silhouettes.end(), found.begin(), found.end());
    }
    std::sort(silhouettes.begin(), silhouettes.end());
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
  const vtkIdType count = static_cast<vtkIdType>(lineEdges.size());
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
  const vtkIdType* pointIds = internal.EdgePoints ? internal.EdgePoints->GetPointer(0) : nullptr;
  for (vtkIdType i = 0; i < count; ++i)
  {
    const vtkIdType e = lineEdges[i];
    offsets->SetValue(i, 2 * i);
    connectivity->SetValue(2 * i, pointIds[2 * e]);
    connectivity->SetValue(2 * i + 1, pointIds[2 * e + 1]);
    kinds->SetValue(i, lineKinds[i]);
    edgeIds->SetValue(i, e);
  }
  offsets->SetValue(count, 2 * count);
  vtkNew<vtkCellArray> lines;
  lines->SetData(offsets, connectivity);
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetCellData()->AddArray(kinds);
  output->GetCellData()->AddArray(edgeIds);
  return 1;
}

//------------------------------------------------------------------------------
void vtkToonCPUSilhouetteExtractor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "EdgeTableBuildCount: " << this->EdgeTableBuildCount << "\n";
}
