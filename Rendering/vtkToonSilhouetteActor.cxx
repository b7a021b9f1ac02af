#include "vtkToonSilhouetteActor.h"

#include "vtkAlgorithmOutput.h"
#include "vtkDataObject.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkToonLineWidthProperty.h"
#include "vtkToonPolyDataSilhouetteExtractor.h"
#include "vtkToonSilhouetteLineSplitter.h"
#include "vtkToonSilhouettePass.h"

#include <utility>

vtkStandardNewMacro(vtkToonSilhouetteActor);

struct vtkToonSilhouetteActor::Internals
{
  vtkSmartPointer<vtkToonEdgeExtractor> Extractor;
  vtkNew<vtkToonSilhouetteLineSplitter> Splitter;
  // The actor's own mapper: the silhouette lines, moved off the object by the pass.
  vtkNew<vtkPolyDataMapper> SilhouetteMapper;
  // Every other line, where the extractor put it.
  vtkNew<vtkPolyDataMapper> EdgeMapper;
  vtkNew<vtkToonSilhouettePass> Pass;
};

//------------------------------------------------------------------------------
vtkToonSilhouetteActor::vtkToonSilhouetteActor()
  : Internal(new Internals)
{
  Internals& internal = *this->Internal;
  internal.Extractor = vtkSmartPointer<vtkToonPolyDataSilhouetteExtractor>::New();
  internal.Splitter->SetInputConnection(
    vtkToonSilhouetteLineSplitter::LinesPort, internal.Extractor->GetOutputPort());
  internal.SilhouetteMapper->SetInputConnection(
    internal.Splitter->GetOutputPort(vtkToonSilhouetteLineSplitter::SilhouettePort));
  // What the shift reads, as vertex attributes of the silhouette lines.
  const std::pair<const char*, const char*> attributes[] = {
    { vtkToonSilhouettePass::GetOtherEndAttributeName(),
      vtkToonSilhouetteLineSplitter::GetOtherEndArrayName() },
    { vtkToonSilhouettePass::GetBeyondAttributeName(),
      vtkToonSilhouetteLineSplitter::GetBeyondArrayName() },
    { vtkToonSilhouettePass::GetOutwardAttributeName(),
      vtkToonSilhouetteLineSplitter::GetOutwardArrayName() },
  };
  for (const auto& attribute : attributes)
  {
    internal.SilhouetteMapper->MapDataArrayToVertexAttribute(
      attribute.first, attribute.second, vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
  }
  internal.EdgeMapper->SetInputConnection(
    internal.Splitter->GetOutputPort(vtkToonSilhouetteLineSplitter::OtherPort));
  for (vtkPolyDataMapper* mapper : { internal.SilhouetteMapper.Get(), internal.EdgeMapper.Get() })
  {
    mapper->ScalarVisibilityOff();
  }
  this->SetMapper(internal.SilhouetteMapper);
  internal.Pass->Mapper = internal.SilhouetteMapper;
  internal.Pass->InstallOn(this);

  this->InitializeOutlineProperty();
  // Makes VTK apply the line mappers' coincident-topology offset (see the class notes).
  this->GetProperty()->SetRepresentationToSurface();
  this->GetProperty()->EdgeVisibilityOn();
}

//------------------------------------------------------------------------------
vtkToonSilhouetteActor::~vtkToonSilhouetteActor() = default;

//------------------------------------------------------------------------------
vtkProperty* vtkToonSilhouetteActor::MakeProperty()
{
  return vtkToonLineWidthProperty::New();
}

//------------------------------------------------------------------------------
vtkToonEdgeExtractor* vtkToonSilhouetteActor::GetEdgeExtractor()
{
  return this->Internal->Extractor;
}

//------------------------------------------------------------------------------
void vtkToonSilhouetteActor::SetEdgeExtractor(vtkToonEdgeExtractor* extractor)
{
  if (!extractor)
  {
    vtkErrorMacro("SetEdgeExtractor: a silhouette actor needs an extractor; nullptr refused.");
    return;
  }
  if (extractor != this->Internal->Extractor)
  {
    this->Internal->Extractor = extractor;
    this->Internal->Splitter->SetInputConnection(
      vtkToonSilhouetteLineSplitter::LinesPort, extractor->GetOutputPort());
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkPolyData* vtkToonSilhouetteActor::GetLines()
{
  return this->Internal->Extractor->GetOutput();
}

//------------------------------------------------------------------------------
vtkPolyData* vtkToonSilhouetteActor::GetSilhouetteLines()
{
  return this->Internal->Splitter->GetOutput(vtkToonSilhouetteLineSplitter::SilhouettePort);
}

//------------------------------------------------------------------------------
int vtkToonSilhouetteActor::GetShaderBuildCount() const
{
  return this->Internal->Pass->GetShaderBuildCount();
}

//------------------------------------------------------------------------------
void vtkToonSilhouetteActor::Render(vtkRenderer* renderer, vtkMapper* mapper)
{
  this->Superclass::Render(renderer, mapper);
  if (mapper == this->Internal->SilhouetteMapper)
  {
    this->Superclass::Render(renderer, this->Internal->EdgeMapper);
  }
}

//------------------------------------------------------------------------------
void vtkToonSilhouetteActor::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Superclass::ReleaseGraphicsResources(window);
  this->Internal->EdgeMapper->ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
bool vtkToonSilhouetteActor::PrepareDraw(vtkRenderer* renderer, vtkCamera* camera, double width)
{
  Internals& internal = *this->Internal;
  int size[2], origin[2];
  renderer->GetTiledSizeAndOrigin(&size[0], &size[1], &origin[0], &origin[1]);
  if (size[0] <= 0 || size[1] <= 0)
  {
    return false;
  }
  vtkToonEdgeExtractor* extractor = internal.Extractor;
  extractor->SetInputConnection(this->GetTopologyPort());
  extractor->SetCamera(camera);
  extractor->SetProp3D(this->GetShadedActor());
  internal.Splitter->SetInputConnection(
    vtkToonSilhouetteLineSplitter::SurfacePort, this->GetTopologyPort());
  internal.Pass->Width = static_cast<float>(width);
  internal.Pass->Viewport[0] = static_cast<float>(size[0]);
  internal.Pass->Viewport[1] = static_cast<float>(size[1]);

  // Net offset: none from the slope, CoincidentLineOffset units towards the camera,
  // whatever the process-wide line offset is.
  double globalFactor, globalUnits;
  vtkMapper::GetResolveCoincidentTopologyLineOffsetParameters(globalFactor, globalUnits);
  const double wantFactor = -globalFactor;
  const double wantUnits = -globalUnits - this->CoincidentLineOffset;
  for (vtkPolyDataMapper* mapper : { internal.SilhouetteMapper.Get(), internal.EdgeMapper.Get() })
  {
    double factor, units;
    mapper->GetRelativeCoincidentTopologyLineOffsetParameters(factor, units);
    if (factor != wantFactor || units != wantUnits)
    {
      mapper->SetRelativeCoincidentTopologyLineOffsetParameters(wantFactor, wantUnits);
    }
  }

  vtkProperty* property = this->GetProperty();
  if (auto* lineProperty = vtkToonLineWidthProperty::SafeDownCast(property))
  {
    auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
    const float hardware = window ? window->GetMaximumHardwareLineWidth() : 1.0f;
    lineProperty->SetDrawLineWidth(static_cast<float>(width), hardware);
  }
  else if (property->GetLineWidth() != static_cast<float>(width))
  {
    // A property set by the user: the width still follows, at the cost of a rebuild.
    property->SetLineWidth(static_cast<float>(width));
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkToonSilhouetteActor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "EdgeExtractor: " << this->Internal->Extractor->GetClassName() << "\n";
  os << indent << "CoincidentLineOffset: " << this->CoincidentLineOffset << "\n";
  os << indent << "ShaderBuildCount: " << this->GetShaderBuildCount() << "\n";
}
