// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonSurfaceFilter
 * @brief   Turns any data set or composite of data sets into a shading surface and a topology
 *          surface of triangles.
 *
 * The filter is the entry point of the toon pipeline: whatever the data, it produces the two
 * polygonal surfaces that the rendering side needs.
 *
 * Input: any vtkDataSet (poly data, unstructured, structured and rectilinear grids, image data)
 * or a composite data set (vtkMultiBlockDataSet, vtkPartitionedDataSet,
 * vtkPartitionedDataSetCollection, ...). Each leaf data set is processed on its own: its outer
 * surface is extracted (vtkDataSetSurfaceFilter; poly data is used as it is), polygons and strips
 * are cut into triangles (vtkTriangleFilter), and the leaves' results are appended into one
 * vtkPolyData per output. For composite input, an int cell array "BlockId" holds the leaf's
 * index: its position in a depth-first walk over all leaves of the tree, empty leaves counted,
 * so the ids do not change when one block is empty.
 *
 * A 3D image (vtkImageData or vtkStructuredPoints of at least 2 points along each axis, with
 * no ghost arrays and no point normals of its own) is not searched for its surface: both
 * outputs are computed from its grid, the same points in the same order, triangles, arrays
 * and normals as the steps above give it (vtkDataSetSurfaceFilter's six faces, each with its
 * own points, so that the box's edges and corners are sharp at any FeatureAngle), in a
 * fraction of the time. AutoOrientNormals takes the general path.
 *
 * Vertices and lines are not surfaces. A leaf that has polygons, strips, 2D or 3D cells loses
 * its vertex and line cells (the curves and corners of a finite-element export), and the points
 * that only they used, in both outputs. A leaf with nothing but vertices and lines keeps them,
 * so points-only and lines-only data pass through (they get no normals).
 *
 * Grids of several dimensions (vtkUnstructuredGrid holding 3D cells and 2D cells, as a
 * mesher's export holds volume cells and the triangles of their boundaries):
 * - A 2D cell with the same points as a face of exactly one 3D cell (in any order or winding)
 *   is that boundary face: the face appears once, with the 3D cell's points and winding (so its
 *   triangulation is the one the grid without the 2D cell gets) and the 2D cell's cell data,
 *   since boundary-condition arrays live there. Arrays that only the 3D cells carry meaningful
 *   values for (a material id) read the 2D cell's value on such faces. When several 2D cells
 *   lie on one face, the first one's data is taken.
 * - A 2D cell on a face that two or more 3D cells share (an interface stored between two
 *   material regions) is interior and is left out: it is not a surface.
 * - A 2D cell that is a face of no 3D cell (a shell, a baffle, a surface-only part) is kept as
 *   a surface.
 * - Nonlinear cells: a nonlinear 2D cell on a nonlinear boundary face is left out and the 3D
 *   cell's face, tessellated by vtkDataSetSurfaceFilter, keeps the 3D cell's data.
 * A grid of one dimension takes vtkDataSetSurfaceFilter's path alone and costs nothing more.
 *
 * Coincident copies of one face that remain after merging (two 2D cells on one face, poly data
 * that holds a surface twice) become one, the first copy with its cell data, in both outputs
 * (vtkToonRemoveDuplicateFaces::MarkDuplicates()), so that no edge is used by a face and its
 * copy: an edge of the topology surface used by three or more faces has three distinct faces.
 *
 * Output port 0 (ShadingSurfacePort), the shading surface: the triangles with point normals
 * from vtkPolyDataNormals, split at FeatureAngle when Splitting is on, so hard edges stay hard.
 * Each triangle takes the winding the topology surface gives it (oriented once, on the merged
 * mesh, where consistency can spread across triangles that share no points), also when
 * ComputeNormals is off, so both outputs agree on which side is out. Cell normals are not
 * computed.
 *
 * Output port 1 (TopologySurfacePort), the topology surface: the same triangles with
 * coincident points merged (exact coordinates, tolerance 0), so that a seam where the input or
 * the shading surface split its points is not a border, and with point normals averaged over
 * all incident triangles (no splitting), stored as the active point normals. Silhouette and
 * outline extraction read this one. It always gets these averaged normals, whatever
 * ComputeNormals says, because silhouettes need normals that are continuous across seams.
 * Its field data carries the edge table that vtkToonTopologySurfaceFilter::AddEdgeTable()
 * builds (each edge's points and polygons, and how many polygons share it), so that the
 * outline stages downstream read one adjacency instead of building their own.
 *
 * Point and cell data arrays of the input pass to both outputs. On the topology surface a
 * merged point keeps the data of one of the points it replaces. For composite input only the
 * arrays that every non-empty leaf has survive the append (vtkAppendPolyData keeps the common
 * arrays).
 *
 * Empty input gives two empty outputs and no error. Input that is neither a data set nor a
 * composite data set (a vtkTable, a graph, ...) is refused with an error naming its type, and so
 * is a missing input. Non-data-set leaves inside a composite are skipped with a warning.
 */
#ifndef vtkToonSurfaceFilter_h
#define vtkToonSurfaceFilter_h

#include "ToonVTKFiltersToonModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class vtkDataSet;

class TOONVTKFILTERSTOON_EXPORT vtkToonSurfaceFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkToonSurfaceFilter* New();
  vtkTypeMacro(vtkToonSurfaceFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The output ports, for GetOutputPort(vtkToonSurfaceFilter::TopologySurfacePort).
   */
  enum OutputPorts
  {
    ShadingSurfacePort = 0,
    TopologySurfacePort = 1
  };

  /**
   * The range of FeatureAngle, in degrees.
   */
  static constexpr double MinimumFeatureAngle = 0.0;
  static constexpr double MaximumFeatureAngle = 180.0;

  ///@{
  /**
   * The angle in degrees between two triangles' normals above which their shared edge is sharp
   * and the shading surface's normals are split there. Used only when Splitting is on.
   * Default 30, clamped to [MinimumFeatureAngle, MaximumFeatureAngle] = [0, 180].
   */
  vtkSetClampMacro(FeatureAngle, double, MinimumFeatureAngle, MaximumFeatureAngle);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /**
   * Whether the shading surface's normals are split at sharp edges (see FeatureAngle), which
   * keeps hard-surface models faceted there. Default on.
   */
  vtkSetMacro(Splitting, vtkTypeBool);
  vtkGetMacro(Splitting, vtkTypeBool);
  vtkBooleanMacro(Splitting, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Whether the shading surface gets point normals computed from its triangles. When off, the
   * shading surface carries whatever point data the input has, its normals included (none if
   * the input has none). Does not affect the topology surface. Default on.
   */
  vtkSetMacro(ComputeNormals, vtkTypeBool);
  vtkGetMacro(ComputeNormals, vtkTypeBool);
  vtkBooleanMacro(ComputeNormals, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Whether computed normals are turned to point out of the surface
   * (vtkPolyDataNormals::AutoOrientNormals). Only meaningful for closed manifold surfaces, so
   * default off: the input's winding, made consistent, decides the side.
   */
  vtkSetMacro(AutoOrientNormals, vtkTypeBool);
  vtkGetMacro(AutoOrientNormals, vtkTypeBool);
  vtkBooleanMacro(AutoOrientNormals, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Whether each triangle adds to the shading surface's point normals in proportion to its
   * angle at the point (on) or counts once, as vtkPolyDataNormals has it (off). Angle weights
   * make a normal independent of how polygons were cut into triangles: on a coarse mesh of
   * quads (the sides of wedges and hexahedra) a point shared by both halves of a quad no longer
   * leans towards that quad, which bends band boundaries into zig-zags along the diagonals.
   * The splitting at FeatureAngle is the same either way. Used only when ComputeNormals is on;
   * the topology surface's averaged normals are not affected. Default on.
   */
  vtkSetMacro(AngleWeightedNormals, vtkTypeBool);
  vtkGetMacro(AngleWeightedNormals, vtkTypeBool);
  vtkBooleanMacro(AngleWeightedNormals, vtkTypeBool);
  ///@}

  ///@{
  /**
   * The two outputs: GetOutput(ShadingSurfacePort) and GetOutput(TopologySurfacePort).
   */
  vtkPolyData* GetShadingSurface();
  vtkPolyData* GetTopologySurface();
  ///@}

protected:
  vtkToonSurfaceFilter();
  ~vtkToonSurfaceFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  /**
   * Surfaces of one data set: fills shading and topology, which stay empty for an empty
   * data set.
   */
  void ProcessLeaf(vtkDataSet* input, vtkPolyData* shading, vtkPolyData* topology);

  double FeatureAngle = 30.0;
  vtkTypeBool Splitting = 1;
  vtkTypeBool ComputeNormals = 1;
  vtkTypeBool AutoOrientNormals = 0;
  vtkTypeBool AngleWeightedNormals = 1;

  /**
   * Whether the stages that vtkToonSurfaceKernels does faster than VTK's filters (and with
   * the same result) use them. Off only in the tests that compare both ways.
   */
  bool UseFastPaths = true;

  /**
   * How many data sets took the direct image path (vtkToonImageSurface), for the tests that
   * compare it with the general path.
   */
  int DirectImageSurfaces = 0;

private:
  vtkToonSurfaceFilter(const vtkToonSurfaceFilter&) = delete;
  void operator=(const vtkToonSurfaceFilter&) = delete;
};

#endif
