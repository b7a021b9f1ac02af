// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonTopologySurfaceFilter
 * @brief   Makes a topology surface (triangles, coincident points merged, no face copies) and
 *          attaches its edge table, built once, for every outline stage to read.
 *
 * The one place where ToonVTK's topology surfaces and their edge adjacency are made:
 * vtkToonSurfaceFilter's TopologySurfacePort ends with AddEdgeTable(), and the outline actors
 * run this filter on whatever they are given (the shaded actor's mapper input, or a topology
 * surface computed elsewhere).
 *
 * Input: vtkPolyData. Stages, in order:
 * - When the input already carries a current edge table (HasEdgeTable(): it was made by this
 *   filter or by vtkToonSurfaceFilter and its points and polygons were not changed since), it
 *   is a topology surface already: the output is a shallow copy of its points, polygons, point
 *   normals and field data, and nothing is computed.
 * - Otherwise the data arrays are dropped (the active point normals are kept when MergePoints
 *   is off, since they belong to a surface that was merged already), vertices and lines are
 *   dropped, polygons and strips are cut into triangles (vtkTriangleFilter, skipped when the
 *   input holds only triangles), coincident points are merged on exact coordinates when
 *   MergePoints is on (vtkStaticCleanPolyData, tolerance 0; degenerate triangles that this makes
 *   are dropped), coincident copies of a face are removed (vtkToonRemoveDuplicateFaces), and
 *   the edge table is built (AddEdgeTable()).
 *
 * The edge table: arrays in the output's field data, one tuple per edge (a pair of distinct
 * point ids used by at least one polygon), edges ordered by smaller point id, then larger:
 * - GetEdgePointsArrayName() (2 components): the smaller and the larger point id.
 * - GetEdgeFacesArrayName() (2 components): the "left" polygon, the last one in
 *   cell order that runs along the edge from the smaller point id to the larger, and the
 *   "right" polygon, the last that runs the other way; -1 where none (vtkPolyDataSilhouette's
 *   rule, so that silhouettes computed on this table match it). A polygon is numbered by its
 *   place among the polygons (GetPolys()), not by its cell id. For an edge of exactly two
 *   polygons that both run the same way (inconsistent winding) the first slot holds the later
 *   polygon, the second the earlier, and the OneWayEdge flag is set.
 *   The two id arrays have one type: vtkTypeInt32Array when the surface's numbers of points
 *   and of polygons are both below 2^31 (so every id, and -1, fits), else vtkIdTypeArray, as
 *   vtkCellArray chooses its 32- or 64-bit storage; HasEdgeTable() accepts either (and any
 *   array of 32-bit or vtkIdType values in one contiguous block, such as a vtkIntArray that a
 *   reader made of one). Read them with VisitEdgeIds() in C++, or as vtkDataArray.
 * - GetEdgeFlagsArrayName() (vtkUnsignedCharArray, 1 component): the number of distinct
 *   polygons on the edge in the bits of FaceCountMask (1, 2, or 3 for three or more), plus
 *   OneWayEdge, plus GhostEdge when every polygon on the edge is a ghost cell (flagged
 *   vtkDataSetAttributes::DUPLICATECELL in the surface's vtkGhostType cell array when the table
 *   was built; ghost polygons are counted and sit in the polygon slots like the others, so an
 *   edge between a real and a ghost polygon is an edge of two polygons). The outline stages
 *   read this bit for vtkToonEdgeExtractor's ghost-cell rule; a ghost array set or changed
 *   after the table was built needs AddEdgeTable() again.
 * - GetEdgeTableSourceArrayName() (vtkIdTypeArray, 3 values): the number of points, of
 *   polygons and of connectivity entries of the polygons the table describes, which
 *   HasEdgeTable() compares.
 * The table is built in time linear in the number of polygon corners (points bucketed by
 * smaller id, no tree), in parallel with vtkSMPTools.
 *
 * Empty input, or input without polygons, gives an output without polygons and an empty edge
 * table, with no error.
 */
#ifndef vtkToonTopologySurfaceFilter_h
#define vtkToonTopologySurfaceFilter_h

#include "ToonVTKFiltersToonModule.h" // For export macro
#include "vtkAOSDataArrayTemplate.h" // For VisitEdgeIds()
#include "vtkPolyDataAlgorithm.h"

class vtkDataArray;
class vtkUnsignedCharArray;

