// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkToonImageSurface.h
 * @brief   vtkToonSurfaceFilter's two surfaces of a 3D image, computed directly from its grid.
 *
 * Private to ToonVTK's Filters module (not installed). An image's outer surface is the six
 * faces of a known grid, so nothing needs to be searched for: Extract() writes the points,
 * triangles and normals that vtkToonSurfaceFilter's general path (vtkDataSetSurfaceFilter,
 * triangulation, exact merging, consistent winding, normals) gives the same image, in the same
 * order:
 * - the shading surface: vtkDataSetSurfaceFilter's points (each face its own grid of points,
 *   faces in the order x min, x max, y min, y max, z min, z max), each quad cut into the two
 *   triangles vtkPolygon's ear cut makes of a rectangle (the same corners and winding; which
 *   corner a triangle lists first, which rounding decides in the ear cut, can differ), wound
 *   outwards in index space, every
 *   point normal its face's normal (split at the box's edges whatever the feature angle, since
 *   a face is flat and its edges are right angles);
 * - the topology surface: each grid point of the boundary once, numbered in the order of its
 *   first appearance on the shading surface (what exact merging keeps), the same triangles,
 *   and point normals averaged over the incident triangles, summed in triangle order.
 * Point data is copied from the image's points, cell data from the image cell under each quad,
 * keeping the arrays' types. Filters/Testing/Cxx/TestToonSurfaceFilterFastPaths compares both
 * surfaces with the general path's.
 */
#ifndef vtkToonImageSurface_h
#define vtkToonImageSurface_h

class vtkImageData;
class vtkPolyData;

namespace vtkToonImageSurface
{
/**
 * Whether Extract() handles image: a vtkImageData or vtkStructuredPoints (not a vtkUniformGrid,
 * which may blank cells) of at least 2 points along each axis, with no ghost arrays and no
 * point normals of its own.
 */
bool CanExtract(vtkImageData* image);

/**
 * Fills shading and topology with the image's surfaces (see the file's documentation); the
 * shading surface gets its face normals when computeNormals is set and no normals otherwise.
 * Returns false, leaving both as they were, when CanExtract() says no.
 */
bool Extract(vtkImageData* image, bool computeNormals, vtkPolyData* shading, vtkPolyData* topology);
}

#endif
