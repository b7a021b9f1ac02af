// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonSurfaceRepresentation.h"

#include "vtkCommunicator.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkGhostCellsGenerator.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMapper.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPVLODActor.h"
#include "vtkPVRenderView.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkToonDistanceMapping.h"
#include "vtkToonDistanceReference.h"
#include "vtkToonOutline.h"
#include "vtkToonOutlineActor.h"
#include "vtkToonPropertyChecks.h"
#include "vtkToonRenderView.h"
#include "vtkToonSilhouetteActor.h"
#include "vtkToonSurfaceFilter.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace
{
// vtkPVLODActor draws through an internal actor (its "device"), and the mappers see that one:
// the painter must be attached to it. This subclass only makes the device reachable.
class vtkToonLODActor : public vtkPVLODActor
{
public:
  static vtkToonLODActor* New();
  vtkTypeMacro(vtkToonLODActor, vtkPVLODActor);
  vtkActor* GetDevice() { return this->Device; }

protected:
  vtkToonLODActor() = default;
  ~vtkToonLODActor() override = default;

private:
  vtkToonLODActor(const vtkToonLODActor&) = delete;
  void operator=(const vtkToonLODActor&) = delete;
};
vtkStandardNewMacro(vtkToonLODActor);

// The library's limits, which the XML's ranges repeat for the Properties panel.
constexpr int LowestBands = vtkDistanceBinnedToonPainter::MinimumBandCount;
constexpr int HighestBands = vtkDistanceBinnedToonPainter::MaximumBandCount;
constexpr int LowestSpecularBands = vtkDistanceBinnedToonPainter::MinimumSpecularBands;
constexpr int HighestSpecularBands = vtkDistanceBinnedToonPainter::MaximumSpecularBands;
constexpr double LowestWidth = vtkToonOutlineActor::LowestWidth;
constexpr double HighestWidth = vtkToonOutlineActor::HighestWidth;

// Counts of what the data holds, over all leaves of a composite.
struct DataCounts
{
  vtkIdType Points = 0;
  vtkIdType Cells = 0;
  vtkIdType SurfaceCells = 0;
};

void AddCounts(vtkDataObject* leaf, DataCounts& counts)
{
  if (auto* ds = vtkDataSet::SafeDownCast(leaf))
  {
    counts.Points += ds->GetNumberOfPoints();
    counts.Cells += ds->GetNumberOfCells();
    if (auto* pd = vtkPolyData::SafeDownCast(ds))
    {
      counts.SurfaceCells += pd->GetNumberOfPolys() + pd->GetNumberOfStrips();
    }
  }
}

DataCounts CountData(vtkDataObject* data)
{
  DataCounts counts;
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(data))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      AddCounts(it->GetCurrentDataObject(), counts);
    }
  }
  else
  {
    AddCounts(data, counts);
  }
  return counts;
}

// The data's bounds; false when it has none (empty, or no data).
bool DataBounds(vtkDataObject* data, double bounds[6])
{
  vtkMath::UninitializeBounds(bounds);
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(data))
  {
    composite->GetBounds(bounds);
  }
  else if (auto* ds = vtkDataSet::SafeDownCast(data))
  {
    ds->GetBounds(bounds);
  }
  return vtkMath::AreBoundsInitialized(bounds) != 0;
}

// The bounds of the box `in` once placed by the matrix.
void TransformBounds(const double in[6], vtkMatrix4x4* matrix, double out[6])
{
  vtkMath::UninitializeBounds(out);
  for (int corner = 0; corner < 8; ++corner)
  {
    double p[4] = { in[corner & 1 ? 1 : 0], in[corner & 2 ? 3 : 2], in[corner & 4 ? 5 : 4], 1.0 };
    matrix->MultiplyPoint(p, p);
    for (int axis = 0; axis < 3; ++axis)
    {
      const double v = p[axis] / p[3];
      if (corner == 0 || v < out[2 * axis])
      {
        out[2 * axis] = v;
      }
      if (corner == 0 || v > out[2 * axis + 1])
      {
        out[2 * axis + 1] = v;
      }
    }
  }
}

