// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonSurfaceFilter.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCleanPolyData.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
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
 * triangles with each triangle wound as the matching triangle of merged, which is triangles
 * after exact merging (vtkStaticCleanPolyData keeps the order of the triangles and drops only
 * those that collapse) and after vtkPolyDataNormals made its winding consistent. Triangles
 * that the merge dropped keep their winding. Returns triangles itself when nothing turns.
 */
vtkSmartPointer<vtkPolyData> WoundLike(vtkPolyData* triangles, vtkPolyData* merged)
{
  vtkCellArray* polys = triangles->GetPolys();
  vtkCellArray* mergedPolys = merged->GetPolys();
  vtkPoints* points = triangles->GetPoints();
  vtkPoints* mergedPoints = merged->GetPoints();
  const vtkIdType count = polys->GetNumberOfCells();
  const vtkIdType mergedCount = mergedPolys->GetNumberOfCells();

  // match[i]: the merged triangle that triangle i became, or -1 where it was dropped.
  std::vector<vtkIdType> match(count);
  if (mergedCount == count)
  {
    std::iota(match.begin(), match.end(), 0);
  }
  else
  {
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
      return triangles;
    }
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

  // The outer surface; poly data already is one.
  vtkSmartPointer<vtkDataSet> copy = ShallowCopyOf(input);
  vtkSmartPointer<vtkPolyData> surface = vtkPolyData::SafeDownCast(copy);
  if (!surface)
  {
    vtkNew<vtkDataSetSurfaceFilter> extract;
    extract->SetInputData(copy);
    extract->Update();
    surface = extract->GetOutput();
  }

  // Polygons and strips to triangles; vertices and lines are kept. Input that already is only
  // triangles, single vertices and two-point lines is what vtkTriangleFilter would give back.
  vtkSmartPointer<vtkPolyData> triangles = surface;
  if (!IsTriangulated(surface))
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
  // topology surface has no stray lines.
  vtkNew<vtkStaticCleanPolyData> merge;
  merge->SetInputData(triangles);
  merge->ToleranceIsAbsoluteOn();
  merge->SetAbsoluteTolerance(0.0);
  merge->ConvertLinesToPointsOff();
  merge->ConvertPolysToLinesOff();
  merge->ConvertStripsToPolysOff();
  merge->Update();

  if (!hasTriangles)
  {
    shading->ShallowCopy(triangles);
    topology->ShallowCopy(merge->GetOutput());
    return;
  }

  // The winding is made consistent once, on the merged surface, where it can pass from a
  // triangle to its neighbours even when the input gives each triangle points of its own.
  vtkNew<vtkPolyDataNormals> averaged;
  averaged->SetInputConnection(merge->GetOutputPort());
  averaged->SplittingOff();
  averaged->ConsistencyOn();
  averaged->SetAutoOrientNormals(this->AutoOrientNormals);
  averaged->ComputePointNormalsOn();
  averaged->ComputeCellNormalsOff();
  averaged->Update();
  topology->ShallowCopy(averaged->GetOutput());

  // The shading triangles take the topology surface's winding, so both outputs agree on
  // which side of each triangle is out, and the shading normals follow that winding.
  vtkSmartPointer<vtkPolyData> oriented = WoundLike(triangles, topology);
  if (this->ComputeNormals)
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
}
