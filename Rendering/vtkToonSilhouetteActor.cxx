#include "vtkToonSilhouetteActor.h"

#include "vtkAlgorithmOutput.h"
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

vtkStandardNewMacro(vtkToonSilhouetteActor);

struct vtkToonSilhouetteActor::Internals
{
  vtkSmartPointer<vtkToonEdgeExtractor> Extractor;
  vtkNew<vtkPolyDataMapper> LineMapper;
};

//------------------------------------------------------------------------------
vtkToonSilhouetteActor::vtkToonSilhouetteActor()
  : Internal(new Internals)
{
  this->Internal->Extractor = vtkSmartPointer<vtkToonPolyDataSilhouetteExtractor>::New();
  vtkPolyDataMapper* mapper = this->Internal->LineMapper;
  mapper->SetInputConnection(this->Internal->Extractor->GetOutputPort());
  mapper->ScalarVisibilityOff();
  this->SetMapper(mapper);
  this->InitializeOutlineProperty();
  // Makes VTK apply the line mapper's coincident-topology offset (see the class notes).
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
    this->Internal->LineMapper->SetInputConnection(extractor->GetOutputPort());
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkPolyData* vtkToonSilhouetteActor::GetLines()
{
  return this->Internal->Extractor->GetOutput();
}

//------------------------------------------------------------------------------
bool vtkToonSilhouetteActor::PrepareDraw(vtkRenderer* renderer, vtkCamera* camera, double width)
{
  vtkToonEdgeExtractor* extractor = this->Internal->Extractor;
  extractor->SetInputConnection(this->GetTopologyPort());
  extractor->SetCamera(camera);
  extractor->SetProp3D(this->GetShadedActor());

  // Net offset: none from the slope, CoincidentLineOffset units towards the camera,
  // whatever the process-wide line offset is.
  double globalFactor, globalUnits;
  vtkMapper::GetResolveCoincidentTopologyLineOffsetParameters(globalFactor, globalUnits);
  double factor, units;
  vtkPolyDataMapper* mapper = this->Internal->LineMapper;
  mapper->GetRelativeCoincidentTopologyLineOffsetParameters(factor, units);
  const double wantFactor = -globalFactor;
  const double wantUnits = -globalUnits - this->CoincidentLineOffset;
  if (factor != wantFactor || units != wantUnits)
  {
    mapper->SetRelativeCoincidentTopologyLineOffsetParameters(wantFactor, wantUnits);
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
}
