// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
//
// Why this exists: on a 200^3 image the general path took 4x what vtkDataSetSurfaceFilter +
// vtkPolyDataNormals take (Debian's VTK 9.1, 2 cores), most of it in exact merging
// (vtkStaticCleanPolyData sorts every point to find the box's edges) and in finding the winding
// and the split normals by walking edge neighbours, on twice the cells VTK sees (triangles,
// not quads). None of that has to be searched for on a grid: which boundary points coincide,
// which way each face turns and its normal follow from the indices.
#include "vtkToonImageSurface.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkSMPTools.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace vtkToonImageSurface
{
namespace
{
/**
 * A face of the box as vtkDataSetSurfaceFilter::ExecuteFaceQuads() walks it: the axis it is
 * normal to (A), at its minimum or maximum index; its points run along B, then C.
 */
struct Face
{
  int A;
  int B;
  int C;
  bool Maximum;
};
constexpr Face Faces[6] = { { 0, 1, 2, false },
  { 0, 2, 1, true },
  { 1, 2, 0, false },
  { 1, 0, 2, true },
  { 2, 0, 1, false },
  { 2, 1, 0, true } };

/**
 * Where each face's points, quads and first-seen points start. Faces come in pairs along x,
 * then y, then z, so a point of face f on an axis of an earlier pair lies on an earlier face:
 * the points face f adds to the merged surface are those at indices 1 .. n - 2 along earlier
 * axes, all indices along the others.
 */
struct Layout
{
  vtkIdType Dims[3];
  vtkIdType PointStart[7];
  vtkIdType QuadStart[7];
  vtkIdType MergedStart[7];

  explicit Layout(const int dims[3])
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Dims[k] = dims[k];
    }
    this->PointStart[0] = this->QuadStart[0] = this->MergedStart[0] = 0;
    for (int f = 0; f < 6; ++f)
    {
      const Face& face = Faces[f];
      const vtkIdType nb = this->Dims[face.B];
      const vtkIdType nc = this->Dims[face.C];
      this->PointStart[f + 1] = this->PointStart[f] + nb * nc;
      this->QuadStart[f + 1] = this->QuadStart[f] + (nb - 1) * (nc - 1);
      this->MergedStart[f + 1] =
        this->MergedStart[f] + this->NewAlong(f, face.B) * this->NewAlong(f, face.C);
    }
  }

  /// How many indices along axis the points that face f adds have.
  vtkIdType NewAlong(int f, int axis) const
  {
    return axis < Faces[f].A ? this->Dims[axis] - 2 : this->Dims[axis];
  }
  vtkIdType FirstNew(int f, int axis) const { return axis < Faces[f].A ? 1 : 0; }

  vtkIdType Extreme(int f) const { return Faces[f].Maximum ? this->Dims[Faces[f].A] - 1 : 0; }

  vtkIdType PointId(const vtkIdType index[3]) const
  {
    return index[0] + this->Dims[0] * (index[1] + this->Dims[1] * index[2]);
  }

  /// The grid index of point (b, c) of face f.
  void FaceIndex(int f, vtkIdType b, vtkIdType c, vtkIdType index[3]) const
  {
    index[Faces[f].A] = this->Extreme(f);
    index[Faces[f].B] = b;
    index[Faces[f].C] = c;
  }

  /// The merged surface's id of the boundary point at index: its place on the first face it
  /// lies on.
  vtkIdType MergedId(const vtkIdType index[3]) const
  {
    for (int f = 0; f < 6; ++f)
    {
      const Face& face = Faces[f];
      if (index[face.A] == this->Extreme(f))
      {
        return this->MergedStart[f] + (index[face.B] - this->FirstNew(f, face.B)) +
          (index[face.C] - this->FirstNew(f, face.C)) * this->NewAlong(f, face.B);
      }
    }
    return -1; // not on the boundary; not reached for the faces' points
  }

  /// The cell under quad (b, c) of face f.
  vtkIdType CellId(int f, vtkIdType b, vtkIdType c) const
  {
    vtkIdType index[3];
    index[Faces[f].A] = Faces[f].Maximum ? this->Dims[Faces[f].A] - 2 : 0;
    index[Faces[f].B] = b;
    index[Faces[f].C] = c;
    return index[0] + (this->Dims[0] - 1) * (index[1] + (this->Dims[1] - 1) * index[2]);
  }
};

