// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonTopologySurfaceFilter.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCleanPolyData.h"
#include "vtkToonRemoveDuplicateFaces.h"
#include "vtkTriangleFilter.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <atomic>
#include <limits>
#include <memory>
#include <vector>

vtkStandardNewMacro(vtkToonTopologySurfaceFilter);

namespace
{
std::atomic<int> EdgeTableBuilds{ 0 };

// A polygon side as seen from its smaller point: the larger point and the polygon, with the
// side's direction in the lowest bit (0: from the smaller id to the larger). Stored in 32 bits
// when the surface's ids allow: the sides are the table's largest scratch space, and on the
// machines measured (see docs/benchmarks.md) its first touch cost more than its sorting.
template<typename S>
struct Side
{
  S Other;
  S FaceAndWay;

  bool operator<(const Side& o) const
  {
    return this->Other < o.Other || (this->Other == o.Other && this->FaceAndWay < o.FaceAndWay);
  }
};

// The edge table of polygons given as offsets and connectivity (either storage width); ghosts
// holds 1 per ghost polygon, or is null when there are none.
template<typename S, typename Id>
void BuildTable(const Id* offsets,
  const Id* connectivity,
  const unsigned char* ghosts,
  vtkIdType polygons,
  vtkIdType points,
  vtkIdTypeArray* edgePoints,
  vtkIdTypeArray* edgeFaces,
  vtkUnsignedCharArray* edgeFlags)
{
  // 1. How many sides each point is the smaller end of.
  std::unique_ptr<std::atomic<vtkIdType>[]> count(new std::atomic<vtkIdType>[points + 1]);
  vtkSMPTools::For(0, points + 1,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        count[i].store(0, std::memory_order_relaxed);
      }
    });
  auto forEachSide = [&](vtkIdType face, auto&& visit)
  {
    const vtkIdType first = static_cast<vtkIdType>(offsets[face]);
    const vtkIdType n = static_cast<vtkIdType>(offsets[face + 1]) - first;
    for (vtkIdType i = 0; i < n; ++i)
    {
      const vtkIdType a = static_cast<vtkIdType>(connectivity[first + i]);
      const vtkIdType b = static_cast<vtkIdType>(connectivity[first + (i + 1) % n]);
      if (a != b)
      {
        visit(a, b);
      }
    }
  };
  vtkSMPTools::For(0, polygons,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType f = begin; f < end; ++f)
      {
        forEachSide(f,
          [&](vtkIdType a, vtkIdType b)
          { count[std::min(a, b)].fetch_add(1, std::memory_order_relaxed); });
      }
    });
  // 2. Buckets by smaller point.
  std::vector<vtkIdType> start(points + 1, 0);
  for (vtkIdType p = 0; p < points; ++p)
  {
    start[p + 1] = start[p] + count[p].load(std::memory_order_relaxed);
    count[p].store(start[p], std::memory_order_relaxed);
  }
  // Not value-initialised: every slot is written below.
  std::unique_ptr<Side<S>[]> sides(new Side<S>[start[points]]);
  vtkSMPTools::For(0, polygons,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType f = begin; f < end; ++f)
      {
        forEachSide(f,
          [&](vtkIdType a, vtkIdType b)
          {
            const vtkIdType low = std::min(a, b);
            const vtkIdType slot = count[low].fetch_add(1, std::memory_order_relaxed);
            sides[slot] =
              Side<S>{ static_cast<S>(std::max(a, b)), static_cast<S>(2 * f + (a < b ? 0 : 1)) };
          });
      }
    });
  // 3. Each bucket sorted (they are a few sides long), and its edges counted.
  std::vector<vtkIdType> edgesOf(points + 1, 0);
  vtkSMPTools::For(0, points,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType p = begin; p < end; ++p)
      {
        std::sort(sides.get() + start[p], sides.get() + start[p + 1]);
        vtkIdType edges = 0;
        for (vtkIdType s = start[p]; s < start[p + 1]; ++s)
        {
          edges += (s == start[p] || sides[s].Other != sides[s - 1].Other) ? 1 : 0;
        }
        edgesOf[p] = edges;
      }
    });
  vtkIdType total = 0;
  for (vtkIdType p = 0; p <= points; ++p)
  {
    const vtkIdType here = edgesOf[p];
    edgesOf[p] = total;
    total += here;
  }
  // 4. One tuple per edge.
  edgePoints->SetNumberOfComponents(2);
  edgePoints->SetNumberOfTuples(total);
  edgeFaces->SetNumberOfComponents(2);
  edgeFaces->SetNumberOfTuples(total);
  edgeFlags->SetNumberOfComponents(1);
  edgeFlags->SetNumberOfTuples(total);
  vtkIdType* pointIds = edgePoints->GetPointer(0);
  vtkIdType* faceIds = edgeFaces->GetPointer(0);
  unsigned char* flags = edgeFlags->GetPointer(0);
  vtkSMPTools::For(0, points,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType p = begin; p < end; ++p)
      {
        vtkIdType edge = edgesOf[p];
        for (vtkIdType s = start[p]; s < start[p + 1];)
        {
          vtkIdType last = s;
          vtkIdType left = -1, right = -1, firstFace = sides[s].FaceAndWay / 2;
          vtkIdType distinct = 0, previous = -1;
          bool allGhosts = ghosts != nullptr;
          while (last < start[p + 1] && sides[last].Other == sides[s].Other)
          {
            const vtkIdType face = sides[last].FaceAndWay / 2;
            (sides[last].FaceAndWay % 2 == 0 ? left : right) = face;
            distinct += face != previous ? 1 : 0;
            allGhosts = allGhosts && ghosts[face];
            previous = face;
            ++last;
          }
          unsigned char flag = static_cast<unsigned char>(std::min<vtkIdType>(distinct, 3));
          if (allGhosts)
          {
            flag |= vtkToonTopologySurfaceFilter::GhostEdge;
          }
          if (distinct == 2 && (left < 0 || right < 0))
          {
            // Both run the same way: the later in the first slot, the earlier in the second.
            left = std::max(left, right);
            right = firstFace;
            flag |= vtkToonTopologySurfaceFilter::OneWayEdge;
          }
          pointIds[2 * edge] = p;
          pointIds[2 * edge + 1] = sides[s].Other;
          faceIds[2 * edge] = left;
          faceIds[2 * edge + 1] = right;
          flags[edge] = flag;
          ++edge;
          s = last;
        }
      }
    });
}

