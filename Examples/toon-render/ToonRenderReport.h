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
 */
#ifndef ToonRenderReport_h
#define ToonRenderReport_h

#include <ostream>

namespace toonrender
{
struct Options;
class Scene;

void WriteJsonReport(std::ostream& out,
  const Options& options,
  const Scene& scene,
  bool wroteOutput);
}

#endif
