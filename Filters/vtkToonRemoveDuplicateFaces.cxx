// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonRemoveDuplicateFaces.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkToonFaceHash.h"

#include <numeric>

vtkStandardNewMacro(vtkToonRemoveDuplicateFaces);

//------------------------------------------------------------------------------
vtkToonRemoveDuplicateFaces::vtkToonRemoveDuplicateFaces() = default;

//------------------------------------------------------------------------------
vtkToonRemoveDuplicateFaces::~vtkToonRemoveDuplicateFaces() = default;

//------------------------------------------------------------------------------
vtkIdType vtkToonRemoveDuplicateFaces::MarkDuplicates(vtkCellArray* polygons,
  vtkIdType numberOfPoints,
  std::vector<unsigned char>& duplicate)
{
  duplicate.assign(polygons ? polygons->GetNumberOfCells() : 0, 0);
  if (!polygons || polygons->GetNumberOfCells() < 2 || numberOfPoints <= 0)
  {
    return 0;
  }
  vtkToonFaceHash faces;
  faces.Reserve(polygons->GetNumberOfCells(), polygons->GetNumberOfConnectivityIds());
  auto cells = vtk::TakeSmartPointer(polygons->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* pts;
    cells->GetCurrentCell(npts, pts);
    faces.Add(npts, pts);
  }
  faces.Build(numberOfPoints);
  vtkIdType marked = 0;
  for (vtkIdType f = 0; f < faces.GetNumberOfFaces(); ++f)
  {
    if (faces.FirstEqual(f) != f)
    {
      duplicate[f] = 1;
      ++marked;
    }
  }
  return marked;
}

//------------------------------------------------------------------------------
int vtkToonRemoveDuplicateFaces::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!input || !output)
  {
    vtkErrorMacro("The input and output must be vtkPolyData.");
    return 0;
  }
  this->NumberOfRemovedFaces = 0;
  std::vector<unsigned char> duplicate;
  const vtkIdType removed =
    MarkDuplicates(input->GetPolys(), input->GetNumberOfPoints(), duplicate);
  output->ShallowCopy(input);
  if (removed == 0)
  {
    return 1;
  }
  this->NumberOfRemovedFaces = removed;

  // Cell data runs over vertices, lines, polygons, strips, in that order.
  vtkCellArray* polys = input->GetPolys();
  const vtkIdType before = input->GetNumberOfVerts() + input->GetNumberOfLines();
  const vtkIdType polyCount = polys->GetNumberOfCells();
  const vtkIdType total = input->GetNumberOfCells();
  vtkNew<vtkCellArray> kept;
  kept->AllocateExact(polyCount - removed, polys->GetNumberOfConnectivityIds());
  vtkNew<vtkIdList> from;
  from->Allocate(total - removed);
  for (vtkIdType c = 0; c < before; ++c)
  {
    from->InsertNextId(c);
  }
  vtkNew<vtkIdList> scratch;
  for (vtkIdType i = 0; i < polyCount; ++i)
  {
    if (!duplicate[i])
    {
      polys->GetCellAtId(i, scratch);
      kept->InsertNextCell(scratch);
      from->InsertNextId(before + i);
    }
  }
  for (vtkIdType c = before + polyCount; c < total; ++c)
  {
    from->InsertNextId(c);
  }
  vtkNew<vtkIdList> to;
  to->SetNumberOfIds(from->GetNumberOfIds());
  std::iota(to->begin(), to->end(), 0);
  output->SetPolys(kept);
  vtkCellData* outCells = output->GetCellData();
  outCells->Initialize();
  outCells->CopyAllocate(input->GetCellData(), from->GetNumberOfIds());
  outCells->CopyData(input->GetCellData(), from, to);
  return 1;
}

//------------------------------------------------------------------------------
void vtkToonRemoveDuplicateFaces::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfRemovedFaces: " << this->NumberOfRemovedFaces << "\n";
}
