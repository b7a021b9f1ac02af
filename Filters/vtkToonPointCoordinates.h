// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonPointCoordinates
 * @brief   A surface's point coordinates read in place, for the loops over millions of points
 *          and polygons, and vtkPolygon::ComputeNormal's normals computed from them.
 *
 * Private to ToonVTK (not installed; the Rendering module's .cxx files read it too, as they
 * read vtkToonLargeBuffer.h). Set() keeps the points' float or double values where they are
 * (the array is held, so the values outlive the caller's data set) and copies points of other
 * value types to doubles once. Get() gives one point as doubles; Dispatch() hands a loop the
 * float or double values themselves, so that a hot loop is compiled for each and branches
 * once, not per point.
 *
 * PolygonNormal() is vtkPolygon::ComputeNormal(): for a triangle vtkTriangle::ComputeNormal
 * on its corners read straight from the values (the same doubles, so the same bits, without
 * vtkPoints' virtual reads), for other polygons vtkPolygon's own loop.
 */
#ifndef vtkToonPointCoordinates_h
#define vtkToonPointCoordinates_h

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkPoints.h"
#include "vtkPolygon.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkToonLargeBuffer.h"
#include "vtkTriangle.h"

#include <vector>

class vtkToonPointCoordinates
{
public:
  vtkToonPointCoordinates() = default;
  explicit vtkToonPointCoordinates(vtkPoints* points) { this->Set(points); }

  /// Reads points from now on (see the class description).
  void Set(vtkPoints* points)
  {
    this->Float = nullptr;
    this->Double = nullptr;
    this->Copy.reset();
    vtkDataArray* data = points->GetData();
    this->Data = data;
    if (auto* f = vtkFloatArray::SafeDownCast(data))
    {
      this->Float = f->GetPointer(0);
    }
    else if (auto* d = vtkDoubleArray::SafeDownCast(data))
    {
      this->Double = d->GetPointer(0);
    }
    else
    {
      const vtkIdType count = points->GetNumberOfPoints();
      this->Copy = vtkToonLargeBuffer::Make<double>(3 * count);
      double* copy = this->Copy.get();
      const auto read = [points, copy](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType p = begin; p < end; ++p)
        {
          points->GetPoint(p, copy + 3 * p);
        }
      };
      // Below this many points, handing the copy to vtkSMPTools's threads costs more than it.
      if (count < 16384)
      {
        read(0, count);
      }
      else
      {
        vtkSMPTools::For(0, count, read);
      }
      this->Double = copy;
    }
  }

  /// Point p as doubles.
  void Get(vtkIdType p, double x[3]) const
  {
    if (this->Float)
    {
      const float* f = this->Float + 3 * p;
      x[0] = f[0];
      x[1] = f[1];
      x[2] = f[2];
    }
    else
    {
      const double* d = this->Double + 3 * p;
      x[0] = d[0];
      x[1] = d[1];
      x[2] = d[2];
    }
  }

  /// Calls work(values), values the float or double coordinates, three per point.
  template <typename Work>
  void Dispatch(Work&& work) const
  {
    if (this->Float)
    {
      work(this->Float);
    }
    else
    {
      work(this->Double);
    }
  }

  /**
   * vtkPolygon::ComputeNormal(points, n, ids, normal) with x the values of points (from
   * Dispatch()); scratch holds the ids of a polygon that is not a triangle when Id is not
   * vtkIdType.
   */
  template <typename P, typename Id>
  static void PolygonNormal(const P* x,
    vtkPoints* points,
    vtkIdType n,
    const Id* ids,
    std::vector<vtkIdType>& scratch,
    double normal[3])
  {
    if (n == 3)
    {
      double v[3][3];
      for (int c = 0; c < 3; ++c)
      {
        const P* corner = x + 3 * static_cast<vtkIdType>(ids[c]);
        v[c][0] = corner[0];
        v[c][1] = corner[1];
        v[c][2] = corner[2];
      }
      vtkTriangle::ComputeNormal(v[0], v[1], v[2], normal);
      return;
    }
    scratch.assign(ids, ids + n);
    vtkPolygon::ComputeNormal(points, static_cast<int>(n), scratch.data(), normal);
  }

private:
  vtkSmartPointer<vtkDataArray> Data; // the array that Float or Double point into
  const float* Float = nullptr;
  const double* Double = nullptr;
  vtkToonLargeBuffer::Pointer<double> Copy;
};

#endif
