// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonStrokeFilter.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProp3D.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

// Strokes are found with a union-find over the points the lines use (compacted by sorting
// their ids), so a run costs O(L log L) for L segments and nothing per input point: the lines
// of a view are a small part of a large surface.

vtkStandardNewMacro(vtkToonStrokeFilter);

namespace
{
// Union-find with path halving.
struct Groups
{
  std::vector<vtkIdType> Parent;

  explicit Groups(size_t n)
    : Parent(n)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), vtkIdType(0));
  }
  vtkIdType Find(vtkIdType i)
  {
    while (this->Parent[i] != i)
    {
      this->Parent[i] = this->Parent[this->Parent[i]];
      i = this->Parent[i];
    }
    return i;
  }
  void Join(vtkIdType a, vtkIdType b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a != b)
    {
      this->Parent[std::max(a, b)] = std::min(a, b);
    }
  }
};
}

//------------------------------------------------------------------------------
const char* vtkToonStrokeFilter::GetStrokeIdArrayName()
{
  return "ToonStrokeId";
}

//------------------------------------------------------------------------------
void vtkToonStrokeFilter::SetCamera(vtkCamera* camera)
{
  if (this->Camera != camera)
  {
    this->Camera = camera;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkCamera* vtkToonStrokeFilter::GetCamera()
{
  return this->Camera;
}

//------------------------------------------------------------------------------
void vtkToonStrokeFilter::SetProp3D(vtkProp3D* prop)
{
  if (this->Prop3D != prop)
  {
    this->Prop3D = prop;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkProp3D* vtkToonStrokeFilter::GetProp3D()
{
  return this->Prop3D;
}

//------------------------------------------------------------------------------
int vtkToonStrokeFilter::RequestData(vtkInformation*,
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
  this->NumberOfStrokes = 0;
  this->NumberOfDroppedStrokes = 0;
  vtkPoints* points = input->GetPoints();
  vtkCellArray* lines = input->GetLines();
  if (!points || !lines || lines->GetNumberOfCells() == 0)
  {
    return 1;
  }
  // Line cells come after the vertex cells in cell ids.
  const vtkIdType firstCell = input->GetNumberOfVerts();
  const vtkIdType lineCount = lines->GetNumberOfCells();

  // The lines' point ids in order, each line's first, and the groups they join into (over
  // the used points, compacted).
  std::vector<vtkIdType> used(lines->GetNumberOfConnectivityIds());
  std::vector<vtkIdType> cellStarts(lineCount + 1, 0);
  {
    auto iterator = vtk::TakeSmartPointer(lines->NewIterator());
    vtkIdType cell = 0;
    for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal();
         iterator->GoToNextCell(), ++cell)
    {
      vtkIdType npts;
      const vtkIdType* pts;
      iterator->GetCurrentCell(npts, pts);
      std::copy(pts, pts + npts, used.begin() + cellStarts[cell]);
      cellStarts[cell + 1] = cellStarts[cell] + npts;
    }
  }
  std::vector<vtkIdType> ids = used;
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  auto compact = [&ids](vtkIdType id)
  { return static_cast<vtkIdType>(std::lower_bound(ids.begin(), ids.end(), id) - ids.begin()); };
  Groups groups(ids.size());
  for (vtkIdType cell = 0; cell < lineCount; ++cell)
  {
    for (vtkIdType i = cellStarts[cell] + 1; i < cellStarts[cell + 1]; ++i)
    {
      groups.Join(compact(used[cellStarts[cell]]), compact(used[i]));
    }
  }

  // Each point on screen, in pixels; NaN where it is on or behind the camera's plane.
  const bool measure = this->MinimumLength > 0.0 && this->Camera && this->ViewportSize[0] > 0 &&
    this->ViewportSize[1] > 0;
  std::vector<std::array<double, 2>> screen;
  if (measure)
  {
    const double width = this->ViewportSize[0];
    const double height = this->ViewportSize[1];
    vtkNew<vtkMatrix4x4> toClip;
    toClip->DeepCopy(this->Camera->GetCompositeProjectionTransformMatrix(width / height, -1, 1));
    if (vtkProp3D* prop = this->Prop3D)
    {
      vtkMatrix4x4::Multiply4x4(toClip, prop->GetMatrix(), toClip);
    }
    screen.resize(ids.size());
    for (size_t i = 0; i < ids.size(); ++i)
    {
      double p[4] = { 0.0, 0.0, 0.0, 1.0 };
      points->GetPoint(ids[i], p);
      double clip[4];
      toClip->MultiplyPoint(p, clip);
      const double nan = std::numeric_limits<double>::quiet_NaN();
      screen[i] = clip[3] > 0.0
        ? std::array<double, 2>{ 0.5 * width * clip[0] / clip[3], 0.5 * height * clip[1] / clip[3] }
        : std::array<double, 2>{ nan, nan };
    }
  }

  // Each group's length, and its stroke number in the order of the lines, if kept.
  std::vector<double> lengths(ids.size(), 0.0);
  std::vector<vtkIdType> cellGroup(lineCount, -1);
  for (vtkIdType cell = 0; cell < lineCount; ++cell)
  {
    const vtkIdType begin = cellStarts[cell];
    const vtkIdType end = cellStarts[cell + 1];
    if (begin == end)
    {
      continue;
    }
    const vtkIdType group = groups.Find(compact(used[begin]));
    cellGroup[cell] = group;
    for (vtkIdType i = begin + 1; measure && i < end; ++i)
    {
      const auto& a = screen[compact(used[i - 1])];
      const auto& b = screen[compact(used[i])];
      const double length = std::hypot(a[0] - b[0], a[1] - b[1]);
      lengths[group] += std::isnan(length) ? std::numeric_limits<double>::infinity() : length;
    }
  }
  std::vector<vtkIdType> strokeOf(ids.size(), -1);
  std::vector<char> seen(ids.size(), 0);
  vtkIdType kept = 0;
  for (vtkIdType cell = 0; cell < lineCount; ++cell)
  {
    const vtkIdType group = cellGroup[cell];
    if (group < 0 || seen[group])
    {
      continue;
    }
    seen[group] = 1;
    ++this->NumberOfStrokes;
    if (!measure || lengths[group] >= this->MinimumLength)
    {
      strokeOf[group] = kept++;
    }
    else
    {
      ++this->NumberOfDroppedStrokes;
    }
  }

  // The kept lines with their cell data.
  vtkIdType keptLines = 0;
  for (vtkIdType cell = 0; cell < lineCount; ++cell)
  {
    keptLines += cellGroup[cell] >= 0 && strokeOf[cellGroup[cell]] >= 0 ? 1 : 0;
  }
  vtkNew<vtkCellArray> outLines;
  outLines->AllocateEstimate(keptLines, 2);
  vtkCellData* inData = input->GetCellData();
  vtkCellData* outData = output->GetCellData();
  outData->CopyAllocate(inData, keptLines);
  vtkNew<vtkIdTypeArray> strokeIds;
  strokeIds->SetName(GetStrokeIdArrayName());
  strokeIds->SetNumberOfValues(keptLines);
  vtkIdType next = 0;
  for (vtkIdType cell = 0; cell < lineCount; ++cell)
  {
    const vtkIdType group = cellGroup[cell];
    if (group < 0 || strokeOf[group] < 0)
    {
      continue;
    }
    const vtkIdType begin = cellStarts[cell];
    outLines->InsertNextCell(cellStarts[cell + 1] - begin, used.data() + begin);
    outData->CopyData(inData, firstCell + cell, next);
    strokeIds->SetValue(next, strokeOf[group]);
    ++next;
  }
  output->SetPoints(points);
  output->SetLines(outLines);
  outData->AddArray(strokeIds);
  return 1;
}

//------------------------------------------------------------------------------
void vtkToonStrokeFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MinimumLength: " << this->MinimumLength << "\n";
  os << indent << "Camera: " << static_cast<vtkCamera*>(this->Camera) << "\n";
  os << indent << "Prop3D: " << static_cast<vtkProp3D*>(this->Prop3D) << "\n";
  os << indent << "ViewportSize: " << this->ViewportSize[0] << " x " << this->ViewportSize[1]
     << "\n";
  os << indent << "NumberOfStrokes: " << this->NumberOfStrokes << "\n";
  os << indent << "NumberOfDroppedStrokes: " << this->NumberOfDroppedStrokes << "\n";
}
