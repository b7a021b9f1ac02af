// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ToonRenderLayout.h"

#include "ToonRenderError.h"
#include "ToonRenderOptionValues.h"
#include "ToonRenderOptions.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace toonrender
{
namespace
{
/// The camera's unit view direction, and the up and right directions square to it.
void CameraBasis(vtkCamera* camera, double forward[3], double up[3], double right[3])
{
  camera->GetDirectionOfProjection(forward);
  camera->GetViewUp(up);
  vtkMath::Cross(forward, up, right);
  vtkMath::Normalize(right);
  vtkMath::Cross(right, forward, up);
}

// Layout of several inputs: the farthest eye it looks for, in scene sizes, and the largest
// angle from the view direction an input is put at.
constexpr double MaximumEyeDistance = 1000.0;
constexpr double MaximumLayoutAngle = 1.2; // radians, about 70 degrees
// Framing: the share of the picture left free on each side, and how many points of each
// actor the framing looks at (a sample, for large surfaces).
constexpr double FrameMargin = 0.06;
constexpr vtkIdType FramePointsPerActor = 20000;
}

//------------------------------------------------------------------------------
Layout::Layout(const Options& options, vtkRenderer* renderer, double sceneSize)
  : Opts(options)
  , Renderer(renderer)
  , SceneSize(sceneSize)
{
}

//------------------------------------------------------------------------------
void Layout::Add(vtkActor* actor, vtkPolyData* surface)
{
  this->Pieces.push_back(Piece{ actor, surface, { 0.0, 0.0, 0.0 } });
}

//------------------------------------------------------------------------------
void Layout::Apply()
{
  const Options& o = this->Opts;
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  if (o.HasPosition)
  {
    camera->SetPosition(o.Position.data());
    camera->SetFocalPoint(o.FocalPoint.data());
    if (camera->GetDistance() <= 0.0 ||
      vtkMath::Distance2BetweenPoints(o.Position.data(), o.FocalPoint.data()) == 0.0)
    {
      throw Error("--position and --focal-point are the same point", Error::Usage);
    }
  }
  else
  {
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetPosition(0.0, 0.0, 1.0);
  }
  double up[3] = { o.ViewUp[0], o.ViewUp[1], o.ViewUp[2] };
  double direction[3];
  camera->GetDirectionOfProjection(direction);
  double side[3];
  vtkMath::Cross(direction, up, side);
  if (vtkMath::Norm(up) == 0.0 || vtkMath::Norm(side) < 1e-6 * vtkMath::Norm(up))
  {
    throw Error(
      "--view-up " + Show(o.ViewUp) + " is zero or along the view direction", Error::Usage);
  }
  camera->SetViewUp(up);
  camera->OrthogonalizeViewUp();
  camera->Azimuth(o.Azimuth);
  camera->Elevation(o.Elevation);
  camera->OrthogonalizeViewUp();

  this->LayOut();
  camera->Zoom(o.Zoom);
  this->Renderer->ResetCameraClippingRange();
}

//------------------------------------------------------------------------------
std::vector<double> Layout::Angles(double firstDepth, double& left, double& right) const
{
  // Input i lies DepthStep scene sizes deeper than input i - 1, and to its right by SideStep
  // times the sum of their apparent half-widths, seen from the eye at their nearest depth.
  std::vector<double> angles;
  double lastHalf = 0.0;
  for (std::size_t i = 0; i < this->Pieces.size(); ++i)
  {
    const Piece& item = this->Pieces[i];
    const double depth =
      firstDepth + static_cast<double>(i) * this->Opts.DepthStep * this->SceneSize;
    const double half =
      std::atan(item.HalfExtent[0] / std::max(depth - item.HalfExtent[2], 1e-6 * depth));
    angles.push_back(i == 0 ? 0.0 : angles.back() + this->Opts.SideStep * (lastHalf + half));
    left = i == 0 ? -half : std::min(left, angles.back() - half);
    right = i == 0 ? half : std::max(right, angles.back() + half);
    lastHalf = half;
  }
  return angles;
}

//------------------------------------------------------------------------------
void Layout::MeasureExtents(const double right[3], const double up[3], const double forward[3])
{
  const double* axes[3] = { right, up, forward };
  for (auto& item : this->Pieces)
  {
    vtkPolyData* surface = item.Surface;
    const double* center = surface->GetCenter();
    vtkPoints* points = surface->GetPoints();
    const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
    const vtkIdType stride = std::max<vtkIdType>(1, n / FramePointsPerActor);
    for (int a = 0; a < 3; ++a)
    {
      item.HalfExtent[a] = 0.0;
    }
    const double scale = item.Actor->GetScale()[0];
    for (vtkIdType i = 0; i < n; i += stride)
    {
      double p[3];
      points->GetPoint(i, p);
      vtkMath::Subtract(p, center, p);
      vtkMath::MultiplyScalar(p, scale);
      for (int a = 0; a < 3; ++a)
      {
        item.HalfExtent[a] = std::max(item.HalfExtent[a], std::abs(vtkMath::Dot(p, axes[a])));
      }
    }
  }
}

//------------------------------------------------------------------------------
void Layout::LayOut()
{
  const Options& o = this->Opts;
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  if (this->Pieces.size() == 1)
  {
    if (!o.HasPosition)
    {
      this->Frame();
    }
    return;
  }
  double forward[3], up[3], right[3];
  CameraBasis(camera, forward, up, right);
  // Unless told to keep them, every input is scaled about its centre to the size of the
  // largest, so that near and far show the same object size at different depths.
  for (auto& item : this->Pieces)
  {
    vtkPolyData* surface = item.Surface;
    const double size = surface->GetLength();
    item.Actor->SetOrigin(surface->GetCenter());
    item.Actor->SetScale(o.KeepSizes || !(size > 0.0) ? 1.0 : this->SceneSize / size);
  }
  const double* firstCenter = this->Pieces.front().Actor->GetCenter();
  this->MeasureExtents(right, up, forward);

  // Where the eye is, seen from it the first input's depth, angle to the right and height.
  double eye[3];
  double firstDepth, firstAngle, height;
  double left = 0.0, rightmost = 0.0;
  std::vector<double> angles;
  if (o.HasPosition)
  {
    camera->GetPosition(eye);
    double toFirst[3];
    vtkMath::Subtract(firstCenter, eye, toFirst);
    firstDepth = std::max(vtkMath::Dot(toFirst, forward), 1e-3 * this->SceneSize);
    firstAngle = std::atan(vtkMath::Dot(toFirst, right) / firstDepth);
    height = vtkMath::Dot(toFirst, up) / firstDepth;
    angles = this->Angles(firstDepth, left, rightmost);
  }
  else
  {
    // The nearest eye from which the row of inputs fits the view: the row's angular width
    // shrinks as the eye moves back, so bisect on the first input's depth.
    const double halfY = vtkMath::RadiansFromDegrees(camera->GetViewAngle() / 2.0);
    const double halfX = std::atan(std::tan(halfY) * static_cast<double>(o.Width) / o.Height);
    const auto fits = [&](double depth)
    {
      double l = 0.0, r = 0.0;
      this->Angles(depth, l, r);
      const double* half = this->Pieces.front().HalfExtent;
      return r - l <= 2.0 * halfX * (1.0 - FrameMargin) &&
        std::atan(half[1] / std::max(depth - half[2], 1e-6 * depth)) <= halfY * (1.0 - FrameMargin);
    };
    double nearDepth = 0.5 * this->SceneSize;
    double farDepth = MaximumEyeDistance * this->SceneSize;
    for (int step = 0; step < 60; ++step)
    {
      const double middle = (nearDepth + farDepth) / 2.0;
      (fits(middle) ? farDepth : nearDepth) = middle;
    }
    firstDepth = farDepth;
    angles = this->Angles(firstDepth, left, rightmost);
    firstAngle = -(left + rightmost) / 2.0; // centres the row on the picture
    height = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      eye[c] = firstCenter[c] - firstDepth * (forward[c] + std::tan(firstAngle) * right[c]);
    }
  }

  for (std::size_t i = 1; i < this->Pieces.size(); ++i)
  {
    vtkActor* actor = this->Pieces[i].Actor;
    const double depth = firstDepth + static_cast<double>(i) * o.DepthStep * this->SceneSize;
    const double across = std::tan(std::min(firstAngle + angles[i], MaximumLayoutAngle));
    const double* center = actor->GetCenter();
    const double* position = actor->GetPosition();
    double offset[3];
    for (int c = 0; c < 3; ++c)
    {
      // The data's centre is the actor's centre less its position (the scale is about it).
      offset[c] = eye[c] + depth * (forward[c] + height * up[c] + across * right[c]) -
        (center[c] - position[c]);
    }
    actor->SetPosition(offset);
  }
  if (!o.HasPosition)
  {
    // Start the framing from the eye the row was laid out for.
    camera->SetPosition(eye);
    camera->SetFocalPoint(eye[0] + forward[0] * firstDepth,
      eye[1] + forward[1] * firstDepth,
      eye[2] + forward[2] * firstDepth);
    this->Frame();
  }
}

