// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * toonrender::CameraPath: where the camera is in each frame of a --frames run.
 *
 * The path starts from the camera the layout set up (ToonRenderLayout.h). Frame k of N
 * (k = 0 to N - 1) is at t = k / (N - 1) along it: the camera is turned by t times --orbit
 * degrees about the view-up axis through the focal point, and with --dolly FROM,TO moved
 * along its view direction to FROM (TO / FROM)^t distance units (scene sizes, or world
 * units with --world-units) from the focal point, the distance changing by the same factor
 * every frame; with --dolly-zoom the view angle changes
 * with the distance so that the focal plane keeps the size it has on the start camera's
 * picture (Hitchcock's dolly zoom). The first frame is the start, the last the
 * end: --orbit 360 shows the first picture twice (--orbit 348 with 30 frames loops).
 * A single frame is the layout's camera.
 */
#ifndef ToonRenderCameraPath_h
#define ToonRenderCameraPath_h

#include "vtkCamera.h" // For vtkNew<vtkCamera>
#include "vtkNew.h"

class vtkRenderer;

namespace toonrender
{
struct Options;

class CameraPath
{
public:
  /// Remembers the renderer's camera as the start of the path.
  CameraPath(const Options& options, vtkRenderer* renderer, double distanceUnit);

  int GetFrameCount() const;

  /// Puts the renderer's camera where frame `frame` sees the scene from.
  void MoveTo(int frame);

private:
  const Options& Opts;
  vtkRenderer* Renderer;
  double DistanceUnit;
  vtkNew<vtkCamera> Start;
};
}

#endif