vtkSmartPointer<vtkIdList> IdList(vtkIdType count)
{
  auto ids = vtkSmartPointer<vtkIdList>::New();
  ids->SetNumberOfIds(count);
  return ids;
}

/// Point or cell data of from at fromIds (one per output tuple) into to.
void CopyAt(vtkDataSetAttributes* from, vtkIdList* fromIds, vtkDataSetAttributes* to)
{
  if (from->GetNumberOfArrays() == 0)
  {
    return;
  }
  vtkSmartPointer<vtkIdList> toIds = IdList(fromIds->GetNumberOfIds());
  std::iota(toIds->begin(), toIds->end(), 0);
  to->CopyAllocate(from, fromIds->GetNumberOfIds());
  to->CopyData(from, fromIds, toIds);
}

/**
 * The faces' points, face after face, each face's along B, then C (double, as
 * vtkDataSetSurfaceFilter makes an image's): every point of each face, or (merged) only those
 * a face adds to the merged surface. ids, when given, gets the image point id of each.
 */
vtkSmartPointer<vtkPoints> GridPoints(
  vtkImageData* image, const Layout& layout, bool merged, vtkIdList* ids)
{
  const vtkIdType* start = merged ? layout.MergedStart : layout.PointStart;
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(start[6]);
  double* xyz = vtkDoubleArray::FastDownCast(points->GetData())->GetPointer(0);
  for (int f = 0; f < 6; ++f)
  {
    const Face& face = Faces[f];
    const vtkIdType alongB = merged ? layout.NewAlong(f, face.B) : layout.Dims[face.B];
    const vtkIdType firstB = merged ? layout.FirstNew(f, face.B) : 0;
    const vtkIdType firstC = merged ? layout.FirstNew(f, face.C) : 0;
    vtkSMPTools::For(start[f],
      start[f + 1],
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType p = begin; p < end; ++p)
        {
          const vtkIdType local = p - start[f];
          vtkIdType index[3];
          layout.FaceIndex(f, local % alongB + firstB, local / alongB + firstC, index);
          const vtkIdType id = layout.PointId(index);
          image->GetPoint(id, xyz + 3 * p);
          if (ids)
          {
            ids->SetId(p, id);
          }
        }
      });
  }
  return points;
}

/**
 * Both surfaces' triangles: two per quad (q0, q1, q2, q3 as vtkDataSetSurfaceFilter winds
 * it), cut as vtkPolygon's ear cut cuts a rectangle, (q0, q1, q3) and (q2, q3, q1); on the
 * shading surface's points, and on the merged points. cellIds, when given, gets the image
 * cell under each triangle.
 */