double Diagonal(const double b[6])
{
  const double d[3] = { b[1] - b[0], b[3] - b[2], b[5] - b[4] };
  return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

bool IsFirstRank()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return !controller || controller->GetLocalProcessId() == 0;
}

// The global controller when this process is one of several ranks, else nullptr.
vtkMultiProcessController* ParallelController()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller && controller->GetNumberOfProcesses() > 1 ? controller : nullptr;
}
}

vtkStandardNewMacro(vtkToonSurfaceRepresentation);

//------------------------------------------------------------------------------
vtkToonSurfaceRepresentation::vtkToonSurfaceRepresentation()
{
  // Replace the actor made by the superclass with one whose device the painter can reach,
  // then let SetupDefaults() wire it as it wired the old one (Embossing replaces its
  // mappers the same way).
  this->Actor->Delete();
  this->Actor = vtkToonLODActor::New();
  this->SetupDefaults();

  // The device draws with the actor's property keys (vtkPVLODActor::Render hands them on),
  // so the painter's pass, put on the device's keys, must be put on those.
  vtkActor* device = static_cast<vtkToonLODActor*>(this->Actor)->GetDevice();
  device->SetPropertyKeys(this->Actor->GetPropertyKeys());
  device->SetMapper(this->Mapper);

  this->Painter->SetDistanceReference(this->Reference);
  this->Reference->SetUnitToSceneSize();
  this->WidthMapping->SetRange(this->MinimumOutlineWidth, this->MaximumOutlineWidth);
  this->TopologyFilter->SetInputDataObject(vtkSmartPointer<vtkPolyData>::New());
  this->UpdateOutline();
}

//------------------------------------------------------------------------------
vtkToonSurfaceRepresentation::~vtkToonSurfaceRepresentation()
{
  this->Painter->DetachAll();
}

//------------------------------------------------------------------------------
vtkDistanceBinnedToonPainter* vtkToonSurfaceRepresentation::GetPainter()
{
  return this->Painter;
}

//------------------------------------------------------------------------------
bool vtkToonSurfaceRepresentation::AddToView(vtkView* view)
{
  this->View = view;
  this->WarnedAboutScreen = false;
  // The surface first, then its outline: the outline's lines blend their soft edges with what
  // was drawn before them, so they are drawn after the surface they lie on.
  const bool added = this->Superclass::AddToView(view);
  if (auto* rview = vtkPVRenderView::SafeDownCast(view))
  {
    this->Renderer = rview->GetRenderer();
    if (this->Outline)
    {
      this->Renderer->AddActor(this->Outline);
    }
  }
  return added;
}

//------------------------------------------------------------------------------
bool vtkToonSurfaceRepresentation::RemoveFromView(vtkView* view)
{
  auto* rview = vtkPVRenderView::SafeDownCast(view);
  if (rview && rview->GetRenderer() == this->Renderer)
  {
    if (this->Outline)
    {
      this->Renderer->RemoveActor(this->Outline);
    }
    this->Renderer = nullptr;
  }
  if (view == this->View)
  {
    this->View = nullptr;
  }
  return this->Superclass::RemoveFromView(view);
}