//------------------------------------------------------------------------------
void Layout::Frame()
{
  // Moves the camera, keeping its direction, to the nearest place from which every point of
  // every actor lies inside the view with a margin. For each side of the view frustum, the
  // plane through the outermost point with that side's slope fixes one line the camera must
  // lie on; two opposite sides fix the camera's offset across the view and its depth.
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  double forward[3], up[3], right[3];
  CameraBasis(camera, forward, up, right);
  const double aspect = static_cast<double>(this->Opts.Width) / this->Opts.Height;
  const double slopeY =
    std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle() / 2.0)) * (1.0 - FrameMargin);
  const double slopes[2] = { slopeY * aspect, slopeY };
  const double* axes[2] = { right, up };
  double lowest[2] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::max() };
  double highest[2] = { std::numeric_limits<double>::lowest(),
    std::numeric_limits<double>::lowest() };
  double nearest = std::numeric_limits<double>::max();
  double farthest = std::numeric_limits<double>::lowest();
  for (const auto& item : this->Pieces)
  {
    vtkPoints* points = item.Surface->GetPoints();
    vtkMatrix4x4* matrix = item.Actor->GetMatrix(); // its position and scale
    const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
    const vtkIdType stride = std::max<vtkIdType>(1, n / FramePointsPerActor);
    for (vtkIdType i = 0; i < n; i += stride)
    {
      double q[4] = { 0.0, 0.0, 0.0, 1.0 };
      points->GetPoint(i, q);
      double p[4];
      matrix->MultiplyPoint(q, p);
      const double depth = vtkMath::Dot(p, forward);
      nearest = std::min(nearest, depth);
      farthest = std::max(farthest, depth);
      for (int a = 0; a < 2; ++a)
      {
        const double across = vtkMath::Dot(p, axes[a]);
        highest[a] = std::max(highest[a], across - slopes[a] * depth);
        lowest[a] = std::min(lowest[a], across + slopes[a] * depth);
      }
    }
  }
  if (nearest > farthest)
  {
    this->Renderer->ResetCamera();
    return;
  }
  double offset[2];
  double depth = std::numeric_limits<double>::max();
  for (int a = 0; a < 2; ++a)
  {
    offset[a] = (highest[a] + lowest[a]) / 2.0;
    depth = std::min(depth, (lowest[a] - highest[a]) / (2.0 * slopes[a]));
  }
  const double focalDepth = (nearest + farthest) / 2.0;
  double position[3], focal[3];
  for (int c = 0; c < 3; ++c)
  {
    const double across = offset[0] * right[c] + offset[1] * up[c];
    position[c] = across + depth * forward[c];
    focal[c] = across + focalDepth * forward[c];
  }
  camera->SetPosition(position);
  camera->SetFocalPoint(focal);
  camera->SetViewUp(up);
}
}