template<typename Array>
void FillTriangles(const Layout& layout,
  vtkCellArray* triangles,
  vtkCellArray* mergedTriangles,
  vtkIdList* cellIds)
{
  using T = typename Array::ValueType;
  const vtkIdType count = 2 * layout.QuadStart[6];
  vtkNew<Array> offsets;
  offsets->SetNumberOfValues(count + 1);
  vtkNew<Array> connectivity;
  connectivity->SetNumberOfValues(3 * count);
  vtkNew<Array> mergedConnectivity;
  mergedConnectivity->SetNumberOfValues(3 * count);
  T* offset = offsets->GetPointer(0);
  T* ids = connectivity->GetPointer(0);
  T* merged = mergedConnectivity->GetPointer(0);
  for (int f = 0; f < 6; ++f)
  {
    const vtkIdType nb = layout.Dims[Faces[f].B];
    const vtkIdType quadsAlongB = nb - 1;
    vtkSMPTools::For(layout.QuadStart[f],
      layout.QuadStart[f + 1],
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType q = begin; q < end; ++q)
        {
          const vtkIdType local = q - layout.QuadStart[f];
          const vtkIdType b = local % quadsAlongB;
          const vtkIdType c = local / quadsAlongB;
          // Corners as (b, c) on the face: q0 (b, c), q1 (b, c + 1), q2 (b + 1, c + 1),
          // q3 (b + 1, c).
          const vtkIdType corners[6][2] = {
            { b, c }, { b, c + 1 }, { b + 1, c }, { b + 1, c + 1 }, { b + 1, c }, { b, c + 1 }
          };
          for (int k = 0; k < 6; ++k)
          {
            vtkIdType index[3];
            layout.FaceIndex(f, corners[k][0], corners[k][1], index);
            ids[6 * q + k] =
              static_cast<T>(layout.PointStart[f] + corners[k][0] + corners[k][1] * nb);
            merged[6 * q + k] = static_cast<T>(layout.MergedId(index));
          }
          offset[2 * q] = static_cast<T>(6 * q);
          offset[2 * q + 1] = static_cast<T>(6 * q + 3);
          if (cellIds)
          {
            const vtkIdType cell = layout.CellId(f, b, c);
            cellIds->SetId(2 * q, cell);
            cellIds->SetId(2 * q + 1, cell);
          }
        }
      });
  }
  offset[count] = static_cast<T>(3 * count);
  triangles->SetData(offsets, connectivity);
  mergedTriangles->SetData(offsets, mergedConnectivity);
}

/// Adds each triangle's face normal to its three points' sums in out, in triangle order.
template<typename T>
void SumFaceNormals(const Layout& layout,
  const T* connectivity,
  const float faceNormals[6][3],
  float* out)
{
  for (int f = 0; f < 6; ++f)
  {
    for (vtkIdType k = 6 * layout.QuadStart[f]; k < 6 * layout.QuadStart[f + 1]; ++k)
    {
      float* sum = out + 3 * connectivity[k];
      sum[0] += faceNormals[f][0];
      sum[1] += faceNormals[f][1];
      sum[2] += faceNormals[f][2];
    }
  }
}

vtkSmartPointer<vtkFloatArray> NewNormals(vtkIdType count)
{
  auto normals = vtkSmartPointer<vtkFloatArray>::New();
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(count);
  return normals;
}
}

//------------------------------------------------------------------------------
bool CanExtract(vtkImageData* image)
{
  if (!image ||
    (image->GetDataObjectType() != VTK_IMAGE_DATA &&
      image->GetDataObjectType() != VTK_STRUCTURED_POINTS))
  {
    return false;
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    return false;
  }
  const char* ghosts = vtkDataSetAttributes::GhostArrayName();
  return !image->GetPointData()->GetArray(ghosts) && !image->GetCellData()->GetArray(ghosts) &&
    !image->GetPointData()->GetNormals();
}

