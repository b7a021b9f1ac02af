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
#include "vtkToonLargeBuffer.h"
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
// when the surface's ids allow: the sides are the table's largest scratch space.
template <typename S>
struct Side
{
  S Other;
  S FaceAndWay;

  bool operator<(const Side& o) const
  {
    return this->Other < o.Other || (this->Other == o.Other && this->FaceAndWay < o.FaceAndWay);
  }
};

// Why the table is built the way it is (measured with toon-bench --only=view, llvmpipe, two
// cores of a virtual machine): a first touch of a 4 KiB page cost about 11 us there, so at 2M
// triangles the memory that the table and the extractor's per-surface arrays first touched
// cost more than all their arithmetic, and the table alone took 290 ms. So every large block
// is a vtkToonLargeBuffer (2 MiB pages), the counters are S wide and serve again for the
// edges, and the output arrays are written once, in parallel, without SetNumberOfTuples()'s
// allocation. Atomic counters shared by the threads cost as much again as plain ones in a
// range of polygons per thread (17 and 21 ms against 6 and 16 ms for the count and the
// scatter at 2M). Now the table takes about 55 ms there.

// The most polygon ranges the table's count and scatter run in parallel: each holds a counter
// per point.
constexpr vtkIdType MaximumRanges = 8;

// The edge table of polygons given as offsets and connectivity (either storage width), its
// ids written as Out (vtkTypeInt32 or vtkIdType, the type of edgePoints' and edgeFaces'
// values); ghosts holds 1 per ghost polygon, or is null when there are none.
template <typename S, typename Out, typename Id>
void BuildTable(const Id* offsets,
  const Id* connectivity,
  const unsigned char* ghosts,
  vtkIdType polygons,
  vtkIdType points,
  vtkDataArray* edgePoints,
  vtkDataArray* edgeFaces,
  vtkUnsignedCharArray* edgeFlags)
{
  // The polygons in one contiguous range per thread (at most MaximumRanges), each with
  // counters of its own, so that no counter is shared (no atomics) and the sides land in a
  // fixed order.
  const vtkIdType ranges = std::max<vtkIdType>(1,
    std::min<vtkIdType>({ vtkSMPTools::GetEstimatedNumberOfThreads(), MaximumRanges,
      polygons / 4096 }));
  const vtkIdType stride = points + 1;
  // 1. How many sides each point is the smaller end of, in each range.
  vtkToonLargeBuffer::Pointer<S> count = vtkToonLargeBuffer::Make<S>(ranges * stride);
  vtkToonLargeBuffer::Pointer<S> start = vtkToonLargeBuffer::Make<S>(points + 1);
  if (!count || !start)
  {
    return;
  }
  auto forEachSide = [&](vtkIdType range, auto&& visit)
  {
    const vtkIdType firstFace = polygons * range / ranges;
    const vtkIdType lastFace = polygons * (range + 1) / ranges;
    for (vtkIdType face = firstFace; face < lastFace; ++face)
    {
      const vtkIdType first = static_cast<vtkIdType>(offsets[face]);
      const vtkIdType n = static_cast<vtkIdType>(offsets[face + 1]) - first;
      for (vtkIdType i = 0; i < n; ++i)
      {
        const vtkIdType a = static_cast<vtkIdType>(connectivity[first + i]);
        const vtkIdType b =
          static_cast<vtkIdType>(connectivity[first + (i + 1 < n ? i + 1 : 0)]);
        if (a != b)
        {
          visit(face, a, b);
        }
      }
    }
  };
  vtkSMPTools::For(0, ranges, 1,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType r = begin; r < end; ++r)
      {
        S* mine = count.get() + r * stride;
        std::fill(mine, mine + stride, S(0));
        forEachSide(r, [mine](vtkIdType, vtkIdType a, vtkIdType b) { ++mine[std::min(a, b)]; });
      }
    });
  // 2. Buckets by smaller point, each range's sides after the earlier ranges'; the counters
  // become each range's next free slot in the bucket.
  S next = 0;
  for (vtkIdType p = 0; p < points; ++p)
  {
    start[p] = next;
    for (vtkIdType r = 0; r < ranges; ++r)
    {
      S& here = count[r * stride + p];
      const S sides = here;
      here = next;
      next += sides;
    }
  }
  start[points] = next;
  const vtkIdType sideCount = static_cast<vtkIdType>(next);
  vtkToonLargeBuffer::Pointer<Side<S>> sides = vtkToonLargeBuffer::Make<Side<S>>(sideCount);
  if (!sides)
  {
    return;
  }
  vtkSMPTools::For(0, ranges, 1,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType r = begin; r < end; ++r)
      {
        S* mine = count.get() + r * stride;
        forEachSide(r,
          [&](vtkIdType f, vtkIdType a, vtkIdType b)
          {
            sides[mine[std::min(a, b)]++] =
              Side<S>{ static_cast<S>(std::max(a, b)), static_cast<S>(2 * f + (a < b ? 0 : 1)) };
          });
      }
    });
  // The first range's counters are reused for each point's edges.
  S* edgesOf = count.get();
  // 3. Each bucket sorted, and its edges counted.
  vtkSMPTools::For(0, points,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType p = begin; p < end; ++p)
      {
        Side<S>* first = sides.get() + start[p];
        Side<S>* last = sides.get() + start[p + 1];
        // A bucket holds about three sides: insertion sort, unless it is a long one (the
        // centre of a fan).
        if (last - first > 32)
        {
          std::sort(first, last);
        }
        for (Side<S>* s = first + 1; s < last; ++s)
        {
          const Side<S> side = *s;
          Side<S>* to = s;
          for (; to > first && side < to[-1]; --to)
          {
            to[0] = to[-1];
          }
          *to = side;
        }
        S edges = 0;
        for (const Side<S>* s = first; s < last; ++s)
        {
          edges += (s == first || s->Other != s[-1].Other) ? 1 : 0;
        }
        edgesOf[p] = edges;
      }
    });
  // edgesOf becomes each point's first edge.
  S total = 0;
  for (vtkIdType p = 0; p < points; ++p)
  {
    const S here = edgesOf[p];
    edgesOf[p] = total;
    total += here;
  }
  // 4. One tuple per edge.
  Out* pointIds =
    vtkToonLargeBuffer::Resize(vtkAOSDataArrayTemplate<Out>::FastDownCast(edgePoints), 2, total);
  Out* faceIds =
    vtkToonLargeBuffer::Resize(vtkAOSDataArrayTemplate<Out>::FastDownCast(edgeFaces), 2, total);
  unsigned char* flags = vtkToonLargeBuffer::Resize(edgeFlags, 1, total);
  if (!pointIds || !faceIds || !flags)
  {
    edgePoints->SetNumberOfTuples(0);
    edgeFaces->SetNumberOfTuples(0);
    edgeFlags->SetNumberOfTuples(0);
    return;
  }
  vtkSMPTools::For(0, points,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType p = begin; p < end; ++p)
      {
        vtkIdType edge = static_cast<vtkIdType>(edgesOf[p]);
        const vtkIdType bucketEnd = static_cast<vtkIdType>(start[p + 1]);
        for (vtkIdType s = static_cast<vtkIdType>(start[p]); s < bucketEnd;)
        {
          vtkIdType last = s;
          vtkIdType left = -1, right = -1;
          const vtkIdType firstFace = static_cast<vtkIdType>(sides[s].FaceAndWay / 2);
          vtkIdType distinct = 0, previous = -1;
          bool allGhosts = ghosts != nullptr;
          while (last < bucketEnd && sides[last].Other == sides[s].Other)
          {
            const vtkIdType face = static_cast<vtkIdType>(sides[last].FaceAndWay / 2);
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
          pointIds[2 * edge] = static_cast<Out>(p);
          pointIds[2 * edge + 1] = static_cast<Out>(sides[s].Other);
          faceIds[2 * edge] = static_cast<Out>(left);
          faceIds[2 * edge + 1] = static_cast<Out>(right);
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
void vtkToonTopologySurfaceFilter::AddEdgeTable(vtkPolyData* surface, bool wideIds)
{
  if (!surface)
  {
    return;
  }
  ++EdgeTableBuilds;
  vtkCellArray* polys = surface->GetPolys();
  const vtkIdType points = surface->GetNumberOfPoints();
  const vtkIdType polygons = polys ? polys->GetNumberOfCells() : 0;
  const vtkIdType corners = polys ? polys->GetNumberOfConnectivityIds() : 0;

  // The id arrays in 32 bits when every point id, polygon id and -1 fits (vtkCellArray's rule
  // for its storage): at 16 bytes an edge in 64 bits they were the table's largest part.
  const vtkIdType limit32 = std::numeric_limits<vtkTypeInt32>::max();
  const bool narrow = !wideIds && points <= limit32 && polygons <= limit32;
  vtkSmartPointer<vtkDataArray> edgePoints;
  vtkSmartPointer<vtkDataArray> edgeFaces;
  if (narrow)
  {
    edgePoints = vtkSmartPointer<vtkTypeInt32Array>::New();
    edgeFaces = vtkSmartPointer<vtkTypeInt32Array>::New();
  }
  else
  {
    edgePoints = vtkSmartPointer<vtkIdTypeArray>::New();
    edgeFaces = vtkSmartPointer<vtkIdTypeArray>::New();
  }
  edgePoints->SetName(GetEdgePointsArrayName());
  edgeFaces->SetName(GetEdgeFacesArrayName());
  vtkNew<vtkUnsignedCharArray> edgeFlags;
  edgeFlags->SetName(GetEdgeFlagsArrayName());
  edgePoints->SetNumberOfComponents(2);
  edgeFaces->SetNumberOfComponents(2);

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
    const auto buildAs = [&](auto sideType, auto idType)
    {
      using S = decltype(sideType);
      using Out = decltype(idType);
      if (polys->IsStorage64Bit())
      {
        BuildTable<S, Out>(polys->GetOffsetsArray64()->GetPointer(0),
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
        BuildTable<S, Out>(polys->GetOffsetsArray32()->GetPointer(0),
          polys->GetConnectivityArray32()->GetPointer(0),
          ghostValues,
          polygons,
          points,
          edgePoints,
          edgeFaces,
          edgeFlags);
      }
    };
    const auto build = [&](auto sideType)
    {
      if (narrow)
      {
        buildAs(sideType, vtkTypeInt32());
      }
      else
      {
        buildAs(sideType, vtkIdType());
      }
    };
    // 32-bit sides and counters hold point ids, 2 * polygon id + 1 and side counts.
    const vtkIdType limit = std::numeric_limits<vtkTypeUInt32>::max();
    if (points < limit && polygons <= (limit - 1) / 2 && corners < limit)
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
    { static_cast<vtkAbstractArray*>(edgePoints), static_cast<vtkAbstractArray*>(edgeFaces),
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
  vtkDataArray* points = FieldArray(surface, GetEdgePointsArrayName());
  vtkDataArray* faces = FieldArray(surface, GetEdgeFacesArrayName());
  if (!source || source->GetNumberOfValues() != 3 ||
    !VisitEdgeIds(points, faces, [](const auto*, const auto*) {}) ||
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
vtkDataArray* vtkToonTopologySurfaceFilter::GetEdgePoints(vtkPolyData* surface)
{
  return HasEdgeTable(surface) ? FieldArray(surface, GetEdgePointsArrayName()) : nullptr;
}

//------------------------------------------------------------------------------
vtkDataArray* vtkToonTopologySurfaceFilter::GetEdgeFaces(vtkPolyData* surface)
{
  return HasEdgeTable(surface) ? FieldArray(surface, GetEdgeFacesArrayName()) : nullptr;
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
