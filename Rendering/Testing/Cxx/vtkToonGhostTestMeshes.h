// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Meshes with ghost cells for the edge-set tests (header only, not installed), and the edges
 * that vtkToonEdgeExtractor's ghost-cell rule takes away, computed here on their own (a
 * std::map over every polygon side, nothing shared with the library):
 *
 * - WithGhosts(): a copy of a surface keeping the polygons whose centre `keep` accepts, each
 *   flagged vtkDataSetAttributes::DUPLICATECELL in a vtkGhostType cell array where `ghost`
 *   accepts it: a piece of distributed data with a layer of its neighbour's cells.
 * - GhostOnlyEdges(): the edges (smaller point id first) whose polygons are all ghosts.
 * - CountGhosts(): how many polygons a surface flags as ghosts.
 */
#ifndef vtkToonGhostTestMeshes_h
#define vtkToonGhostTestMeshes_h

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <set>
#include <utility>

namespace toontest
{
using Centre = std::array<double, 3>;

inline vtkSmartPointer<vtkPolyData> WithGhosts(vtkPolyData* surface,
  const std::function<bool(const Centre&)>& keep,
  const std::function<bool(const Centre&)>& ghost)
{
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkUnsignedCharArray> ghosts;
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  auto cells = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* pts;
    cells->GetCurrentCell(npts, pts);
    Centre centre = { 0.0, 0.0, 0.0 };
    for (vtkIdType i = 0; i < npts; ++i)
    {
      double p[3];
      surface->GetPoint(pts[i], p);
      for (int c = 0; c < 3; ++c)
      {
        centre[c] += p[c] / static_cast<double>(npts);
      }
    }
    if (keep(centre))
    {
      polys->InsertNextCell(npts, pts);
      ghosts->InsertNextValue(ghost(centre) ? vtkDataSetAttributes::DUPLICATECELL : 0);
    }
  }
  auto piece = vtkSmartPointer<vtkPolyData>::New();
  piece->SetPoints(surface->GetPoints());
  piece->SetPolys(polys);
  piece->GetCellData()->AddArray(ghosts);
  return piece;
}

inline std::set<std::pair<vtkIdType, vtkIdType>> GhostOnlyEdges(vtkPolyData* surface)
{
  std::map<std::pair<vtkIdType, vtkIdType>, bool> anyReal;
  vtkUnsignedCharArray* ghosts = surface->GetCellGhostArray();
  const vtkIdType first = surface->GetNumberOfVerts() + surface->GetNumberOfLines();
  auto cells = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
  vtkIdType polygon = 0;
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell(), ++polygon)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    cells->GetCurrentCell(npts, pts);
    const bool real =
      !ghosts || !(ghosts->GetValue(first + polygon) & vtkDataSetAttributes::DUPLICATECELL);
    for (vtkIdType i = 0; i < npts; ++i)
    {
      const vtkIdType a = pts[i];
      const vtkIdType b = pts[(i + 1) % npts];
      if (a != b)
      {
        bool& seen = anyReal[std::make_pair(std::min(a, b), std::max(a, b))];
        seen = seen || real;
      }
    }
  }
  std::set<std::pair<vtkIdType, vtkIdType>> result;
  for (const auto& edge : anyReal)
  {
    if (!edge.second)
    {
      result.insert(edge.first);
    }
  }
  return result;
}

inline vtkIdType CountGhosts(vtkPolyData* surface)
{
  vtkUnsignedCharArray* ghosts = surface->GetCellGhostArray();
  vtkIdType count = 0;
  for (vtkIdType i = 0; ghosts && i < ghosts->GetNumberOfValues(); ++i)
  {
    count += (ghosts->GetValue(i) & vtkDataSetAttributes::DUPLICATECELL) ? 1 : 0;
  }
  return count;
}
}

#endif