//------------------------------------------------------------------------------
bool Extract(vtkImageData* image, bool computeNormals, vtkPolyData* shading, vtkPolyData* topology)
{
  if (!CanExtract(image))
  {
    return false;
  }
  int dims[3];
  image->GetDimensions(dims);
  const Layout layout(dims);
  const vtkIdType pointCount = layout.PointStart[6];
  const vtkIdType triangleCount = 2 * layout.QuadStart[6];
  const vtkIdType mergedCount = layout.MergedStart[6];

  // The image's arrays are copied through id lists, made only when there are arrays: an
  // image volume's surfaces are tens of megabytes, and fresh memory costs (first touch) as
  // much as the work here.
  const bool pointArrays = image->GetPointData()->GetNumberOfArrays() > 0;
  const bool cellArrays = image->GetCellData()->GetNumberOfArrays() > 0;

  // The shading surface's points, and the image point each one is.
  vtkSmartPointer<vtkIdList> imageIds = IdList(pointArrays ? pointCount : 0);
  vtkSmartPointer<vtkPoints> points =
    GridPoints(image, layout, false, pointArrays ? imageIds.Get() : nullptr);

  // The triangles of both surfaces; 32-bit cell arrays where the ids fit, which halves them.
  vtkSmartPointer<vtkIdList> cellIds = IdList(cellArrays ? triangleCount : 0);
  vtkNew<vtkCellArray> triangles;
  vtkNew<vtkCellArray> mergedTriangles;
  if (3 * triangleCount <= std::numeric_limits<vtkTypeInt32>::max())
  {
    FillTriangles<vtkTypeInt32Array>(
      layout, triangles, mergedTriangles, cellArrays ? cellIds : nullptr);
  }
  else
  {
    FillTriangles<vtkTypeInt64Array>(
      layout, triangles, mergedTriangles, cellArrays ? cellIds : nullptr);
  }
  // A face is flat: its first triangle's normal (vtkPolygon::ComputeNormal(), as the general
  // path computes each triangle's) is every triangle's.
  float faceNormals[6][3];
  vtkNew<vtkIdList> first;
  for (int f = 0; f < 6; ++f)
  {
    triangles->GetCellAtId(2 * layout.QuadStart[f], first);
    double n[3];
    vtkPolygon::ComputeNormal(points, 3, first->GetPointer(0), n);
    for (int k = 0; k < 3; ++k)
    {
      faceNormals[f][k] = static_cast<float>(n[k]);
    }
  }

  shading->Initialize();
  shading->SetPoints(points);
  shading->SetPolys(triangles);
  CopyAt(image->GetPointData(), imageIds, shading->GetPointData());
  CopyAt(image->GetCellData(), cellIds, shading->GetCellData());
  if (computeNormals)
  {
    vtkSmartPointer<vtkFloatArray> normals = NewNormals(pointCount);
    float* out = normals->GetPointer(0);
    for (int f = 0; f < 6; ++f)
    {
      for (vtkIdType p = layout.PointStart[f]; p < layout.PointStart[f + 1]; ++p)
      {
        std::copy(faceNormals[f], faceNormals[f] + 3, out + 3 * p);
      }
    }
    shading->GetPointData()->SetNormals(normals);
  }

  // The merged surface: each boundary point once, in the order of first appearance.
  vtkSmartPointer<vtkIdList> mergedImageIds = IdList(pointArrays ? mergedCount : 0);
  vtkSmartPointer<vtkPoints> mergedPoints =
    GridPoints(image, layout, true, pointArrays ? mergedImageIds.Get() : nullptr);

  // Averaged normals: the incident triangles' unit normals summed in float, in triangle order,
  // and normalised, as vtkToonSurfaceKernels::AveragedNormals() has them.
  vtkSmartPointer<vtkFloatArray> averaged = NewNormals(mergedCount);
  float* out = averaged->GetPointer(0);
  std::fill(out, out + 3 * mergedCount, 0.0f);
  if (mergedTriangles->IsStorage64Bit())
  {
    SumFaceNormals(
      layout, mergedTriangles->GetConnectivityArray64()->GetPointer(0), faceNormals, out);
  }
  else
  {
    SumFaceNormals(
      layout, mergedTriangles->GetConnectivityArray32()->GetPointer(0), faceNormals, out);
  }
  vtkSMPTools::For(0,
    mergedCount,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType m = begin; m < end; ++m)
      {
        float* sum = out + 3 * m;
        const double length = std::sqrt(static_cast<double>(sum[0]) * sum[0] +
          static_cast<double>(sum[1]) * sum[1] + static_cast<double>(sum[2]) * sum[2]);
        for (int k = 0; k < 3 && length != 0.0; ++k)
        {
          sum[k] = static_cast<float>(sum[k] / length);
        }
      }
    });

  topology->Initialize();
  topology->SetPoints(mergedPoints);
  topology->SetPolys(mergedTriangles);
  CopyAt(image->GetPointData(), mergedImageIds, topology->GetPointData());
  topology->GetPointData()->SetNormals(averaged);
  topology->GetCellData()->PassData(shading->GetCellData());
  return true;
}
}
