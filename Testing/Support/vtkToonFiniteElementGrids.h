// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Finite-element style grids for the tests (header only, not installed): what a mesher's VTK
 * export holds, built in code so that every count is known.
 *
 * - MakeBlock(): a block of nx x ny x nz unit cubes cut into volume cells: tetrahedra (6 per
 *   cube, conforming), hexahedra, wedges (2 per cube), or columns of hexahedra and wedges side
 *   by side. Cell array "Material": 1 for cubes with i < nx / 2, 2 for the others.
 * - AddFaceCells(): 2D cells on the block's boundary faces and, if asked, on the interface
 *   between the two materials, each with its points turned and reversed (any order or winding
 *   is the same face). Cell array "BoundaryId": 1 + the face's axis on the boundary, 10 on the
 *   interface, 0 on the volume cells.
 * - AddCurvesAndCorners(): line cells along the block's four edges parallel to x, and vertex
 *   cells at its eight corners.
 * - AddShell(): a plate of quads, a surface-only part, beside the block (points of its own).
 * - MakeCylinderShell(): a thick half cylinder shell of few wedges (coarse on purpose), the
 *   piece on which band boundaries run along triangle diagonals.
 */
#ifndef vtkToonFiniteElementGrids_h
#define vtkToonFiniteElementGrids_h

#include "vtkCell.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

namespace toonfem
{
enum class Cells
{
  Tetrahedra,
  Hexahedra,
  Wedges,
  HexahedraAndWedges
};

struct Block
{
  int Nx = 4, Ny = 3, Nz = 3;
  double Origin[3] = { 0.0, 0.0, 0.0 };
  vtkIdType Point(int i, int j, int k) const
  {
    return i + (this->Nx + 1) * (j + (this->Ny + 1) * static_cast<vtkIdType>(k));
  }
};

namespace detail
{
inline double SignedVolume(vtkPoints* points, const vtkIdType ids[4])
{
  double p[4][3];
  for (int i = 0; i < 4; ++i)
  {
    points->GetPoint(ids[i], p[i]);
  }
  double a[3], b[3], c[3], n[3];
  for (int k = 0; k < 3; ++k)
  {
    a[k] = p[1][k] - p[0][k];
    b[k] = p[2][k] - p[0][k];
    c[k] = p[3][k] - p[0][k];
  }
  vtkMath::Cross(a, b, n);
  return vtkMath::Dot(n, c);
}

inline void AppendInt(vtkUnstructuredGrid* grid, const char* name, int value)
{
  auto array = vtkIntArray::SafeDownCast(grid->GetCellData()->GetArray(name));
  if (!array)
  {
    vtkNew<vtkIntArray> created;
    created->SetName(name);
    created->SetNumberOfTuples(grid->GetNumberOfCells() - 1);
    created->FillValue(0);
    grid->GetCellData()->AddArray(created);
    array = created;
  }
  array->InsertNextValue(value);
}

/// Inserts a cell and one value per cell array, so that the arrays stay as long as the cells.
inline void Insert(vtkUnstructuredGrid* grid,
  int type,
  const std::vector<vtkIdType>& ids,
  int material,
  int boundaryId)
{
  grid->InsertNextCell(type, static_cast<vtkIdType>(ids.size()), ids.data());
  AppendInt(grid, "Material", material);
  AppendInt(grid, "BoundaryId", boundaryId);
}
}

inline vtkSmartPointer<vtkUnstructuredGrid> MakeBlock(Cells cells, const Block& block = Block())
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  for (int k = 0; k <= block.Nz; ++k)
  {
    for (int j = 0; j <= block.Ny; ++j)
    {
      for (int i = 0; i <= block.Nx; ++i)
      {
        points->InsertNextPoint(block.Origin[0] + i, block.Origin[1] + j, block.Origin[2] + k);
      }
    }
  }
  grid->SetPoints(points);
  grid->AllocateEstimate(6 * block.Nx * block.Ny * block.Nz, 4);
  for (int k = 0; k < block.Nz; ++k)
  {
    for (int j = 0; j < block.Ny; ++j)
    {
      for (int i = 0; i < block.Nx; ++i)
      {
        const int material = i < block.Nx / 2 ? 1 : 2;
        vtkIdType c[8]; // corner b at (i + (b & 1), j + (b >> 1 & 1), k + (b >> 2 & 1))
        for (int b = 0; b < 8; ++b)
        {
          c[b] = block.Point(i + (b & 1), j + (b >> 1 & 1), k + (b >> 2 & 1));
        }
        const bool hex =
          cells == Cells::Hexahedra || (cells == Cells::HexahedraAndWedges && (i + j) % 2 == 0);
        if (cells == Cells::Tetrahedra)
        {
          // Kuhn's six tetrahedra along the diagonal from corner 0 to corner 7: the face
          // diagonals agree between neighbouring cubes, so the mesh is conforming.
          const int axes[6][3] = {
            { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 }, { 2, 1, 0 }
          };
          for (const auto& a : axes)
          {
            vtkIdType t[4] = { c[0], c[1 << a[0]], c[(1 << a[0]) | (1 << a[1])], c[7] };
            if (detail::SignedVolume(points, t) < 0.0)
            {
              std::swap(t[1], t[2]);
            }
            detail::Insert(grid, VTK_TETRA, { t[0], t[1], t[2], t[3] }, material, 0);
          }
        }
        else if (hex)
        {
          detail::Insert(
            grid, VTK_HEXAHEDRON, { c[0], c[1], c[3], c[2], c[4], c[5], c[7], c[6] }, material, 0);
        }
        else
        {
          // Two wedges, the square split along its (0, 3) diagonal; the base triangle is
          // wound so that its normal points away from the top one.
          detail::Insert(grid, VTK_WEDGE, { c[0], c[3], c[1], c[4], c[7], c[5] }, material, 0);
          detail::Insert(grid, VTK_WEDGE, { c[0], c[2], c[3], c[4], c[6], c[7] }, material, 0);
        }
      }
    }
  }
  return grid;
}

