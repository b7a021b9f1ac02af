#include "ToonRenderCameraPath.h"

#include "ToonRenderOptions.h"

#include "vtkCamera.h"
#include "vtkRenderer.h"

namespace toonrender
{
//------------------------------------------------------------------------------
CameraPath::CameraPath(const Options& options, vtkRenderer* renderer, double distanceUnit)
  : Opts(options)
  , Renderer(renderer)
  , DistanceUnit(distanceUnit)
{
  this->Start->DeepCopy(renderer->GetActiveCamera());
}

//------------------------------------------------------------------------------
int CameraPath::GetFrameCount() const
{
  return this->Opts.Frames;
}

//------------------------------------------------------------------------------
void CameraPath::MoveTo(int frame)
{
  const int last = this->GetFrameCount() - 1;
  const double t = last > 0 ? static_cast<double>(frame) / last : 0.0;
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  camera->DeepCopy(this->Start);
  camera->Azimuth(t * this->Opts.Orbit);
  camera->OrthogonalizeViewUp();
  if (this->Opts.HasDolly)
  {
    const double* dolly = this->Opts.Dolly.data();
    const double distance = (dolly[0] + t * (dolly[1] - dolly[0])) * this->DistanceUnit;
    double direction[3];
    camera->GetDirectionOfProjection(direction);
    const double* focal = camera->GetFocalPoint();
    camera->SetPosition(focal[0] - distance * direction[0],
      focal[1] - distance * direction[1],
      focal[2] - distance * direction[2]);
  }
  this->Renderer->ResetCameraClippingRange();
}
}