vtkDataArray* FieldArray(vtkPolyData* surface, const char* name)
{
  vtkFieldData* field = surface ? surface->GetFieldData() : nullptr;
  return field ? field->GetArray(name) : nullptr;
}
}

//------------------------------------------------------------------------------
vtkToonTopologySurfaceFilter::vtkToonTopologySurfaceFilter() = default;

//------------------------------------------------------------------------------
vtkToonTopologySurfaceFilter::~vtkToonTopologySurfaceFilter() = default;

//------------------------------------------------------------------------------
const char* vtkToonTopologySurfaceFilter::GetEdgePointsArrayName()
{
  return "ToonEdgePoints";
}

//------------------------------------------------------------------------------
const char* vtkToonTopologySurfaceFilter::GetEdgeFacesArrayName()
{
  return "ToonEdgeFaces";
}

//------------------------------------------------------------------------------
const char* vtkToonTopologySurfaceFilter::GetEdgeFlagsArrayName()
{
  return "ToonEdgeFlags";
}

//------------------------------------------------------------------------------
const char* vtkToonTopologySurfaceFilter::GetEdgeTableSourceArrayName()
{
  return "ToonEdgeTableSource";
}

//------------------------------------------------------------------------------
int vtkToonTopologySurfaceFilter::GetEdgeTableBuildCount()
{
  return EdgeTableBuilds.load();
}

