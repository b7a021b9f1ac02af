// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonSurfaceFilter.h"

#include "vtkAbstractArray.h"
#include "vtkAppendPolyData.h"
#include "vtkCell.h"
#include "vtkCell3D.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCellTypes.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkFloatArray.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCleanPolyData.h"
#include "vtkToonFaceHash.h"
#include "vtkToonImageSurface.h"
#include "vtkToonRemoveDuplicateFaces.h"
#include "vtkToonSurfaceKernels.h"
#include "vtkToonTopologySurfaceFilter.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <vector>

vtkStandardNewMacro(vtkToonSurfaceFilter);

namespace
{
constexpr const char* BlockIdArrayName = "BlockId";

/**
 * A shallow copy of data, so that the internal pipelines below never become the producer of
 * a data object that belongs to the caller's pipeline.
 */
vtkSmartPointer<vtkDataSet> ShallowCopyOf(vtkDataSet* data)
{
  vtkSmartPointer<vtkDataSet> copy = vtkSmartPointer<vtkDataSet>::Take(data->NewInstance());
  copy->ShallowCopy(data);
  return copy;
}

/**
 * Appends pieces into output; an empty list gives an empty output.
 */
void AppendInto(const std::vector<vtkSmartPointer<vtkPolyData>>& pieces, vtkPolyData* output)
{
  if (pieces.empty())
  {
    output->Initialize();
    return;
  }
  if (pieces.size() == 1)
  {
    output->ShallowCopy(pieces.front());
    return;
  }
  vtkNew<vtkAppendPolyData> append;
  for (const auto& piece : pieces)
  {
    append->AddInputData(piece);
  }
  append->Update();
  output->ShallowCopy(append->GetOutput());
}

void AddBlockId(vtkPolyData* piece, int blockId)
{
  vtkNew<vtkIntArray> ids;
  ids->SetName(BlockIdArrayName);
  ids->SetNumberOfTuples(piece->GetNumberOfCells());
  ids->FillValue(blockId);
  piece->GetCellData()->AddArray(ids);
}

/**
 * Whether surface holds only triangles, single vertices and two-point lines, and no strips:
 * then vtkTriangleFilter (passing vertices and lines) would return it unchanged.
 */
bool IsTriangulated(vtkPolyData* surface)
{
  auto homogeneous = [](vtkCellArray* cells, vtkIdType size)
  {
    const vtkIdType found = cells->IsHomogeneous();
    return found == 0 || found == size;
  };
  return surface->GetNumberOfStrips() == 0 && homogeneous(surface->GetPolys(), 3) &&
    homogeneous(surface->GetVerts(), 1) && homogeneous(surface->GetLines(), 2);
}

bool SamePoint(const double a[3], const double b[3])
{
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

/**
 * Whether triangle (a, b, c) of points has two points at the same coordinates: exact merging
 * makes it degenerate, and vtkStaticCleanPolyData drops it.
 */
bool CollapsesWhenMerged(vtkPoints* points, const vtkIdType* ids)
{
  double a[3], b[3], c[3];
  points->GetPoint(ids[0], a);
  points->GetPoint(ids[1], b);
  points->GetPoint(ids[2], c);
  return SamePoint(a, b) || SamePoint(b, c) || SamePoint(c, a);
}

/**
 * match[i]: the triangle of merged that triangle i of triangles became, or -1 where the merge
 * dropped it. merged is triangles after exact merging: vtkStaticCleanPolyData keeps the order
 * of the triangles and drops only those that collapse. False (with a warning) when merged
 * does not fit that description.
 */
bool MatchMerged(vtkPolyData* triangles, vtkPolyData* merged, std::vector<vtkIdType>& match)
{
  vtkCellArray* polys = triangles->GetPolys();
  const vtkIdType count = polys->GetNumberOfCells();
  const vtkIdType mergedCount = merged->GetPolys()->GetNumberOfCells();
  match.resize(count);
  if (mergedCount == count)
  {
    std::iota(match.begin(), match.end(), 0);
    return true;
  }
  vtkPoints* points = triangles->GetPoints();
  vtkNew<vtkIdList> scratch;
  vtkIdType next = 0;
  for (vtkIdType i = 0; i < count; ++i)
  {
    polys->GetCellAtId(i, scratch);
    match[i] = CollapsesWhenMerged(points, scratch->GetPointer(0)) ? -1 : next++;
  }
  if (next != mergedCount)
  {
    vtkGenericWarningMacro("The merged surface does not match the triangles ("
      << mergedCount << " merged, " << next << " expected); the winding is left as it is.");
    return false;
  }
  return true;
}

/**
 * triangles with each triangle wound as the matching triangle of merged (see MatchMerged()),
 * after vtkPolyDataNormals made merged's winding consistent. Triangles that the merge dropped
 * keep their winding. Returns triangles itself when nothing turns.
 */
vtkSmartPointer<vtkPolyData> WoundLike(vtkPolyData* triangles, vtkPolyData* merged)
{
  vtkCellArray* polys = triangles->GetPolys();
  vtkCellArray* mergedPolys = merged->GetPolys();
  vtkPoints* points = triangles->GetPoints();
  vtkPoints* mergedPoints = merged->GetPoints();
  const vtkIdType count = polys->GetNumberOfCells();

  std::vector<vtkIdType> match;
  if (!MatchMerged(triangles, merged, match))
  {
    return triangles;
  }

  // turn[i]: triangle i is wound against its merged triangle. The merged triangle has the same
  // corners, so the corner after the one at triangle i's first point says which way it runs.
  std::vector<unsigned char> turn(count, 0);
  vtkSMPTools::For(0,
    count,
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkNew<vtkIdList> scratch;
      vtkNew<vtkIdList> mergedScratch;
      for (vtkIdType i = begin; i < end; ++i)
      {
        if (match[i] < 0)
        {
          continue;
        }
        // The vtkIdList form copies the ids, so that threads share no scratch space.
        polys->GetCellAtId(i, scratch);
        mergedPolys->GetCellAtId(match[i], mergedScratch);
        const vtkIdType* ids = scratch->GetPointer(0);
        const vtkIdType* mergedIds = mergedScratch->GetPointer(0);
        double first[3], second[3], corner[3];
        points->GetPoint(ids[0], first);
        points->GetPoint(ids[1], second);
        for (vtkIdType k = 0; k < 3; ++k)
        {
          mergedPoints->GetPoint(mergedIds[k], corner);
          if (SamePoint(corner, first))
          {
            mergedPoints->GetPoint(mergedIds[(k + 1) % 3], corner);
            turn[i] = SamePoint(corner, second) ? 0 : 1;
            break;
          }
        }
      }
    });
  if (std::find(turn.begin(), turn.end(), 1) == turn.end())
  {
    return triangles;
  }

  vtkNew<vtkCellArray> turned;
  turned->DeepCopy(polys);
  for (vtkIdType i = 0; i < count; ++i)
  {
    if (turn[i])
    {
      turned->ReverseCellAtId(i);
    }
  }
  vtkSmartPointer<vtkPolyData> oriented = vtkSmartPointer<vtkPolyData>::New();
  oriented->ShallowCopy(triangles);
  oriented->SetPolys(turned);
  return oriented;
}

/**
 * A surface on geometry's points and point data with the given polygons and strips, its cell
 * data copied from cellSource at cellIds (one id per polygon, then one per strip).
 */
vtkSmartPointer<vtkPolyData> NewSurface(vtkPolyData* geometry,
  vtkCellArray* polys,
  vtkCellArray* strips,
  vtkCellData* cellSource,
  vtkIdList* cellIds)
{
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(geometry->GetPoints());
  surface->GetPointData()->ShallowCopy(geometry->GetPointData());
  surface->SetPolys(polys);
  if (strips && strips->GetNumberOfCells() > 0)
  {
    surface->SetStrips(strips);
  }
  vtkNew<vtkIdList> to;
  to->SetNumberOfIds(cellIds->GetNumberOfIds());
  std::iota(to->begin(), to->end(), 0);
  vtkCellData* cells = surface->GetCellData();
  cells->CopyAllocate(cellSource, cellIds->GetNumberOfIds());
  cells->CopyData(cellSource, cellIds, to);
  return surface;
}

/**
 * The polygons i of polys with keep[i] set, in order; ids[k] gets the cell-data id of the k-th
 * kept one (firstId + i).
 */
vtkSmartPointer<vtkCellArray> KeepCells(vtkCellArray* polys,
  const std::vector<unsigned char>& keep,
  vtkIdType firstId,
  vtkIdList* ids)
{
  auto kept = vtkSmartPointer<vtkCellArray>::New();
  kept->AllocateEstimate(polys->GetNumberOfCells(), 3);
  vtkNew<vtkIdList> scratch;
  for (vtkIdType i = 0; i < polys->GetNumberOfCells(); ++i)
  {
    if (keep[i])
    {
      polys->GetCellAtId(i, scratch);
      kept->InsertNextCell(scratch);
      ids->InsertNextId(firstId + i);
    }
  }
  return kept;
}

/**
 * surface without the points that no cell uses (the points of dropped vertices, lines and
 * interior faces), its cells renumbered; surface itself when every point is used.
 */
vtkSmartPointer<vtkPolyData> WithoutUnusedPoints(vtkPolyData* surface)
{
  const vtkIdType count = surface->GetNumberOfPoints();
  std::vector<vtkIdType> renumber(count, -1);
  vtkCellArray* arrays[4] = {
    surface->GetVerts(), surface->GetLines(), surface->GetPolys(), surface->GetStrips()
  };
  for (vtkCellArray* cells : arrays)
  {
    if (!cells)
    {
      continue;
    }
    auto iter = vtk::TakeSmartPointer(cells->NewIterator());
    for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
    {
      vtkIdType npts;
      const vtkIdType* pts;
      iter->GetCurrentCell(npts, pts);
      for (vtkIdType k = 0; k < npts; ++k)
      {
        renumber[pts[k]] = 0;
      }
    }
  }
  vtkNew<vtkIdList> from;
  for (vtkIdType p = 0; p < count; ++p)
  {
    if (renumber[p] == 0)
    {
      renumber[p] = from->GetNumberOfIds();
      from->InsertNextId(p);
    }
  }
  const vtkIdType used = from->GetNumberOfIds();
  if (used == count)
  {
    return surface;
  }
  vtkNew<vtkIdList> to;
  to->SetNumberOfIds(used);
  std::iota(to->begin(), to->end(), 0);
  auto compact = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(surface->GetPoints()->GetDataType());
  points->SetNumberOfPoints(used);
  for (vtkIdType p = 0; p < used; ++p)
  {
    points->SetPoint(p, surface->GetPoints()->GetPoint(from->GetId(p)));
  }
  compact->SetPoints(points);
  compact->GetPointData()->CopyAllocate(surface->GetPointData(), used);
  compact->GetPointData()->CopyData(surface->GetPointData(), from, to);
  vtkSmartPointer<vtkCellArray> renumbered[4];
  std::vector<vtkIdType> ids;
  for (int a = 0; a < 4; ++a)
  {
    renumbered[a] = vtkSmartPointer<vtkCellArray>::New();
    if (!arrays[a])
    {
      continue;
    }
    renumbered[a]->AllocateExact(
      arrays[a]->GetNumberOfCells(), arrays[a]->GetNumberOfConnectivityIds());
    auto iter = vtk::TakeSmartPointer(arrays[a]->NewIterator());
    for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
    {
      vtkIdType npts;
      const vtkIdType* pts;
      iter->GetCurrentCell(npts, pts);
      ids.resize(npts);
      for (vtkIdType k = 0; k < npts; ++k)
      {
        ids[k] = renumber[pts[k]];
      }
      renumbered[a]->InsertNextCell(npts, ids.data());
    }
  }
  compact->SetVerts(renumbered[0]);
  compact->SetLines(renumbered[1]);
  compact->SetPolys(renumbered[2]);
  compact->SetStrips(renumbered[3]);
  compact->GetCellData()->ShallowCopy(surface->GetCellData());
  return compact;
}

/**
 * surface without its vertex and line cells when it has polygons or strips: curves and
 * corners are not surfaces. A surface with neither polygons nor strips (points or lines only)
 * is returned as it is.
 */
vtkSmartPointer<vtkPolyData> SurfaceCellsOnly(vtkPolyData* surface)
{
  const vtkIdType before = surface->GetNumberOfVerts() + surface->GetNumberOfLines();
  if (before == 0 || surface->GetNumberOfPolys() + surface->GetNumberOfStrips() == 0)
  {
    return surface;
  }
  vtkNew<vtkIdList> ids;
  ids->SetNumberOfIds(surface->GetNumberOfCells() - before);
  std::iota(ids->begin(), ids->end(), before);
  return WithoutUnusedPoints(
    NewSurface(surface, surface->GetPolys(), surface->GetStrips(), surface->GetCellData(), ids));
}

/**
 * The polygons of merged (and the matching ones of triangles, see MatchMerged()) without the
 * copies of faces that appear twice after merging; false when there are none. links, when
 * given, are merged's links, which find copies of triangles without a hash of all faces.
 */
bool RemoveDuplicates(vtkSmartPointer<vtkPolyData>& triangles,
  vtkSmartPointer<vtkPolyData>& merged,
  const vtkToonSurfaceKernels::PointPolygons* links)
{
  std::vector<unsigned char> duplicate;
  vtkIdType found = links
    ? vtkToonSurfaceKernels::MarkDuplicateTriangles(merged->GetPolys(), *links, duplicate)
    : -1;
  if (found < 0)
  {
    found = vtkToonRemoveDuplicateFaces::MarkDuplicates(
      merged->GetPolys(), merged->GetNumberOfPoints(), duplicate);
  }
  if (found == 0)
  {
    return false;
  }
  std::vector<vtkIdType> match;
  if (!MatchMerged(triangles, merged, match))
  {
    return false;
  }
  std::vector<unsigned char> keep(match.size());
  for (size_t i = 0; i < match.size(); ++i)
  {
    keep[i] = match[i] < 0 || !duplicate[match[i]];
  }
  for (auto& flag : duplicate)
  {
    flag = !flag;
  }
  // Both hold polygons only here (SurfaceCellsOnly() and triangulation ran), so a polygon's
  // index is its cell-data index.
  vtkNew<vtkIdList> triangleIds;
  vtkSmartPointer<vtkCellArray> keptTriangles =
    KeepCells(triangles->GetPolys(), keep, 0, triangleIds);
  vtkNew<vtkIdList> mergedIds;
  vtkSmartPointer<vtkCellArray> keptMerged = KeepCells(merged->GetPolys(), duplicate, 0, mergedIds);
  triangles = NewSurface(triangles, keptTriangles, nullptr, triangles->GetCellData(), triangleIds);
  merged = NewSurface(merged, keptMerged, nullptr, merged->GetCellData(), mergedIds);
  return true;
}

// Names of the id arrays that the mixed-dimension path asks vtkDataSetSurfaceFilter for;
// removed before anything leaves the filter.
constexpr const char* CellIdsName = "vtkToonSurfaceFilterCellIds";
constexpr const char* PointIdsName = "vtkToonSurfaceFilterPointIds";

/// What a 2D cell of a mixed-dimension grid is.
enum SurfaceCellClass : unsigned char
{
  NotSurfaceCell = 0, // not a 2D cell
  FreeSurface,        // a face of no 3D cell: a shell, a baffle
  OnBoundaryFace,     // the copy of a boundary face of one 3D cell: merged into that face
  InteriorFace        // a face shared by two or more 3D cells (or a nonlinear boundary copy)
};

/**
 * The surface of a grid that holds 3D cells and 2D cells together, or nullptr when it does not
 * (then vtkDataSetSurfaceFilter alone is right). See the class documentation for the rules.
 */
vtkSmartPointer<vtkPolyData> MixedDimensionSurface(vtkUnstructuredGrid* grid)
{
  // The dimension of each cell type present, from one prototype cell per type. The types
  // array is read directly: one byte per cell, and the same call in VTK 9.1 and 9.2.
  vtkUnsignedCharArray* cellTypes = grid->GetCellTypesArray();
  if (!cellTypes)
  {
    return nullptr;
  }
  // Indexed by any byte, so that an unknown type reads as dimension -1 (left to
  // vtkDataSetSurfaceFilter).
  constexpr int TypeCount = 256;
  std::array<bool, TypeCount> present{};
  const unsigned char* typeOf = cellTypes->GetPointer(0);
  for (vtkIdType c = 0; c < cellTypes->GetNumberOfValues(); ++c)
  {
    present[typeOf[c]] = true;
  }
  std::array<signed char, TypeCount> dimension;
  dimension.fill(-1);
  std::array<vtkSmartPointer<vtkCell>, TypeCount> prototype;
  bool has3D = false;
  bool has2D = false;
  for (int type = 0; type < VTK_NUMBER_OF_CELL_TYPES; ++type)
  {
    if (!present[type] || type == VTK_EMPTY_CELL)
    {
      continue;
    }
    prototype[type] = vtkSmartPointer<vtkCell>::Take(vtkGenericCell::InstantiateCell(type));
    if (!prototype[type])
    {
      continue;
    }
    dimension[type] = static_cast<signed char>(prototype[type]->GetCellDimension());
    has3D |= dimension[type] == 3;
    has2D |= dimension[type] == 2;
  }
  if (!has3D || !has2D)
  {
    return nullptr;
  }

  // Every face of every 3D cell. Linear cells (not polyhedra) use their type's face table;
  // the others build their faces.
  const vtkIdType cellCount = grid->GetNumberOfCells();
  vtkToonFaceHash faces;
  vtkNew<vtkGenericCell> generic;
  std::vector<vtkIdType> ids;
  for (vtkIdType c = 0; c < cellCount; ++c)
  {
    const unsigned char type = static_cast<unsigned char>(grid->GetCellType(c));
    if (dimension[type] != 3)
    {
      continue;
    }
    auto cell3D = vtkCell3D::SafeDownCast(prototype[type]);
    if (cell3D && vtkCellTypes::IsLinear(type) && type != VTK_POLYHEDRON &&
      type != VTK_CONVEX_POINT_SET)
    {
      vtkIdType npts;
      const vtkIdType* pts;
      grid->GetCellPoints(c, npts, pts);
      for (int f = 0; f < cell3D->GetNumberOfFaces(); ++f)
      {
        const vtkIdType* local;
        const vtkIdType n = cell3D->GetFacePoints(f, local);
        ids.resize(n);
        for (vtkIdType k = 0; k < n; ++k)
        {
          ids[k] = pts[local[k]];
        }
        faces.Add(n, ids.data());
      }
    }
    else
    {
      grid->GetCell(c, generic);
      for (int f = 0; f < generic->GetNumberOfFaces(); ++f)
      {
        vtkIdList* facePoints = generic->GetFace(f)->GetPointIds();
        faces.Add(facePoints->GetNumberOfIds(), facePoints->GetPointer(0));
      }
    }
  }
  faces.Build(grid->GetNumberOfPoints());
  // uses[f] for the first of each set of equal faces: how many 3D cells have it (capped).
  std::vector<unsigned char> uses(faces.GetNumberOfFaces(), 0);
  for (vtkIdType f = 0; f < faces.GetNumberOfFaces(); ++f)
  {
    unsigned char& count = uses[faces.FirstEqual(f)];
    count = count < 2 ? count + 1 : 2;
  }

  // Each 2D cell against the 3D faces; cover[f] is the first linear 2D cell lying on boundary
  // face f, whose cell data that face takes.
  std::vector<unsigned char> kind(cellCount, NotSurfaceCell);
  std::vector<vtkIdType> cover(faces.GetNumberOfFaces(), -1);
  for (vtkIdType c = 0; c < cellCount; ++c)
  {
    const unsigned char type = static_cast<unsigned char>(grid->GetCellType(c));
    if (dimension[type] != 2)
    {
      continue;
    }
    vtkIdType npts;
    const vtkIdType* pts;
    grid->GetCellPoints(c, npts, pts);
    const vtkIdType f = faces.Find(npts, pts, ids);
    if (f < 0)
    {
      kind[c] = FreeSurface;
    }
    else if (uses[f] == 1 && vtkCellTypes::IsLinear(type))
    {
      kind[c] = OnBoundaryFace;
      cover[f] = cover[f] < 0 ? c : cover[f];
    }
    else
    {
      // Interior, or a nonlinear copy of a boundary face: vtkDataSetSurfaceFilter tessellates
      // nonlinear faces, so the 3D cell's tessellated face stays and the copy goes.
      kind[c] = InteriorFace;
    }
  }

  // The grid that vtkDataSetSurfaceFilter sees: the 3D cells and the free 2D cells, in their
  // order, on all the grid's points. Without the copies it gives the surface, point numbering
  // and cell order included, that the grid without them gives.
  vtkNew<vtkIdList> kept;
  kept->Allocate(cellCount);
  for (vtkIdType c = 0; c < cellCount; ++c)
  {
    const unsigned char type = static_cast<unsigned char>(grid->GetCellType(c));
    if (dimension[type] == 3 || kind[c] == FreeSurface)
    {
      kept->InsertNextId(c);
    }
  }
  vtkNew<vtkUnstructuredGrid> subset;
  subset->SetPoints(grid->GetPoints());
  subset->GetPointData()->ShallowCopy(grid->GetPointData());
  subset->AllocateEstimate(kept->GetNumberOfIds(), 4);
  vtkNew<vtkIdList> cellPoints;
  for (vtkIdType k = 0; k < kept->GetNumberOfIds(); ++k)
  {
    const vtkIdType c = kept->GetId(k);
    const int type = grid->GetCellType(c);
    if (type == VTK_POLYHEDRON)
    {
      grid->GetFaceStream(c, cellPoints);
      subset->InsertNextCell(type, cellPoints);
    }
    else
    {
      grid->GetCellPoints(c, cellPoints);
      subset->InsertNextCell(type, cellPoints);
    }
  }
  vtkNew<vtkIdList> to;
  to->SetNumberOfIds(kept->GetNumberOfIds());
  std::iota(to->begin(), to->end(), 0);
  subset->GetCellData()->CopyAllocate(grid->GetCellData(), kept->GetNumberOfIds());
  subset->GetCellData()->CopyData(grid->GetCellData(), kept, to);

  const bool anyCovered =
    std::any_of(cover.begin(), cover.end(), [](vtkIdType c) { return c >= 0; });
  vtkNew<vtkDataSetSurfaceFilter> extract;
  extract->SetInputData(subset);
  extract->SetPassThroughCellIds(anyCovered);
  extract->SetPassThroughPointIds(anyCovered);
  extract->SetOriginalCellIdsName(CellIdsName);
  extract->SetOriginalPointIdsName(PointIdsName);
  extract->Update();
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->ShallowCopy(extract->GetOutput());
  if (!anyCovered)
  {
    return surface;
  }

  // The boundary faces that 2D cells lie on take those cells' data.
  auto cellIds = vtkIdTypeArray::SafeDownCast(surface->GetCellData()->GetArray(CellIdsName));
  auto pointIds = vtkIdTypeArray::SafeDownCast(surface->GetPointData()->GetArray(PointIdsName));
  if (cellIds && pointIds)
  {
    vtkCellArray* polys = surface->GetPolys();
    const vtkIdType before = surface->GetNumberOfVerts() + surface->GetNumberOfLines();
    std::vector<vtkIdType> source(polys->GetNumberOfCells(), -1);
    vtkSMPTools::For(0,
      polys->GetNumberOfCells(),
      [&](vtkIdType begin, vtkIdType end)
      {
        vtkNew<vtkIdList> scratch;
        std::vector<vtkIdType> original;
        std::vector<vtkIdType> sorted;
        for (vtkIdType i = begin; i < end; ++i)
        {
          const vtkIdType c = kept->GetId(cellIds->GetValue(before + i));
          if (dimension[static_cast<unsigned char>(grid->GetCellType(c))] != 3)
          {
            continue;
          }
          polys->GetCellAtId(i, scratch);
          original.resize(scratch->GetNumberOfIds());
          for (vtkIdType k = 0; k < scratch->GetNumberOfIds(); ++k)
          {
            original[k] = pointIds->GetValue(scratch->GetId(k));
          }
          const vtkIdType f =
            faces.Find(static_cast<vtkIdType>(original.size()), original.data(), sorted);
          source[i] = f >= 0 ? cover[f] : -1;
        }
      });
    vtkCellData* outCells = surface->GetCellData();
    vtkCellData* inCells = grid->GetCellData();
    for (int a = 0; a < outCells->GetNumberOfArrays(); ++a)
    {
      vtkAbstractArray* out = outCells->GetAbstractArray(a);
      vtkAbstractArray* in = out->GetName() ? inCells->GetAbstractArray(out->GetName()) : nullptr;
      if (!in || in->GetNumberOfComponents() != out->GetNumberOfComponents())
      {
        continue;
      }
      // A deep copy first: the output's arrays may be shared with the input's.
      vtkSmartPointer<vtkAbstractArray> copy =
        vtkSmartPointer<vtkAbstractArray>::Take(out->NewInstance());
      copy->DeepCopy(out);
      for (vtkIdType i = 0; i < static_cast<vtkIdType>(source.size()); ++i)
      {
        if (source[i] >= 0)
        {
          copy->SetTuple(before + i, source[i], in);
        }
      }
      outCells->AddArray(copy);
    }
  }
  surface->GetCellData()->RemoveArray(CellIdsName);
  surface->GetPointData()->RemoveArray(PointIdsName);
  return surface;
}

/**
 * What vtkPolyDataNormals (SplittingOff, ConsistencyOn, point normals only) gives merged, into
 * topology: the same turned polygons and averaged normals, from vtkToonSurfaceKernels, with
 * merged's links.
 */
void OrientAndAverage(vtkPolyData* merged,
  vtkPolyData* topology,
  const vtkToonSurfaceKernels::PointPolygons& links,
  std::vector<float>& polygonNormals)
{
  vtkSmartPointer<vtkCellArray> polys =
    vtkToonSurfaceKernels::OrientConsistently(merged->GetPolys(), links);
  polygonNormals = vtkToonSurfaceKernels::PolygonNormals(merged->GetPoints(), polys);
  vtkSmartPointer<vtkFloatArray> normals =
    vtkToonSurfaceKernels::AveragedNormals(merged->GetPoints(), polys, links, &polygonNormals);
  topology->Initialize();
  topology->SetPoints(merged->GetPoints());
  topology->GetPointData()->CopyNormalsOff();
  topology->GetPointData()->PassData(merged->GetPointData());
  topology->GetPointData()->SetNormals(normals);
  topology->GetCellData()->PassData(merged->GetCellData());
  topology->SetVerts(merged->GetVerts());
  topology->SetLines(merged->GetLines());
  topology->SetPolys(polys);
}
}

