/**
 * toonrender::WriteJsonReport: the --report json output, one JSON object on stdout:
 *
 * @code
 * { "output": "toon.png", "width": 800, "height": 600,
 *   "shading": "toon", "outline": "silhouette",
 *   "sceneSize": 8.2, "distanceUnit": 8.2,
 *   "bandMapping": { "mode": "kd", "k": 164, "near": 20.5, "far": 65.6, "min": 2, "max": 8 },
 *   "widthMapping": { ... the same keys, in pixels ... },
 *   "camera": { "position": [...], "focalPoint": [...], "viewUp": [...], "viewAngle": 30 },
 *   "actors": [ { "name": "a.vtp", "file": "a.vtp", "dataType": "vtkPolyData",
 *                 "points": 482, "triangles": 960, "distance": 23.1,
 *                 "relativeDistance": 2.8, "bands": 7, "lineWidth": 3.5,
 *                 "screenBox": [x0, y0, x1, y1] }, ... ] }
 * @endcode
 *
 * Distances and mapping values are in world units; relativeDistance is the distance in the
 * unit the options use (scene sizes, or world units with --world-units). "bands" is null
 * with --plain and "lineWidth" null without an outline; "file" is null for the built-in
 * scene, "output" null for an --interactive run without -o. screenBox is the rectangle of
 * the actor's bounds in the picture, in pixels, y up from the bottom row.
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
