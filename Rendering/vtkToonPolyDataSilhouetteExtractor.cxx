// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonPolyDataSilhouetteExtractor.h"
#include "vtkToonEdgeSegmentFilter.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataSilhouette.h"
#include "vtkProp3D.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkToonPolyDataSilhouetteExtractor);

namespace
{
using Edge = std::pair<vtkIdType, vtkIdType>; // smaller id first

Edge MakeEdge(vtkIdType a, vtkIdType b)
{
  return a < b ? Edge(a, b) : Edge(b, a);
}

// Unit normal of a polygon (Newell's method); false when the polygon is degenerate.
bool PolygonNormal(vtkPoints* points, vtkIdType npts, const vtkIdType* pts, double normal[3])
{
  double area[3];
  if (!vtkToonEdgeSegmentFilter::ComputeUsableArea(points, npts, pts, area))
  {
    return false;
  }
  const double length = vtkMath::Norm(area);
  for (int c = 0; c < 3; ++c)
  {
    normal[c] = area[c] / length;
  }
  return true;
}
}

struct vtkToonPolyDataSilhouetteExtractor::Internals
{
  struct StaticEdge
  {
    Edge Points;
    unsigned char Kind;
  };
  // The view-independent edges, sorted by point ids, and what they were built from.
  std::vector<StaticEdge> StaticEdges;
  // Edges whose every polygon is a ghost cell, sorted: they get no line of any kind.
  std::vector<Edge> GhostEdges;
  vtkPolyData* TableInput = nullptr;
  double TableAngle = -1.0;
  vtkTimeStamp TableTime;

  // The input as vtkPolyDataSilhouette sees it: a shallow copy refreshed only when the
  // input changes, so that its edge connectivity is computed once per surface.
  vtkNew<vtkPolyData> Surface;
  vtkPolyData* SurfaceInput = nullptr;
  vtkTimeStamp SurfaceTime;

  // One filter for every camera: between runs it keeps only the surface's edge
  // connectivity and face normals (see the class notes).
  vtkNew<vtkPolyDataSilhouette> Filter;
};

//------------------------------------------------------------------------------
vtkToonPolyDataSilhouetteExtractor::vtkToonPolyDataSilhouetteExtractor()
  : Internal(new Internals)
{
  vtkPolyDataSilhouette* filter = this->Internal->Filter;
  filter->SetEnableFeatureAngle(0);
  filter->BorderEdgesOff();
  filter->SetInputData(this->Internal->Surface);
}

//------------------------------------------------------------------------------
vtkToonPolyDataSilhouetteExtractor::~vtkToonPolyDataSilhouetteExtractor() = default;

//------------------------------------------------------------------------------
void vtkToonPolyDataSilhouetteExtractor::BuildEdgeTable(vtkPolyData* input)
{
  ++this->EdgeTableBuildCount;
  Internals& internal = *this->Internal;
  internal.StaticEdges.clear();
  internal.GhostEdges.clear();
  vtkPoints* points = input->GetPoints();
  vtkCellArray* polys = input->GetPolys();
  if (!points || !polys || polys->GetNumberOfCells() == 0)
  {
    return;
  }

  // Each polygon's normal (or none), and every polygon edge with the polygon using it.
  struct UsedEdge
  {
    Edge Points;
    vtkIdType Polygon;
  };
  std::vector<std::array<double, 3>> normals;
  std::vector<bool> hasNormal;
  std::vector<UsedEdge> used;
  // Ghost polygons (a copy of a neighbouring piece's cell, vtkGhostType DUPLICATECELL): the
  // polygons follow the vertices and lines in the cell data's order.
  vtkUnsignedCharArray* ghosts = input->GetCellGhostArray();
  const vtkIdType firstPolygonCell = input->GetNumberOfVerts() + input->GetNumberOfLines();
  std::vector<bool> isGhost;
  normals.reserve(polys->GetNumberOfCells());
  used.reserve(3 * polys->GetNumberOfCells());
  auto cells = vtk::TakeSmartPointer(polys->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* pts;
    cells->GetCurrentCell(npts, pts);
    const vtkIdType polygon = static_cast<vtkIdType>(normals.size());
    std::array<double, 3> normal = { 0.0, 0.0, 0.0 };
    hasNormal.push_back(npts >= 3 && PolygonNormal(points, npts, pts, normal.data()));
    isGhost.push_back(ghosts &&
      (ghosts->GetValue(firstPolygonCell + polygon) & vtkDataSetAttributes::DUPLICATECELL) != 0);
    normals.push_back(normal);
    for (vtkIdType i = 0; i < npts; ++i)
    {
      const vtkIdType a = pts[i];
      const vtkIdType b = pts[(i + 1) % npts];
      if (a != b)
      {
        used.push_back(UsedEdge{ MakeEdge(a, b), polygon });
      }
    }
  }
  std::sort(used.begin(),
    used.end(),
    [](const UsedEdge& x, const UsedEdge& y)
    { return x.Points < y.Points || (x.Points == y.Points && x.Polygon < y.Polygon); });

  const double creaseCos = std::cos(vtkMath::RadiansFromDegrees(this->FeatureAngle));
  for (size_t first = 0; first < used.size();)
  {
    // The polygons on this edge; a polygon that repeats a point may use it twice.
    size_t last = first + 1;
    size_t count = 1;
    while (last < used.size() && used[last].Points == used[first].Points)
    {
      count += used[last].Polygon != used[last - 1].Polygon ? 1 : 0;
      ++last;
    }
    // An edge of ghost polygons only belongs to a neighbouring piece, which draws it (the
    // outer edge of the ghost layer is the cut, not a border). An edge between a real and
    // a ghost polygon is classified as in the whole data.
    bool allGhosts = true;
    for (size_t i = first; i < last && allGhosts; ++i)
    {
      allGhosts = isGhost[used[i].Polygon];
    }
    if (allGhosts)
    {
      internal.GhostEdges.push_back(used[first].Points);
    }
    else if (count == 1)
    {
      internal.StaticEdges.push_back(Internals::StaticEdge{ used[first].Points, BorderEdge });
    }
    else if (count >= 3)
    {
      internal.StaticEdges.push_back(Internals::StaticEdge{ used[first].Points, NonManifoldEdge });
    }
    else
    {
      const vtkIdType p = used[first].Polygon;
      const vtkIdType q = used[last - 1].Polygon;
      if (hasNormal[p] && hasNormal[q] &&
        vtkMath::Dot(normals[p].data(), normals[q].data()) < creaseCos)
      {
        internal.StaticEdges.push_back(Internals::StaticEdge{ used[first].Points, CreaseEdge });
      }
    }
    first = last;
  }
}

