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
 * - GetEdgePointsArrayName() (vtkIdTypeArray, 2 components): the smaller and the larger point
 *   id.
 * - GetEdgeFacesArrayName() (vtkIdTypeArray, 2 components): the "left" polygon, the last one in
 *   cell order that runs along the edge from the smaller point id to the larger, and the
 *   "right" polygon, the last that runs the other way; -1 where none (vtkPolyDataSilhouette's
 *   rule, so that silhouettes computed on this table match it). A polygon is numbered by its
 *   place among the polygons (GetPolys()), not by its cell id. For an edge of exactly two
 *   polygons that both run the same way (inconsistent winding) the first slot holds the later
 *   polygon, the second the earlier, and the OneWayEdge flag is set.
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
#include "vtkPolyDataAlgorithm.h"

class vtkIdTypeArray;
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
   * replacing an earlier one. Counted by GetEdgeTableBuildCount().
   */
  static void AddEdgeTable(vtkPolyData* surface);

  /**
   * Whether surface carries an edge table that describes its current polygons (the counts of
   * the source array match).
   */
  static bool HasEdgeTable(vtkPolyData* surface);

  ///@{
  /// The edge table's arrays, nullptr when surface has no current table.
  static vtkIdTypeArray* GetEdgePoints(vtkPolyData* surface);
  static vtkIdTypeArray* GetEdgeFaces(vtkPolyData* surface);
  static vtkUnsignedCharArray* GetEdgeFlags(vtkPolyData* surface);
  ///@}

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
  vtkToonTopologySurfaceFilter(const vtkToonTopologySurfaceFilter&) = delete;
  void operator=(const vtkToonTopologySurfaceFilter&) = delete;
};

#endif
