// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkToonSurfaceFilter on composite data: the leaves' surfaces are appended into one poly data
// per output, with the leaf index in the cell array "BlockId".

#include "ToonFiltersTestSupport.h"
#include "vtkToonSurfaceFilter.h"

#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkCubeSource.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTable.h"

#include <map>
#include <string>

namespace
{
vtkSmartPointer<vtkPolyData> MakeCube(double x)
{
  vtkNew<vtkCubeSource> cube;
  cube->SetCenter(x, 0.0, 0.0);
  cube->Update();
  return cube->GetOutput();
}

vtkSmartPointer<vtkPolyData> MakeSphere(double x)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(x, 0.0, 0.0);
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(8);
  sphere->Update();
  return sphere->GetOutput();
}

/**
 * Number of cells per BlockId value; empty if there is no BlockId array.
 */
std::map<int, vtkIdType> CellsPerBlock(vtkPolyData* surface)
{
  std::map<int, vtkIdType> counts;
  vtkDataArray* ids = surface->GetCellData()->GetArray("BlockId");
  if (ids)
  {
    for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
    {
      ++counts[static_cast<int>(ids->GetComponent(i, 0))];
    }
  }
  return counts;
}

void CheckBlocks(toon_test::Status& status,
  vtkPolyData* surface,
  const std::map<int, vtkIdType>& expected,
  const std::string& name)
{
  const auto counts = CellsPerBlock(surface);
  status.Equal(counts.size(), expected.size(), name + ": number of BlockId values");
  for (const auto& block : expected)
  {
    auto found = counts.find(block.first);
    status.Equal(found == counts.end() ? -1 : found->second,
      block.second,
      name + ": cells with BlockId " + std::to_string(block.first));
  }
}

void TestMultiBlock(toon_test::Status& status)
{
  // Sphere 16 x 8: 98 points and 192 triangles, not split at 30 degrees.
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetNumberOfBlocks(2);
  blocks->SetBlock(0, MakeCube(0.0));
  blocks->SetBlock(1, MakeSphere(3.0));

  vtkNew<vtkToonSurfaceFilter> filter;
  filter->SetInputData(blocks);
  filter->Update();
  vtkPolyData* shading = filter->GetShadingSurface();
  vtkPolyData* topology = filter->GetTopologySurface();
  status.Equal(shading->GetNumberOfPoints(), 24 + 98, "multiblock shading points (sum)");
  status.Equal(topology->GetNumberOfPoints(), 8 + 98, "multiblock topology points (sum)");
  CheckBlocks(status, shading, { { 0, 12 }, { 1, 192 } }, "multiblock shading");
  CheckBlocks(status, topology, { { 0, 12 }, { 1, 192 } }, "multiblock topology");
  status.Check(shading->GetPointData()->GetNormals() != nullptr, "multiblock shading normals");

  // An empty block in the middle keeps its index; a nested block counts its leaves.
  vtkNew<vtkMultiBlockDataSet> inner;
  inner->SetNumberOfBlocks(2);
  inner->SetBlock(0, MakeCube(0.0));
  inner->SetBlock(1, MakeCube(2.0));
  vtkNew<vtkMultiBlockDataSet> outer;
  outer->SetNumberOfBlocks(3);
  outer->SetBlock(0, inner);
  outer->SetBlock(1, nullptr);
  outer->SetBlock(2, MakeSphere(5.0));
  filter->SetInputData(outer);
  filter->Update();
  CheckBlocks(status,
    filter->GetTopologySurface(),
    { { 0, 12 }, { 1, 12 }, { 3, 192 } },
    "nested multiblock with an empty block");
  status.Equal(filter->GetTopologySurface()->GetNumberOfPoints(),
    8 + 8 + 98,
    "nested multiblock topology points");

  // A block that is not a data set is skipped with a warning.
  vtkNew<vtkMultiBlockDataSet> withTable;
  withTable->SetNumberOfBlocks(2);
  withTable->SetBlock(0, vtkNew<vtkTable>());
  withTable->SetBlock(1, MakeCube(0.0));
  vtkNew<vtkTest::ErrorObserver> warnings;
  filter->AddObserver(vtkCommand::WarningEvent, warnings);
  filter->SetInputData(withTable);
  filter->Update();
  status.Check(warnings->GetWarning(), "table block: a warning");
  status.Check(warnings->GetWarningMessage().find("Skipping block 0") != std::string::npos,
    "table block: the warning names the block");
  CheckBlocks(status, filter->GetShadingSurface(), { { 1, 12 } }, "table block skipped");
}

void TestPartitioned(toon_test::Status& status)
{
  // A cube and a 2 x 2 x 2 image (a unit cube of 8 points, 12 triangles).
  vtkNew<vtkImageData> image;
  image->SetDimensions(2, 2, 2);
  image->SetOrigin(4.0, 0.0, 0.0);
  vtkNew<vtkPartitionedDataSet> partitions;
  partitions->SetNumberOfPartitions(2);
  partitions->SetPartition(0, MakeCube(0.0));
  partitions->SetPartition(1, image);

  vtkNew<vtkToonSurfaceFilter> filter;
  filter->SetInputData(partitions);
  filter->Update();
  CheckBlocks(status, filter->GetShadingSurface(), { { 0, 12 }, { 1, 12 } }, "partitioned shading");
  status.Equal(
    filter->GetTopologySurface()->GetNumberOfPoints(), 8 + 8, "partitioned topology points");

  // A collection of two partitioned data sets, of 1 and 2 partitions.
  vtkNew<vtkPartitionedDataSet> first;
  first->SetNumberOfPartitions(1);
  first->SetPartition(0, MakeSphere(0.0));
  vtkNew<vtkPartitionedDataSetCollection> collection;
  collection->SetNumberOfPartitionedDataSets(2);
  collection->SetPartitionedDataSet(0, first);
  collection->SetPartitionedDataSet(1, partitions);
  filter->SetInputData(collection);
  filter->Update();
  CheckBlocks(status,
    filter->GetShadingSurface(),
    { { 0, 192 }, { 1, 12 }, { 2, 12 } },
    "partitioned collection shading");
  status.Equal(filter->GetTopologySurface()->GetNumberOfPoints(),
    98 + 8 + 8,
    "partitioned collection topology points");

  // An empty composite gives empty outputs.
  vtkNew<vtkMultiBlockDataSet> nothing;
  filter->SetInputData(nothing);
  filter->Update();
  status.Equal(filter->GetShadingSurface()->GetNumberOfPoints(), 0, "empty composite: points");
  status.Equal(filter->GetTopologySurface()->GetNumberOfCells(), 0, "empty composite: cells");
}
}

int TestToonSurfaceFilterComposite(int, char*[])
{
  toon_test::Status status;
  TestMultiBlock(status);
  TestPartitioned(status);
  return status.Result();
}
