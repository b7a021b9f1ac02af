// ToonVTK: inverted-hull outline declarations (vtkToonHullActor).
// Inserted into the vertex shader of the hull's vtkOpenGLPolyDataMapper.

// Normal averaged over all triangles at the vertex, in model coordinates: the same for
// every triangle at a hard edge, so that the extruded hull has no crack there.
in vec3 toonHullNormalMC;
// How far the hull reaches beyond the surface, in pixels, for this draw.
uniform float toonHullThickness;
// The size of the viewport in pixels.
uniform vec2 toonHullViewport;
// Normalized-device depth added to the hull, so that where the inside of an open surface
// shows, the surface is drawn over its own hull.
uniform float toonHullDepthOffset;