/**
 * Adds a 2D cell for every boundary face of the volume cells and, when interface is true, for
 * every face between cells of different Material. Returns how many were added.
 */
inline vtkIdType AddFaceCells(vtkUnstructuredGrid* grid, bool boundary, bool interface)
{
  auto material = vtkIntArray::SafeDownCast(grid->GetCellData()->GetArray("Material"));
  struct Use
  {
    std::vector<vtkIdType> Points;
    int Axis = 0;
    std::vector<int> Materials;
  };
  std::map<std::vector<vtkIdType>, Use> faces;
  vtkNew<vtkGenericCell> cell;
  const vtkIdType volumeCells = grid->GetNumberOfCells();
  for (vtkIdType c = 0; c < volumeCells; ++c)
  {
    grid->GetCell(c, cell);
    if (cell->GetCellDimension() != 3)
    {
      continue;
    }
    for (int f = 0; f < cell->GetNumberOfFaces(); ++f)
    {
      vtkCell* face = cell->GetFace(f);
      std::vector<vtkIdType> ids(face->GetPointIds()->GetPointer(0),
        face->GetPointIds()->GetPointer(0) + face->GetNumberOfPoints());
      std::vector<vtkIdType> key = ids;
      std::sort(key.begin(), key.end());
      Use& use = faces[key];
      if (use.Points.empty())
      {
        use.Points = ids;
        double bounds[6];
        face->GetBounds(bounds);
        use.Axis = bounds[0] == bounds[1] ? 0 : (bounds[2] == bounds[3] ? 1 : 2);
      }
      use.Materials.push_back(material->GetValue(c));
    }
  }
  vtkIdType added = 0;
  for (auto& entry : faces)
  {
    Use& use = entry.second;
    const bool onBoundary = use.Materials.size() == 1;
    const bool onInterface = use.Materials.size() == 2 && use.Materials[0] != use.Materials[1];
    if (!((boundary && onBoundary) || (interface && onInterface)))
    {
      continue;
    }
    // Another start point and the other winding: the same face all the same.
    std::vector<vtkIdType> ids = use.Points;
    std::rotate(ids.begin(), ids.begin() + 1, ids.end());
    std::reverse(ids.begin(), ids.end());
    detail::Insert(
      grid, ids.size() == 3 ? VTK_TRIANGLE : VTK_QUAD, ids, 0, onBoundary ? 1 + use.Axis : 10);
    ++added;
  }
  return added;
}