//------------------------------------------------------------------------------
vtkToonSurfaceFilter::vtkToonSurfaceFilter()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
vtkToonSurfaceFilter::~vtkToonSurfaceFilter() = default;

//------------------------------------------------------------------------------
vtkPolyData* vtkToonSurfaceFilter::GetShadingSurface()
{
  return this->GetOutput(ShadingSurfacePort);
}

//------------------------------------------------------------------------------
vtkPolyData* vtkToonSurfaceFilter::GetTopologySurface()
{
  return this->GetOutput(TopologySurfacePort);
}

//------------------------------------------------------------------------------
int vtkToonSurfaceFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port != 0)
  {
    return 0;
  }
  // Any data object is let in; RequestData refuses the ones that are not data sets with an
  // error that names their type.
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  return 1;
}

//------------------------------------------------------------------------------
int vtkToonSurfaceFilter::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkPolyData* shading = vtkPolyData::GetData(outputVector, ShadingSurfacePort);
  vtkPolyData* topology = vtkPolyData::GetData(outputVector, TopologySurfacePort);
  if (!shading || !topology)
  {
    vtkErrorMacro("The outputs are missing or are not vtkPolyData.");
    return 0;
  }
  shading->Initialize();
  topology->Initialize();
  if (!input)
  {
    vtkErrorMacro("No input data object.");
    return 0;
  }

  if (auto dataSet = vtkDataSet::SafeDownCast(input))
  {
    this->ProcessLeaf(dataSet, shading, topology);
    vtkToonTopologySurfaceFilter::AddEdgeTable(topology);
    return 1;
  }

  auto composite = vtkCompositeDataSet::SafeDownCast(input);
  if (!composite)
  {
    vtkErrorMacro("Cannot make a surface from a "
      << input->GetClassName()
      << ": the input must be a vtkDataSet or a vtkCompositeDataSet of data sets.");
    return 0;
  }

  std::vector<vtkSmartPointer<vtkPolyData>> shadingPieces;
  std::vector<vtkSmartPointer<vtkPolyData>> topologyPieces;
  vtkSmartPointer<vtkCompositeDataIterator> iter =
    vtkSmartPointer<vtkCompositeDataIterator>::Take(composite->NewIterator());
  // Empty leaves are visited too, so that BlockId is the leaf's position in the tree.
  iter->SkipEmptyNodesOff();
  int blockId = 0;
  for (iter->InitTraversal(); !iter->IsDoneWithTraversal(); iter->GoToNextItem(), ++blockId)
  {
    if (this->GetAbortExecute())
    {
      break;
    }
    vtkDataObject* leaf = iter->GetCurrentDataObject();
    if (!leaf)
    {
      continue;
    }
    auto leafDataSet = vtkDataSet::SafeDownCast(leaf);
    if (!leafDataSet)
    {
      vtkWarningMacro(
        "Skipping block " << blockId << ": a " << leaf->GetClassName() << " is not a vtkDataSet.");
      continue;
    }
    vtkNew<vtkPolyData> leafShading;
    vtkNew<vtkPolyData> leafTopology;
    this->ProcessLeaf(leafDataSet, leafShading, leafTopology);
    if (leafShading->GetNumberOfPoints() == 0)
    {
      continue;
    }
    AddBlockId(leafShading, blockId);
    AddBlockId(leafTopology, blockId);
    shadingPieces.emplace_back(leafShading.Get());
    topologyPieces.emplace_back(leafTopology.Get());
  }

  AppendInto(shadingPieces, shading);
  AppendInto(topologyPieces, topology);
  // The topology surface's last stage is the topology filter's: its edge table.
  vtkToonTopologySurfaceFilter::AddEdgeTable(topology);
  return 1;
}

