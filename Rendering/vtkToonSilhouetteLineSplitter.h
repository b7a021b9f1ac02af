// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonSilhouetteLineSplitter
 * @brief   vtkToonSilhouetteActor's split of its extractor's lines (private): the silhouette
 *          lines, with what their shift off the object needs, and all other lines.
 *
 * Input port 0: the lines of a vtkToonEdgeExtractor, whose cell array
 * vtkToonEdgeExtractor::GetEdgeKindArrayName() tells each line's kind (without it, no line
 * counts as a silhouette). Input port 1: the surface they were extracted from.
 *
 * Output port SilhouettePort: the SilhouetteEdge lines as segments of their own, each on two
 * points of its own (copies, so that a camera move uploads only these and each segment can
 * move on its own), with three point arrays of three components in the input's
 * coordinates:
 * - GetOtherEndArrayName(): the segment's other end.
 * - GetBeyondArrayName(): the next silhouette point past this end, where exactly two
 *   silhouette lines meet at it; where one, or three or more, do, the point itself.
 * - GetOutwardArrayName(): which side of the segment is outside the object: for each
 *   polygon on its edge, the unit vector square to the edge from the polygon's centre
 *   towards the edge, summed. At a silhouette both polygons on the edge lie on the object's
 *   side of it on screen, so this vector points away from the object on screen whatever
 *   the winding of the surface.
 *   Lines that carry the cell array vtkToonEdgeExtractor::GetOutwardArrayName() (smooth
 *   silhouettes, inside the polygons) give their own outward vector instead.
 * The vertex shader moves each segment square to itself on screen, to the outside, and
 * lengthens it where the silhouette turns so that neighbouring segments stay joined.
 *
 * Output port OtherPort: every other line, on the input lines' points, without arrays.
 *
 * An output without lines has no points, so that its mapper has nothing to upload.
 *
 * Lines that carry vtkToonCPUSilhouetteExtractor's edge-id cell array, on the surface's own
 * points, find their polygons in the surface's edge table (vtkToonTopologySurfaceFilter), so
 * no table of the splitter's own is built. For other lines the per-surface tables (the
 * polygons on each edge, their centres) are built only when the surface changes
 * (GetTableBuildCount()), never when only the lines do. Line points
 * are the surface's points with the same ids when the lines share the surface's vtkPoints
 * (as vtkToonPolyDataSilhouetteExtractor's do); otherwise each silhouette point is matched
 * to the nearest surface point.
 */
#ifndef vtkToonSilhouetteLineSplitter_h
#define vtkToonSilhouetteLineSplitter_h

#include "vtkPolyDataAlgorithm.h"

#include <memory> // For std::unique_ptr

class vtkToonSilhouetteLineSplitter : public vtkPolyDataAlgorithm
{
public:
  static vtkToonSilhouetteLineSplitter* New();
  vtkTypeMacro(vtkToonSilhouetteLineSplitter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The input ports.
  enum InputPorts
  {
    LinesPort = 0,
    SurfacePort = 1
  };

  /// The output ports.
  enum OutputPorts
  {
    SilhouettePort = 0,
    OtherPort = 1
  };

  ///@{
  /// The silhouette output's point arrays: "ToonSilhouetteOtherEnd", "ToonSilhouetteBeyond",
  /// "ToonSilhouetteOutward".
  static const char* GetOtherEndArrayName();
  static const char* GetBeyondArrayName();
  static const char* GetOutwardArrayName();
  ///@}

  /// How many times the per-surface tables were built.
  vtkGetMacro(TableBuildCount, int);

  /**
   * The split without the pipeline: `lines` on `surface` into `silhouettes` and `others`, the
   * outputs of SilhouettePort and OtherPort, as RequestData() makes them. Returns false, with
   * an error, when one is missing. vtkToonCPUSilhouetteStrategy calls it for every camera
   * change, where a pipeline update of this filter cost more than the split of a small surface.
   */
  bool Split(vtkPolyData* lines,
    vtkPolyData* surface,
    vtkPolyData* silhouettes,
    vtkPolyData* others);

protected:
  vtkToonSilhouetteLineSplitter();
  ~vtkToonSilhouetteLineSplitter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkToonSilhouetteLineSplitter(const vtkToonSilhouetteLineSplitter&) = delete;
  void operator=(const vtkToonSilhouetteLineSplitter&) = delete;

  void BuildTables(vtkPolyData* surface);

  int TableBuildCount = 0;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