/// Lines along the four block edges parallel to x (one line cell per segment), and vertices
/// at the eight corners. Returns the number of cells added.
inline vtkIdType AddCurvesAndCorners(vtkUnstructuredGrid* grid, const Block& block = Block())
{
  vtkIdType added = 0;
  for (int j : { 0, block.Ny })
  {
    for (int k : { 0, block.Nz })
    {
      for (int i = 0; i < block.Nx; ++i)
      {
        detail::Insert(grid, VTK_LINE, { block.Point(i, j, k), block.Point(i + 1, j, k) }, 0, 20);
        ++added;
      }
      for (int i : { 0, block.Nx })
      {
        detail::Insert(grid, VTK_VERTEX, { block.Point(i, j, k) }, 0, 30);
        ++added;
      }
    }
  }
  return added;
}

/// A flat plate of n x n unit quads in the plane z = 1.5, from (x, y) = (x0, 0), with points
/// of its own. Returns the number of quads.
inline vtkIdType AddShell(vtkUnstructuredGrid* grid, double x0, int n)
{
  vtkPoints* points = grid->GetPoints();
  const vtkIdType first = points->GetNumberOfPoints();
  for (int k = 0; k <= n; ++k)
  {
    for (int j = 0; j <= n; ++j)
    {
      points->InsertNextPoint(x0 + j, k, 1.5);
    }
  }
  auto id = [&](int j, int k) { return first + j + (n + 1) * k; };
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      detail::Insert(
        grid, VTK_QUAD, { id(j, k), id(j + 1, k), id(j + 1, k + 1), id(j, k + 1) }, 3, 40);
    }
  }
  return static_cast<vtkIdType>(n) * n;
}

/**
 * A thick half cylinder shell around the z axis (radii 1 and 1.25, angle 0 to 180 degrees,
 * height 2) cut into `segments` x `layers` cells of two wedges each: the cross-section's
 * quads are split along diagonals that alternate from segment to segment, and swept along z.
 */
inline vtkSmartPointer<vtkUnstructuredGrid> MakeCylinderShell(int segments, int layers)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  const double radii[2] = { 1.0, 1.25 };
  const double height = 2.0;
  for (int k = 0; k <= layers; ++k)
  {
    for (int s = 0; s <= segments; ++s)
    {
      const double angle = vtkMath::Pi() * s / segments;
      for (double r : radii)
      {
        points->InsertNextPoint(
          r * std::cos(angle), r * std::sin(angle), -0.5 * height + height * k / layers);
      }
    }
  }
  grid->SetPoints(points);
  auto id = [&](int s, int r, int k) { return r + 2 * (s + (segments + 1) * k); };
  for (int k = 0; k < layers; ++k)
  {
    for (int s = 0; s < segments; ++s)
    {
      const vtkIdType q[4] = { id(s, 0, k), id(s + 1, 0, k), id(s + 1, 1, k), id(s, 1, k) };
      const int split = s % 2; // the same in every layer, so the layers conform
      const std::array<std::array<int, 3>, 2> triangles = split
        ? std::array<std::array<int, 3>, 2>{ { { 0, 1, 2 }, { 0, 2, 3 } } }
        : std::array<std::array<int, 3>, 2>{ { { 0, 1, 3 }, { 1, 2, 3 } } };
      for (const auto& t : triangles)
      {
        // q runs clockwise seen from +z, and so do its triangles: a wedge base whose normal
        // points away from the top triangle, as VTK wants it.
        const vtkIdType up = 2 * (segments + 1);
        detail::Insert(grid,
          VTK_WEDGE,
          { q[t[0]], q[t[1]], q[t[2]], q[t[0]] + up, q[t[1]] + up, q[t[2]] + up },
          1,
          0);
      }
    }
  }
  return grid;
}
}

#endif