//------------------------------------------------------------------------------
void vtkToonSurfaceFilter::ProcessLeaf(vtkDataSet* input,
  vtkPolyData* shading,
  vtkPolyData* topology)
{
  shading->Initialize();
  topology->Initialize();
  if (input->GetNumberOfPoints() == 0)
  {
    return;
  }

  // An image's surfaces follow from its grid (vtkToonImageSurface): the same points,
  // triangles and normals as the stages below give it, without searching for any of them.
  if (this->UseFastPaths && !this->AutoOrientNormals &&
    vtkToonImageSurface::Extract(
      vtkImageData::SafeDownCast(input), this->ComputeNormals, shading, topology))
  {
    ++this->DirectImageSurfaces;
    return;
  }

  // The outer surface; poly data already is one.
  vtkSmartPointer<vtkDataSet> copy = ShallowCopyOf(input);
  vtkSmartPointer<vtkPolyData> surface = vtkPolyData::SafeDownCast(copy);
  if (!surface)
  {
    // A grid of volume cells with 2D cells on their faces (a mesher's export) needs the
    // 2D cells compared with the faces; a grid of one dimension goes straight through.
    if (auto grid = vtkUnstructuredGrid::SafeDownCast(copy))
    {
      surface = MixedDimensionSurface(grid);
    }
  }
  if (!surface)
  {
    vtkNew<vtkDataSetSurfaceFilter> extract;
    extract->SetInputData(copy);
    extract->Update();
    surface = extract->GetOutput();
  }
  surface = SurfaceCellsOnly(surface);

  // Polygons and strips to triangles; vertices and lines are kept. Input that already is only
  // triangles, single vertices and two-point lines is what vtkTriangleFilter would give back.
  vtkSmartPointer<vtkPolyData> triangles = surface;
  if (!IsTriangulated(surface))
  {
    triangles = this->UseFastPaths ? vtkToonSurfaceKernels::Triangulate(surface) : nullptr;
  }
  if (!triangles)
  {
    vtkNew<vtkTriangleFilter> triangulate;
    triangulate->SetInputData(surface);
    triangulate->PassVertsOn();
    triangulate->PassLinesOn();
    triangulate->Update();
    triangles = triangulate->GetOutput();
  }
  const bool hasTriangles = triangles->GetNumberOfPolys() > 0;

  // Exact merging: only points with identical coordinates become one. Degenerate cells that
  // the merge might make are dropped rather than turned into lower-dimensional cells, so the
  // topology surface has no stray lines. A surface with nothing to merge is its own merge.
  const bool cleanAlready =
    this->UseFastPaths && hasTriangles && vtkToonSurfaceKernels::IsCleanAlready(triangles);
  vtkSmartPointer<vtkPolyData> merged = triangles;
  if (!cleanAlready)
  {
    vtkNew<vtkStaticCleanPolyData> merge;
    merge->SetInputData(triangles);
    merge->ToleranceIsAbsoluteOn();
    merge->SetAbsoluteTolerance(0.0);
    merge->ConvertLinesToPointsOff();
    merge->ConvertPolysToLinesOff();
    merge->ConvertStripsToPolysOff();
    merge->Update();
    merged = merge->GetOutput();
  }

  if (!hasTriangles)
  {
    shading->ShallowCopy(triangles);
    topology->ShallowCopy(merged);
    return;
  }

  // Coincident copies of one face (two boundary-condition sets on one triangle, a surface
  // exported twice) become one, in both outputs, before anything counts faces per edge.
  // Merged's links serve the duplicate search, the winding, and the normals (turning polygons
  // does not change them).
  vtkToonSurfaceKernels::PointPolygons links;
  std::vector<float> polygonNormals; // of the topology's polygons, when the fast path has them
  const bool haveLinks = this->UseFastPaths && !this->AutoOrientNormals;
  const auto buildLinks = [&]()
  {
    links.Build(
      vtkToonSurfaceKernels::With64BitStorage(merged->GetPolys()), merged->GetNumberOfPoints());
  };
  if (haveLinks)
  {
    buildLinks();
  }
  if (RemoveDuplicates(triangles, merged, haveLinks ? &links : nullptr) && haveLinks)
  {
    buildLinks();
  }

  // The winding is made consistent once, on the merged surface, where it can pass from a
  // triangle to its neighbours even when the input gives each triangle points of its own.
  if (haveLinks)
  {
    OrientAndAverage(merged, topology, links, polygonNormals);
  }
  else
  {
    vtkNew<vtkPolyDataNormals> averaged;
    averaged->SetInputData(merged);
    averaged->SplittingOff();
    averaged->ConsistencyOn();
    averaged->SetAutoOrientNormals(this->AutoOrientNormals);
    averaged->ComputePointNormalsOn();
    averaged->ComputeCellNormalsOff();
    averaged->Update();
    topology->ShallowCopy(averaged->GetOutput());
  }

  // The shading triangles take the topology surface's winding, so both outputs agree on
  // which side of each triangle is out, and the shading normals follow that winding. When
  // nothing merged, the topology's triangles are the shading triangles, turned.
  vtkSmartPointer<vtkPolyData> oriented;
  if (cleanAlready)
  {
    oriented = vtkSmartPointer<vtkPolyData>::New();
    oriented->ShallowCopy(triangles);
    oriented->SetPolys(topology->GetPolys());
  }
  else
  {
    oriented = WoundLike(triangles, topology);
  }
  vtkSmartPointer<vtkPolyData> split;
  if (this->ComputeNormals && this->UseFastPaths)
  {
    // When nothing merged, the shading triangles are the topology's, and so are their links
    // and polygon normals.
    split = vtkToonSurfaceKernels::SplitNormals(oriented,
      this->Splitting,
      this->FeatureAngle,
      this->AngleWeightedNormals,
      cleanAlready && haveLinks ? &links : nullptr,
      cleanAlready && haveLinks ? &polygonNormals : nullptr);
  }
  if (split)
  {
    shading->ShallowCopy(split);
  }
  else if (this->ComputeNormals)
  {
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(oriented);
    normals->SetFeatureAngle(this->FeatureAngle);
    normals->SetSplitting(this->Splitting);
    normals->ConsistencyOff();
    normals->AutoOrientNormalsOff();
    normals->ComputePointNormalsOn();
    normals->ComputeCellNormalsOff();
    normals->Update();
    shading->ShallowCopy(normals->GetOutput());
    if (this->AngleWeightedNormals)
    {
      vtkToonSurfaceKernels::WeightNormalsByAngle(shading);
    }
  }
  else
  {
    shading->ShallowCopy(oriented);
  }
}

//------------------------------------------------------------------------------
void vtkToonSurfaceFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "Splitting: " << (this->Splitting ? "On" : "Off") << "\n";
  os << indent << "ComputeNormals: " << (this->ComputeNormals ? "On" : "Off") << "\n";
  os << indent << "AutoOrientNormals: " << (this->AutoOrientNormals ? "On" : "Off") << "\n";
  os << indent << "AngleWeightedNormals: " << (this->AngleWeightedNormals ? "On" : "Off") << "\n";
}