class TOONVTKFILTERSTOON_EXPORT vtkToonTopologySurfaceFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkToonTopologySurfaceFilter* New();
  vtkTypeMacro(vtkToonTopologySurfaceFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Bits of the edge flags array.
  enum EdgeFlags
  {
    FaceCountMask = 3,
    OneWayEdge = 4,
    GhostEdge = 8
  };

  ///@{
  /**
   * Whether coincident points are merged on exact coordinates. Default on. Turn it off for
   * input whose points are merged already (a topology surface computed elsewhere), which then
   * keeps its point normals.
   */
  vtkSetMacro(MergePoints, bool);
  vtkGetMacro(MergePoints, bool);
  vtkBooleanMacro(MergePoints, bool);
  ///@}

  ///@{
  /// The names of the edge table's field data arrays (see the class description).
  static const char* GetEdgePointsArrayName();
  static const char* GetEdgeFacesArrayName();
  static const char* GetEdgeFlagsArrayName();
  static const char* GetEdgeTableSourceArrayName();
  ///@}

  /**
   * Builds the edge table of surface's polygons and stores it in surface's field data,
   * replacing an earlier one. Counted by GetEdgeTableBuildCount(). The id arrays are 32-bit
   * when the surface's ids fit (see the class description); wideIds makes them vtkIdTypeArray
   * whatever the sizes, with the same values (tests compare the two).
   */
  static void AddEdgeTable(vtkPolyData* surface, bool wideIds = false);

  /**
   * Whether surface carries an edge table that describes its current polygons (the counts of
   * the source array match, and the point and polygon arrays hold values of one id type).
   */
  static bool HasEdgeTable(vtkPolyData* surface);

  ///@{
  /**
   * The edge table's arrays, nullptr when surface has no current table. The point and polygon
   * arrays are vtkTypeInt32Array or vtkIdTypeArray (see the class description).
   */
  static vtkDataArray* GetEdgePoints(vtkPolyData* surface);
  static vtkDataArray* GetEdgeFaces(vtkPolyData* surface);
  static vtkUnsignedCharArray* GetEdgeFlags(vtkPolyData* surface);
  ///@}

#ifndef __VTK_WRAP__
  ///@{
  /**
   * Calls functor(pointIds, faceIds) with the edge table's point and polygon arrays as
   * pointers to their values, 2 per edge, of their stored type: `const vtkTypeInt32*` or
   * `const vtkIdType*` (write the functor as a generic lambda), in the manner of
   * vtkCellArray::Visit. Returns whether there is a table to read; without one the functor is
   * not called. The second form takes the arrays that GetEdgePoints() and GetEdgeFaces() gave,
   * for a caller that keeps them.
   */
  template <typename Functor>
  static bool VisitEdgeIds(vtkPolyData* surface, Functor&& functor)
  {
    return VisitEdgeIds(GetEdgePoints(surface), GetEdgeFaces(surface), functor);
  }
  template <typename Functor>
  static bool VisitEdgeIds(vtkDataArray* edgePoints, vtkDataArray* edgeFaces, Functor&& functor)
  {
    return VisitEdgeIdsAs<vtkTypeInt32>(edgePoints, edgeFaces, functor) ||
      VisitEdgeIdsAs<vtkIdType>(edgePoints, edgeFaces, functor);
  }
  ///@}
#endif

  /**
   * How many edge tables AddEdgeTable() built in this process, in all: a test reads it to
   * show that a camera move, or a second outline on one surface, builds none.
   */
  static int GetEdgeTableBuildCount();

protected:
  vtkToonTopologySurfaceFilter();
  ~vtkToonTopologySurfaceFilter() override;

  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  bool MergePoints = true;

private:
#ifndef __VTK_WRAP__
  // VisitEdgeIds() for one stored id type: false when the arrays do not both hold Id values.
  template <typename Id, typename Functor>
  static bool VisitEdgeIdsAs(vtkDataArray* edgePoints, vtkDataArray* edgeFaces, Functor& functor)
  {
    auto* points = vtkAOSDataArrayTemplate<Id>::FastDownCast(edgePoints);
    auto* faces = vtkAOSDataArrayTemplate<Id>::FastDownCast(edgeFaces);
    if (!points || !faces)
    {
      return false;
    }
    functor(static_cast<const Id*>(points->GetPointer(0)),
      static_cast<const Id*>(faces->GetPointer(0)));
    return true;
  }
#endif

  vtkToonTopologySurfaceFilter(const vtkToonTopologySurfaceFilter&) = delete;
  void operator=(const vtkToonTopologySurfaceFilter&) = delete;
};

#endif