//------------------------------------------------------------------------------
void vtkToonTopologySurfaceFilter::AddEdgeTable(vtkPolyData* surface)
{
  if (!surface)
  {
    return;
  }
  ++EdgeTableBuilds;
  vtkNew<vtkIdTypeArray> edgePoints;
  edgePoints->SetName(GetEdgePointsArrayName());
  vtkNew<vtkIdTypeArray> edgeFaces;
  edgeFaces->SetName(GetEdgeFacesArrayName());
  vtkNew<vtkUnsignedCharArray> edgeFlags;
  edgeFlags->SetName(GetEdgeFlagsArrayName());
  edgePoints->SetNumberOfComponents(2);
  edgeFaces->SetNumberOfComponents(2);

  vtkCellArray* polys = surface->GetPolys();
  const vtkIdType points = surface->GetNumberOfPoints();
  const vtkIdType polygons = polys ? polys->GetNumberOfCells() : 0;
  const vtkIdType corners = polys ? polys->GetNumberOfConnectivityIds() : 0;
  if (polygons > 0 && points > 0)
  {
    // Which polygons are ghosts; none when the surface has no ghost array or no ghost polygon.
    std::vector<unsigned char> ghosts;
    if (vtkUnsignedCharArray* ghostArray = surface->GetCellGhostArray())
    {
      // The polygons follow the vertices and lines in cell order.
      const vtkIdType first = surface->GetNumberOfVerts() + surface->GetNumberOfLines();
      if (first + polygons <= ghostArray->GetNumberOfValues())
      {
        ghosts.resize(polygons);
        bool any = false;
        for (vtkIdType f = 0; f < polygons; ++f)
        {
          ghosts[f] =
            (ghostArray->GetValue(first + f) & vtkDataSetAttributes::DUPLICATECELL) ? 1 : 0;
          any = any || ghosts[f];
        }
        if (!any)
        {
          ghosts.clear();
        }
      }
    }
    const unsigned char* ghostValues = ghosts.empty() ? nullptr : ghosts.data();
    const auto build = [&](auto sideType)
    {
      using S = decltype(sideType);
      if (polys->IsStorage64Bit())
      {
        BuildTable<S>(polys->GetOffsetsArray64()->GetPointer(0),
          polys->GetConnectivityArray64()->GetPointer(0),
          ghostValues,
          polygons,
          points,
          edgePoints,
          edgeFaces,
          edgeFlags);
      }
      else
      {
        BuildTable<S>(polys->GetOffsetsArray32()->GetPointer(0),
          polys->GetConnectivityArray32()->GetPointer(0),
          ghostValues,
          polygons,
          points,
          edgePoints,
          edgeFaces,
          edgeFlags);
      }
    };
    // 32-bit sides hold point ids and 2 * polygon id + 1.
    const vtkIdType limit = std::numeric_limits<vtkTypeUInt32>::max();
    if (points <= limit && polygons <= (limit - 1) / 2)
    {
      build(vtkTypeUInt32());
    }
    else
    {
      build(vtkIdType());
    }
  }
  vtkNew<vtkIdTypeArray> source;
  source->SetName(GetEdgeTableSourceArrayName());
  source->SetNumberOfValues(3);
  source->SetValue(0, points);
  source->SetValue(1, polygons);
  source->SetValue(2, corners);

  // A field data of its own: the input's may be shared with shallow copies.
  vtkNew<vtkFieldData> field;
  if (vtkFieldData* old = surface->GetFieldData())
  {
    field->ShallowCopy(old);
  }
  for (vtkAbstractArray* array :
    { static_cast<vtkAbstractArray*>(edgePoints.Get()), static_cast<vtkAbstractArray*>(edgeFaces),
      static_cast<vtkAbstractArray*>(edgeFlags), static_cast<vtkAbstractArray*>(source) })
  {
    field->RemoveArray(array->GetName());
    field->AddArray(array);
  }
  surface->SetFieldData(field);
}

//------------------------------------------------------------------------------
bool vtkToonTopologySurfaceFilter::HasEdgeTable(vtkPolyData* surface)
{
  auto* source =
    vtkIdTypeArray::SafeDownCast(FieldArray(surface, GetEdgeTableSourceArrayName()));
  if (!source || source->GetNumberOfValues() != 3 ||
    !vtkIdTypeArray::SafeDownCast(FieldArray(surface, GetEdgePointsArrayName())) ||
    !vtkIdTypeArray::SafeDownCast(FieldArray(surface, GetEdgeFacesArrayName())) ||
    !vtkUnsignedCharArray::SafeDownCast(FieldArray(surface, GetEdgeFlagsArrayName())))
  {
    return false;
  }
  vtkCellArray* polys = surface->GetPolys();
  return source->GetValue(0) == surface->GetNumberOfPoints() &&
    source->GetValue(1) == (polys ? polys->GetNumberOfCells() : 0) &&
    source->GetValue(2) == (polys ? polys->GetNumberOfConnectivityIds() : 0);
}

//------------------------------------------------------------------------------
vtkIdTypeArray* vtkToonTopologySurfaceFilter::GetEdgePoints(vtkPolyData* surface)
{
  return HasEdgeTable(surface)
    ? vtkIdTypeArray::SafeDownCast(FieldArray(surface, GetEdgePointsArrayName()))
    : nullptr;
}