//------------------------------------------------------------------------------
int vtkToonPolyDataSilhouetteExtractor::RequestData(vtkInformation*,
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
  const bool hasPolys = points && input->GetNumberOfPolys() > 0;

  // View-independent edges: rebuilt only for a new surface or a new angle.
  if (input != internal.TableInput || input->GetMTime() > internal.TableTime.GetMTime() ||
    this->FeatureAngle != internal.TableAngle)
  {
    this->BuildEdgeTable(input);
    internal.TableInput = input;
    internal.TableAngle = this->FeatureAngle;
    internal.TableTime.Modified();
  }

  // Silhouette edges for this view.
  std::vector<Edge> silhouettes;
  vtkCamera* camera = this->Camera;
  if (this->Silhouettes && camera && hasPolys)
  {
    if (input != internal.SurfaceInput || input->GetMTime() > internal.SurfaceTime.GetMTime())
    {
      internal.Surface->Initialize();
      internal.Surface->SetPoints(points);
      internal.Surface->SetPolys(input->GetPolys());
      internal.SurfaceInput = input;
      internal.SurfaceTime.Modified();
    }
    vtkPolyDataSilhouette* filter = internal.Filter;
    if (camera->GetParallelProjection())
    {
      filter->SetDirectionToCameraVector();
    }
    else
    {
      filter->SetDirectionToCameraOrigin();
    }
    filter->SetCamera(camera);
    filter->SetProp3D(this->Prop3D);
    filter->Update();
    vtkCellArray* lines = filter->GetOutput()->GetLines();
    silhouettes.reserve(lines->GetNumberOfCells());
    auto cells = vtk::TakeSmartPointer(lines->NewIterator());
    for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
    {
      vtkIdType npts;
      const vtkIdType* pts;
      cells->GetCurrentCell(npts, pts);
      if (npts == 2 && pts[0] != pts[1])
      {
        silhouettes.push_back(MakeEdge(pts[0], pts[1]));
      }
    }
    // Hold neither: the camera may be deleted, and vtkPolyDataSilhouette does not count
    // its reference to the prop.
    filter->SetCamera(nullptr);
    filter->SetProp3D(nullptr);
    std::sort(silhouettes.begin(), silhouettes.end());
    silhouettes.erase(std::unique(silhouettes.begin(), silhouettes.end()), silhouettes.end());
    const std::vector<Edge>& ghostEdges = internal.GhostEdges;
    silhouettes.erase(std::remove_if(silhouettes.begin(),
                        silhouettes.end(),
                        [&ghostEdges](const Edge& edge)
                        { return std::binary_search(ghostEdges.begin(), ghostEdges.end(), edge); }),
      silhouettes.end());
  }

  if (!points)
  {
    return 1;
  }
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> kinds;
  kinds->SetName(GetEdgeKindArrayName());
  lines->AllocateEstimate(
    static_cast<vtkIdType>(silhouettes.size() + internal.StaticEdges.size()), 2);
  auto addLine = [&](const Edge& edge, unsigned char kind)
  {
    const vtkIdType ids[2] = { edge.first, edge.second };
    lines->InsertNextCell(2, ids);
    kinds->InsertNextValue(kind);
  };
  for (const Edge& edge : silhouettes)
  {
    addLine(edge, SilhouetteEdge);
  }
  for (const auto& edge : internal.StaticEdges)
  {
    const bool wanted = edge.Kind == BorderEdge ? this->Borders : this->Creases;
    if (wanted && !std::binary_search(silhouettes.begin(), silhouettes.end(), edge.Points))
    {
      addLine(edge.Points, edge.Kind);
    }
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetCellData()->AddArray(kinds);
  return 1;
}

//------------------------------------------------------------------------------
void vtkToonPolyDataSilhouetteExtractor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "EdgeTableBuildCount: " << this->EdgeTableBuildCount << "\n";
}
