// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkToonSurfaceKernels.h
 * @brief   Fast equivalents of the VTK filter stages that vtkToonSurfaceFilter runs on
 *          triangle meshes, each giving what the VTK stage gives.
 *
 * Private to ToonVTK's Filters module (not installed). Each function states which VTK 9.1
 * filter, with which settings, it stands for; Filters/Testing/Cxx/TestToonSurfaceKernels.cxx
 * compares them with that filter. They read and write the cell arrays directly (64-bit
 * storage; other storage is converted first) and run in parallel (vtkSMPTools) where the
 * work allows.
 *
 * - Triangulate(): vtkTriangleFilter on a surface of polygons only, in parallel.
 * - IsCleanAlready(): whether vtkStaticCleanPolyData with tolerance 0 would give the surface
 *   back unchanged (no two points at the same coordinates, every point used, no triangle
 *   with a repeated point), so that the merge can be skipped.
 * - OrientConsistently(): the winding of vtkPolyDataNormals with ConsistencyOn (and
 *   AutoOrientNormals, FlipNormals off, NonManifoldTraversal on): the same polygons turn,
 *   copied only when some do.
 * - MarkDuplicateTriangles(): vtkToonRemoveDuplicateFaces::MarkDuplicates() on triangles.
 * - PolygonNormals(): vtkPolyDataNormals' polygon normals.
 * - AveragedNormals(): vtkPolyDataNormals' point normals without splitting.
 * - WeightNormalsByAngle(): the angle-weighted point normals of vtkToonSurfaceFilter.
 */
#ifndef vtkToonSurfaceKernels_h
#define vtkToonSurfaceKernels_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <vector>

class vtkCellArray;
class vtkFloatArray;
class vtkPoints;
class vtkPolyData;

namespace vtkToonSurfaceKernels
{
/**
 * The polygons that use each point, in increasing polygon id, as vtkPolyData::BuildLinks()
 * lists them (a polygon that uses a point twice is listed twice).
 */
struct PointPolygons
{
  std::vector<vtkIdType> Offsets; // polygons of point p: Polygons[Offsets[p], Offsets[p + 1])
  std::vector<vtkIdType> Polygons;
  void Build(vtkCellArray* polys, vtkIdType numberOfPoints);
};

/**
 * polys with 64-bit storage: polys itself when it has it, a converted copy otherwise.
 */
vtkSmartPointer<vtkCellArray> With64BitStorage(vtkCellArray* polys);

/**
 * vtkTriangleFilter of surface, which must hold polygons only (no vertices, lines or strips):
 * the same triangles in the same order, with the same cell data. Returns nullptr when the
 * surface holds other cells.
 */
vtkSmartPointer<vtkPolyData> Triangulate(vtkPolyData* surface);

/**
 * Whether vtkStaticCleanPolyData with an absolute tolerance of 0 would give triangles back as
 * they are: triangles holds triangles only, no two of its points have the same coordinates,
 * every point is used and no triangle uses a point twice.
 */
bool IsCleanAlready(vtkPolyData* triangles);

/**
 * polys turned as vtkPolyDataNormals turns them with ConsistencyOn, AutoOrientNormalsOff,
 * FlipNormalsOff and NonManifoldTraversalOn: waves from the lowest-numbered unvisited polygon
 * to its edge neighbours, each neighbour turned to run against the edge it was reached
 * through. Returns polys itself (with 64-bit storage, see With64BitStorage()) when no polygon
 * turns, a turned copy otherwise; polys is not changed. links are polys' links.
 */
vtkSmartPointer<vtkCellArray> OrientConsistently(vtkCellArray* polys, const PointPolygons& links);

/**
 * vtkToonRemoveDuplicateFaces::MarkDuplicates() for a surface of triangles, read from its
 * links instead of a hash of all faces: duplicate[t] is set when an earlier triangle uses the
 * same three points. Returns how many are marked, or -1 (nothing marked) when polys holds
 * other polygons than triangles.
 */
vtkIdType MarkDuplicateTriangles(vtkCellArray* polys,
  const PointPolygons& links,
  std::vector<unsigned char>& duplicate);

/**
 * vtkPolyDataNormals' polygon normals of polys on points (vtkPolygon::ComputeNormal(), as
 * float): three per polygon.
 */
std::vector<float> PolygonNormals(vtkPoints* points, vtkCellArray* polys);

/**
 * The point normals that vtkPolyDataNormals with SplittingOff gives polys on points: the sum
 * of the incident polygons' unit normals, normalised ("Normals", float). polygonNormals, when
 * given, are PolygonNormals(points, polys).
 */
vtkSmartPointer<vtkFloatArray> AveragedNormals(vtkPoints* points,
  vtkCellArray* polys,
  const PointPolygons& links,
  const std::vector<float>* polygonNormals = nullptr);

/**
 * What vtkPolyDataNormals with ConsistencyOff, AutoOrientNormalsOff, ComputeCellNormalsOff
 * and the given Splitting and FeatureAngle gives surface (polygons only): the same points,
 * split points appended in the same order, the same polygons, point data copied to the split
 * points, cell data passed, and the averaged point normals ("Normals", float), weighted by
 * angle as WeightNormalsByAngle() weighs them when angleWeighted is set. nullptr when surface
 * holds other cells. links, when given, are surface's polygons' links (built otherwise), and
 * polygonNormals, when given, are PolygonNormals() of surface (computed otherwise). Where no
 * point splits, the output shares surface's points and polygons.
 */
vtkSmartPointer<vtkPolyData> SplitNormals(vtkPolyData* surface,
  bool splitting,
  double featureAngle,
  bool angleWeighted,
  const PointPolygons* links = nullptr,
  const std::vector<float>* polygonNormals = nullptr);

/**
 * Replaces the point normals of triangles by the sum of the incident triangles' unit normals,
 * each weighted by the triangle's angle at that point; a point that only triangles without
 * area use keeps its normal. See vtkToonSurfaceFilter::AngleWeightedNormals. links, when
 * given, are the triangles' links (built otherwise).
 */
void WeightNormalsByAngle(vtkPolyData* triangles, const PointPolygons* links = nullptr);
}

#endif
