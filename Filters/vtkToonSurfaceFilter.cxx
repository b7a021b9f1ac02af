#include "vtkToonSurfaceFilter.h"

#include "vtkAppendPolyData.h"
#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCleanPolyData.h"
#include "vtkTriangleFilter.h"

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

  // Polygons and strips to triangles; vertices and lines are kept.
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(surface);
  triangulate->PassVertsOn();
  triangulate->PassLinesOn();
  triangulate->Update();
  vtkPolyData* triangles = triangulate->GetOutput();
  const bool hasTriangles = triangles->GetNumberOfPolys() > 0;

  if (this->ComputeNormals && hasTriangles)
  {
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(triangles);
    normals->SetFeatureAngle(this->FeatureAngle);
    normals->SetSplitting(this->Splitting);
    normals->ConsistencyOn();
    normals->SetAutoOrientNormals(this->AutoOrientNormals);
    normals->ComputePointNormalsOn();
    normals->ComputeCellNormalsOff();
    normals->Update();
    shading->ShallowCopy(normals->GetOutput());
  }
  else
  {
    shading->ShallowCopy(triangles);
  }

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

  if (hasTriangles)
  {
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputConnection(merge->GetOutputPort());
    normals->SplittingOff();
    normals->ConsistencyOn();
    normals->SetAutoOrientNormals(this->AutoOrientNormals);
    normals->ComputePointNormalsOn();
    normals->ComputeCellNormalsOff();
    normals->Update();
    topology->ShallowCopy(normals->GetOutput());
  }
  else
  {
    topology->ShallowCopy(merge->GetOutput());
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