//------------------------------------------------------------------------------
vtkIdTypeArray* vtkToonTopologySurfaceFilter::GetEdgeFaces(vtkPolyData* surface)
{
  return HasEdgeTable(surface)
    ? vtkIdTypeArray::SafeDownCast(FieldArray(surface, GetEdgeFacesArrayName()))
    : nullptr;
}

//------------------------------------------------------------------------------
vtkUnsignedCharArray* vtkToonTopologySurfaceFilter::GetEdgeFlags(vtkPolyData* surface)
{
  return HasEdgeTable(surface)
    ? vtkUnsignedCharArray::SafeDownCast(FieldArray(surface, GetEdgeFlagsArrayName()))
    : nullptr;
}

namespace
{
/**
 * The ghost flags (vtkGhostType) of the input's polygons and strips, the one cell array a
 * topology surface keeps: the outlines read it for vtkToonEdgeExtractor's ghost rule (no line
 * along a piece boundary under MPI). The input's cells run verts, lines, polys, strips.
 */
void PassPolygonGhosts(vtkPolyData* input, vtkPolyData* output)
{
  vtkUnsignedCharArray* ghosts = input->GetCellGhostArray();
  if (!ghosts)
  {
    return;
  }
  const vtkIdType first = input->GetNumberOfVerts() + input->GetNumberOfLines();
  const vtkIdType count = input->GetNumberOfPolys() + input->GetNumberOfStrips();
  if (first + count > ghosts->GetNumberOfValues())
  {
    return;
  }
  vtkNew<vtkUnsignedCharArray> polygons;
  polygons->SetName(ghosts->GetName());
  polygons->SetNumberOfValues(count);
  for (vtkIdType i = 0; i < count; ++i)
  {
    polygons->SetValue(i, ghosts->GetValue(first + i));
  }
  output->GetCellData()->AddArray(polygons);
}
}

//------------------------------------------------------------------------------
int vtkToonTopologySurfaceFilter::RequestData(vtkInformation*,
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
  output->Initialize();
  if (HasEdgeTable(input) && input->GetNumberOfStrips() == 0)
  {
    // A topology surface already: its edge table is current.
    output->SetPoints(input->GetPoints());
    output->SetPolys(input->GetPolys());
    output->GetPointData()->SetNormals(input->GetPointData()->GetNormals());
    PassPolygonGhosts(input, output);
    output->SetFieldData(input->GetFieldData());
    return 1;
  }

  // The geometry alone (the normals too when the points are merged already).
  vtkNew<vtkPolyData> bare;
  bare->SetPoints(input->GetPoints());
  bare->SetPolys(input->GetPolys());
  bare->SetStrips(input->GetStrips());
  PassPolygonGhosts(input, bare);
  if (!this->MergePoints)
  {
    bare->GetPointData()->SetNormals(input->GetPointData()->GetNormals());
  }
  vtkSmartPointer<vtkPolyData> surface = bare.Get();
  const vtkIdType triangles = surface->GetPolys() ? surface->GetPolys()->IsHomogeneous() : 0;
  if (surface->GetNumberOfStrips() > 0 || (triangles != 3 && surface->GetNumberOfPolys() > 0))
  {
    vtkNew<vtkTriangleFilter> triangulate;
    triangulate->SetInputData(surface);
    triangulate->PassVertsOff();
    triangulate->PassLinesOff();
    triangulate->Update();
    surface = triangulate->GetOutput();
  }
  if (this->MergePoints && surface->GetNumberOfPoints() > 0)
  {
    vtkNew<vtkStaticCleanPolyData> merge;
    merge->SetInputData(surface);
    merge->ToleranceIsAbsoluteOff();
    merge->SetTolerance(0.0);
    merge->ConvertLinesToPointsOff();
    merge->ConvertPolysToLinesOff();
    merge->ConvertStripsToPolysOff();
    merge->Update();
    surface = merge->GetOutput();
  }
  vtkNew<vtkToonRemoveDuplicateFaces> unique;
  unique->SetInputData(surface);
  unique->Update();
  output->ShallowCopy(unique->GetOutput());
  output->SetFieldData(nullptr);
  vtkNew<vtkFieldData> field;
  output->SetFieldData(field);
  AddEdgeTable(output);
  return 1;
}

//------------------------------------------------------------------------------
void vtkToonTopologySurfaceFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MergePoints: " << (this->MergePoints ? "On" : "Off") << "\n";
}
