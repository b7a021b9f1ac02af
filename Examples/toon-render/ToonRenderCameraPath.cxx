// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ToonRenderCameraPath.h"

#include "ToonRenderOptions.h"

#include "vtkCamera.h"
#include "vtkMath.h"
#include "vtkRenderer.h"

#include <cmath>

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
    // The same factor every frame: each frame changes the picture's scale as much as the
    // last (a linear ramp from 1 to 5 changes it by 14% in the first frame, 3% in the last).
    const double distance = dolly[0] * std::pow(dolly[1] / dolly[0], t) * this->DistanceUnit;
    double direction[3];
    camera->GetDirectionOfProjection(direction);
    const double* focal = camera->GetFocalPoint();
    camera->SetPosition(focal[0] - distance * direction[0],
      focal[1] - distance * direction[1],
      focal[2] - distance * direction[2]);
    if (this->Opts.DollyZoom)
    {
      // The view angle that shows the focal plane as large as the start camera does.
      const double half = vtkMath::RadiansFromDegrees(this->Start->GetViewAngle() / 2.0);
      const double angle = 2.0 * std::atan(std::tan(half) * this->Start->GetDistance() / distance);
      camera->SetViewAngle(vtkMath::DegreesFromRadians(angle));
    }
  }
  this->Renderer->ResetCameraClippingRange();
}
}
