// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * toonrender::WriteJsonReport: the --report json output, one JSON object on stdout:
 *
 * @code
 * { "output": "toon.png", "width": 800, "height": 480,
 *   "shading": "toon", "outline": "silhouette",
 *   "sceneSize": 8.2, "distanceUnit": 8.2,
 *   "bandMapping": { "mode": "kd", "k": 86, "near": 12.3, "far": 36.9, "min": 2, "max": 8 },
 *   "widthMapping": { ... the same keys, in pixels ... },
 *   "camera": { "position": [...], "focalPoint": [...], "viewUp": [...], "viewAngle": 30 },
 *   "actors": [
 *     { "name": "a.vtp", "file": "a.vtp", "dataType": "vtkPolyData",
 *       "colorArray": "point:Elevation", "points": 482, "triangles": 960, "scale": 1,
 *       "distance": 10.8, "relativeDistance": 1.3, "bands": 8, "lineWidth": 3.8,
 *       "screenBox": [x0, y0, x1, y1] },
 *     ... ] }
 * @endcode
 *
 * Distances and mapping values are in world units; relativeDistance is the distance in the
 * unit the options use (scene sizes, or world units with --world-units). "bands" is null
 * with --plain, "lineWidth" null without an outline, "colorArray" null for the solid
 * colour, "file" null for the built-in scene, and "output" null for an --interactive run
 * without -o. "scale" is the actor's scale (several inputs are scaled to one size).
 * screenBox is the rectangle of the actor's bounds in the picture, in pixels, y up from the
 * bottom row.
 *
 * A run of several frames (--frames) adds "frames": one object per frame, in order, with the
 * file it was written to (null for a movie), its camera and, for each actor, what changes
 * along a camera path:
 *
 * @code
 *   "frames": [
 *     { "frame": 0, "file": "frame-0000.png", "camera": { ... },
 *       "actors": [ { "name": "a.vtp", "distance": 10.8, "relativeDistance": 1.3,
 *                     "bands": 8, "lineWidth": 3.8, "screenBox": [...] }, ... ] },
 *     ... ]
 * @endcode
 *
 * The keys above "frames" are those of the first frame.
 */
#ifndef ToonRenderReport_h
#define ToonRenderReport_h

#include "ToonRenderScene.h"

#include <ostream>
#include <string>
#include <vector>

namespace toonrender
{
struct Options;

/// What one frame showed: its file, its camera and its actors.
struct FrameState
{
  std::string File; // empty: a movie frame, or a window without -o
  double Position[3];
  double FocalPoint[3];
  double ViewUp[3];
  double ViewAngle;
  std::vector<ActorState> Actors;
};

/// The frame the scene's renderer last drew; call while its window exists.
FrameState CaptureFrame(const Scene& scene, const std::string& file);

/// `frames` holds at least one frame.
void WriteJsonReport(std::ostream& out,
  const Options& options,
  const Scene& scene,
  const std::vector<FrameState>& frames,
  bool wroteOutput);
}

#endif