//------------------------------------------------------------------------------
int vtkToonSurfaceRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo))
  {
    return 0;
  }
  if (request_type == vtkPVView::REQUEST_UPDATE())
  {
    // The superclass has just measured this rank's geometry (VisibleDataBounds, the blocks
    // shown) for the view. Every rank runs this pass, for every visible representation in
    // the same order (the view's own reduction of the bounds follows it), also a rank whose
    // piece is empty: the one place where a collective reduction is safe.
    this->ReduceBounds();
    this->WarnIfScreenUnavailable();
  }
  else if (request_type == vtkPVView::REQUEST_RENDER())
  {
    // The superclass has just given the mapper the data delivered to this process: that is
    // what is drawn, so that is what the outline and the distance reference follow.
    this->UpdateRenderedData(this->Mapper->GetInputDataObject(0, 0));
    this->UpdateDistanceReference();
    this->UpdateDistanceMappings();
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::ReduceBounds()
{
  // Why here and not at render time or from the view: REQUEST_RENDER is not sent to every
  // rank in every mode (client-side rendering in client-server), so a collective call there
  // could hang; the view's reduced geometry bounds (vtkPVRenderView::GetGeometryBounds) are
  // the union of all representations, not this one's; the data information ParaView reduces
  // lives on the client only. An empty piece takes part with an empty box (+max, -max),
  // which MIN and MAX leave out.
  double local[6];
  for (int axis = 0; axis < 3; ++axis)
  {
    local[2 * axis] = VTK_DOUBLE_MAX;
    local[2 * axis + 1] = -VTK_DOUBLE_MAX;
  }
  if (vtkMath::AreBoundsInitialized(this->VisibleDataBounds))
  {
    std::copy(this->VisibleDataBounds, this->VisibleDataBounds + 6, local);
  }
  double mins[3] = { local[0], local[2], local[4] };
  double maxs[3] = { local[1], local[3], local[5] };
  if (vtkMultiProcessController* controller = ParallelController())
  {
    double globalMins[3], globalMaxs[3];
    controller->AllReduce(mins, globalMins, 3, vtkCommunicator::MIN_OP);
    controller->AllReduce(maxs, globalMaxs, 3, vtkCommunicator::MAX_OP);
    std::copy(globalMins, globalMins + 3, mins);
    std::copy(globalMaxs, globalMaxs + 3, maxs);
  }
  this->HasGlobalBounds = mins[0] <= maxs[0] && mins[1] <= maxs[1] && mins[2] <= maxs[2];
  for (int axis = 0; axis < 3; ++axis)
  {
    this->GlobalBoundsModel[2 * axis] = mins[axis];
    this->GlobalBoundsModel[2 * axis + 1] = maxs[axis];
  }
}

//------------------------------------------------------------------------------
int vtkToonSurfaceRepresentation::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The superclass asks for ghost cells of unstructured data only (to hide internal faces);
  // the outline needs one layer whatever the data type.
  this->Superclass::RequestUpdateExtent(request, inputVector, outputVector);
  if (!this->GhostCellOutline || !ParallelController())
  {
    return 1;
  }
  for (int port = 0; port < this->GetNumberOfInputPorts(); ++port)
  {
    for (int i = 0; i < inputVector[port]->GetNumberOfInformationObjects(); ++i)
    {
      vtkInformation* inInfo = inputVector[port]->GetInformationObject(i);
      const int levels =
        inInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS());
      inInfo->Set(
        vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), std::max(levels, 1));
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkToonSurfaceRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestData(request, inputVector, outputVector))
  {
    return 0;
  }
  // ParaView's geometry filter drops ghost cells from what it delivers, so the outline is
  // computed on the piece itself, with one layer of ghost cells. Many sources give none
  // when asked (RedistributeDataSet, most readers): vtkGhostCellsGenerator makes them, and
  // replaces any the source gave. It is collective: every rank of the data server runs this
  // RequestData for the same representation (ParaView updates representations on all ranks
  // alike, as vtkGeometryRepresentation relies on for its geometry filter); the condition
  // below is the same on all ranks. A client holds no input and computes the outline on the
  // geometry delivered to it, which is then the whole data.
  this->GhostedPiece = nullptr;
  vtkMultiProcessController* controller = ParallelController();
  if (this->GhostCellOutline && controller && inputVector[0]->GetNumberOfInformationObjects() == 1)
  {
    vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
    vtkNew<vtkGhostCellsGenerator> ghosts;
    ghosts->SetController(controller);
    ghosts->BuildIfRequiredOff();
    ghosts->SetNumberOfGhostLayers(1);
    if (input)
    {
      auto copy = vtk::TakeSmartPointer(input->NewInstance());
      copy->ShallowCopy(input);
      ghosts->SetInputDataObject(copy);
    }
    else
    {
      ghosts->SetInputDataObject(vtkSmartPointer<vtkPolyData>::New());
    }
    ghosts->Update();
    this->GhostedPiece = ghosts->GetOutputDataObject(0);
  }
  this->GhostedPieceTime = this->GhostedPiece ? this->GhostedPiece->GetMTime() : 0;
  return 1;
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::UpdateRenderedData(vtkDataObject* data)
{
  vtkActor* device = static_cast<vtkToonLODActor*>(this->Actor)->GetDevice();
  if (data && !this->Painter->IsAttached(device))
  {
    device->SetMapper(this->Mapper);
    this->Painter->Attach(device);
  }
  if (data == this->RenderedData && (!data || data->GetMTime() == this->RenderedDataTime) &&
    this->GhostedPieceTime == this->UsedGhostedPieceTime)
  {
    return;
  }
  this->RenderedData = data;
  this->RenderedDataTime = data ? data->GetMTime() : 0;
  this->UsedGhostedPieceTime = this->GhostedPieceTime;

  this->HasDataBounds = DataBounds(data, this->DataBoundsModel);
  if (this->GhostedPiece)
  {
    this->TopologyFilter->SetInputDataObject(this->GhostedPiece);
  }
  else if (data)
  {
    this->TopologyFilter->SetInputDataObject(data);
  }
  else
  {
    this->TopologyFilter->SetInputDataObject(vtkSmartPointer<vtkPolyData>::New());
  }

  // One message per data change, on the first rank only: other ranks often hold empty
  // pieces of data that is not empty.
  const DataCounts counts = CountData(data);
  if (!IsFirstRank())
  {
    return;
  }
  if (counts.Points == 0)
  {
    vtkWarningMacro("Toon Surface: the data set is empty (no points); nothing to cel shade.");
  }
  else if (counts.SurfaceCells == 0)
  {
    vtkWarningMacro("Toon Surface: the data has no polygons ("
      << counts.Points << " points, " << counts.Cells
      << " vertex or line cells); it is drawn as Surface draws it, without bands or outline.");
  }
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::UpdateDistanceReference()
{
  // The one place distances are defined: measured to the centre of the rendered data's
  // bounds, placed as the actor places them (Translation, Scale, Orientation), in scene
  // sizes (that box's diagonal) unless WorldUnits. In parallel, the bounds of all ranks'
  // geometry (ReduceBounds()); where this process has none of its own (a client, which
  // renders the geometry delivered to it: all of it), the rendered data's.
  const bool global = this->GlobalDistances && this->HasGlobalBounds;
  if (global || this->HasDataBounds)
  {
    vtkNew<vtkMatrix4x4> matrix;
    this->Actor->GetMatrix(matrix);
    double world[6];
    TransformBounds(global ? this->GlobalBoundsModel : this->DataBoundsModel, matrix, world);
    this->Reference->SetBounds(world);
    this->SceneSize = Diagonal(world);
  }
  else
  {
    this->Reference->ClearBounds();
    this->SceneSize = 0.0;
  }
  if (this->WorldUnits)
  {
    this->Reference->SetUnitToWorld();
  }
  else
  {
    this->Reference->SetUnitToSceneSize();
  }
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::UpdateDistanceMappings()
{
  // K, near and far are in the reference's unit: the mappings take them as they are.
  vtkToonDistanceMapping* bands = this->Painter->GetBandMapping();
  for (vtkToonDistanceMapping* mapping : { bands, this->WidthMapping.Get() })
  {
    mapping->SetMode(this->BandMappingMode);
    mapping->SetNearDistance(this->BandNear);
    mapping->SetFarDistance(this->BandFar);
  }
  bands->SetK(this->BandK);
  if (this->FixedBands > 0)
  {
    bands->SetRange(this->FixedBands, this->FixedBands);
  }
  else
  {
    bands->SetRange(this->MinimumBands, std::max(this->MinimumBands, this->MaximumBands));
  }
  this->WidthMapping->SetK(this->OutlineWidthK);
  this->WidthMapping->SetRange(
    this->MinimumOutlineWidth, std::max(this->MinimumOutlineWidth, this->MaximumOutlineWidth));
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::UpdateOutline()
{
  if (this->Outline)
  {
    if (this->Renderer)
    {
      this->Renderer->RemoveActor(this->Outline);
    }
    this->Outline = nullptr;
  }
  this->Outline = vtkToonOutline::MakeOutline(this->OutlineKind);
  if (!this->Outline)
  {
    return;
  }
  this->Outline->SetShadedActor(this->Actor);
  this->Outline->SetTopologyInputConnection(
    this->TopologyFilter->GetOutputPort(vtkToonSurfaceFilter::TopologySurfacePort));
  this->Outline->SetWidthMapping(this->WidthMapping);
  this->Outline->SetDistanceReference(this->Reference);
  this->Outline->SetOutlineColor(this->OutlineColor);
  if (this->Renderer)
  {
    this->Renderer->AddActor(this->Outline);
  }
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::SetBandMappingMode(int mode)
{
  if (mode < vtkToonDistanceMapping::InverseDistance || mode > vtkToonDistanceMapping::Logarithmic)
  {
    vtkWarningMacro("Toon Surface: unknown band mapping "
      << mode << "; use 0 (K/d), 1 (linear) or 2 (log). The band mapping stays "
      << this->Painter->GetBandMapping()->GetModeAsString() << ".");
    return;
  }
  if (mode != this->BandMappingMode)
  {
    this->BandMappingMode = mode;
    this->Modified();
  }
}

namespace
{
constexpr const char* Owner = "Toon Surface";

bool CheckPositive(vtkObject* self, const char* name, double value)
{
  return toonparaview::CheckPositive(self, Owner, name, value);
}

template <typename T>
T Clamp(vtkObject* self, const char* name, T value, T low, T high)
{
  return toonparaview::Clamp(self, Owner, name, value, low, high);
}
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::SetBandK(double k)
{
  if (CheckPositive(this, "Band K", k) && k != this->BandK)
  {
    this->BandK = k;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::SetBandNear(double d)
{
  if (CheckPositive(this, "Band Near", d) && d != this->BandNear)
  {
    this->BandNear = d;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::SetBandFar(double d)
{
  if (CheckPositive(this, "Band Far", d) && d != this->BandFar)
  {
    this->BandFar = d;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::SetMinimumBands(int bands)
{
  this->MinimumBands = Clamp(this, "Minimum Bands", bands, LowestBands, HighestBands);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::SetMaximumBands(int bands)
{
  this->MaximumBands = Clamp(this, "Maximum Bands", bands, LowestBands, HighestBands);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::SetFixedBands(int bands)
{
  this->FixedBands = bands == 0 ? 0 : Clamp(this, "Fixed Bands", bands, 0, HighestBands);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::SetSpecularBands(int bands)
{
  this->Painter->SetSpecularBands(
    Clamp(this, "Specular Bands", bands, LowestSpecularBands, HighestSpecularBands));
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::SetQuantizeSpecular(int quantize)
{
  this->Painter->SetQuantizeSpecular(quantize != 0);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::SetSmoothTransitions(int smooth)
{
  this->Painter->SetSmoothTransitions(smooth != 0);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::SetOutlineKind(int kind)
{
  if (!vtkToonOutline::GetKindAsString(kind))
  {
    vtkWarningMacro("Toon Surface: unknown outline kind "
      << kind << "; use 0 (none), 1 (silhouette), 2 (hull) or 3 (screen). The outline stays "
      << vtkToonOutline::GetKindAsString(this->OutlineKind) << ".");
    return;
  }
  if (kind != this->OutlineKind)
  {
    this->OutlineKind = kind;
    this->WarnedAboutScreen = false;
    this->UpdateOutline();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::WarnIfScreenUnavailable()
{
  // The screen kind is a pass of the whole view, which only a Toon Render View installs
  // (vtkToonRenderView reads OutlineKind from its visible representations). Called in
  // REQUEST_UPDATE, which only a visible representation gets; one warning per kind change
  // or view change, on the first rank.
  if (this->OutlineKind != vtkToonOutline::Screen || !this->View ||
    vtkToonRenderView::SafeDownCast(this->View) || this->WarnedAboutScreen || !IsFirstRank())
  {
    return;
  }
  this->WarnedAboutScreen = true;
  vtkWarningMacro("Toon Surface: Outline Kind Screen is drawn by a Toon Render View (a "
                  "screen-space pass over the whole view); this view is a "
    << this->View->GetClassName()
    << ", so no outline is drawn. Show the data in a Toon Render View (proxy ToonRenderView)"
       " or pick Silhouette or Hull.");
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::SetOutlineWidthK(double k)
{
  if (CheckPositive(this, "Outline Width K", k) && k != this->OutlineWidthK)
  {
    this->OutlineWidthK = k;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::SetMinimumOutlineWidth(double width)
{
  this->MinimumOutlineWidth =
    Clamp(this, "Minimum Outline Width", width, LowestWidth, HighestWidth);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::SetMaximumOutlineWidth(double width)
{
  this->MaximumOutlineWidth =
    Clamp(this, "Maximum Outline Width", width, LowestWidth, HighestWidth);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::SetOutlineColor(double r, double g, double b)
{
  this->OutlineColor[0] = r;
  this->OutlineColor[1] = g;
  this->OutlineColor[2] = b;
  if (this->Outline)
  {
    this->Outline->SetOutlineColor(this->OutlineColor);
  }
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::SetWorldUnits(int worldUnits)
{
  this->WorldUnits = worldUnits != 0;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::SetGlobalDistances(int global)
{
  this->GlobalDistances = global != 0;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::SetGhostCellOutline(int ghosts)
{
  if (this->GhostCellOutline != (ghosts != 0))
  {
    this->GhostCellOutline = ghosts != 0;
    // The pipeline runs again (RequestUpdateExtent, RequestData) on all ranks.
    this->MarkModified();
  }
}

//------------------------------------------------------------------------------
double vtkToonSurfaceRepresentation::GetBandCount()
{
  vtkActor* device = static_cast<vtkToonLODActor*>(this->Actor)->GetDevice();
  return this->Renderer ? this->Painter->GetBandCount(device, this->Renderer) : -1.0;
}

//------------------------------------------------------------------------------
double vtkToonSurfaceRepresentation::GetOutlineWidth()
{
  const double width = this->Outline ? this->Outline->GetLastWidth(this->Renderer) : 0.0;
  return width > 0.0 ? width : 0.0;
}

//------------------------------------------------------------------------------
void vtkToonSurfaceRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BandMappingMode: " << this->BandMappingMode << "\n";
  os << indent << "BandK: " << this->BandK << "\n";
  os << indent << "BandNear: " << this->BandNear << "\n";
  os << indent << "BandFar: " << this->BandFar << "\n";
  os << indent << "MinimumBands: " << this->MinimumBands << "\n";
  os << indent << "MaximumBands: " << this->MaximumBands << "\n";
  os << indent << "FixedBands: " << this->FixedBands << "\n";
  os << indent << "OutlineKind: " << this->OutlineKind << "\n";
  os << indent << "OutlineWidthK: " << this->OutlineWidthK << "\n";
  os << indent << "MinimumOutlineWidth: " << this->MinimumOutlineWidth << "\n";
  os << indent << "MaximumOutlineWidth: " << this->MaximumOutlineWidth << "\n";
  os << indent << "OutlineColor: " << this->OutlineColor[0] << " " << this->OutlineColor[1]
     << " " << this->OutlineColor[2] << "\n";
  os << indent << "WorldUnits: " << this->WorldUnits << "\n";
  os << indent << "GlobalDistances: " << this->GlobalDistances << "\n";
  os << indent << "GhostCellOutline: " << this->GhostCellOutline << "\n";
  os << indent << "SceneSize: " << this->SceneSize << "\n";
}
