// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonEdgeExtractor
 * @brief   Abstract stage that turns a surface and a view into the line segments of its outline.
 *
 * vtkToonSilhouetteActor draws whatever its edge extractor produces. The extractor is
 * a stage of its own so that a faster CPU or GPU extraction can replace the default one
 * (vtkToonCPUSilhouetteExtractor; vtkToonPolyDataSilhouetteExtractor is the reference it is
 * tested against) without anything else changing. Every
 * implementation follows the contract below.
 *
 * Input (port 0): a vtkPolyData whose polygons share their points: an edge used by two
 * polygons is one pair of point ids, not two pairs of coincident points. (A surface whose
 * points were split for shading must be merged first; vtkToonSilhouetteActor does that, or
 * reads vtkToonSurfaceFilter's topology surface.) Only polygons are read; vertices, lines
 * and triangle strips are ignored, so strips must be triangulated first. Polygons may be
 * degenerate (zero area) or meet three or more at an edge.
 *
 * View: GetCamera() in world coordinates and GetProp3D(), whose matrix maps the input's
 * coordinates to world coordinates (no prop: the identity). Neither is reference counted;
 * the extractor forgets one that is deleted. Perspective cameras look from their position,
 * parallel ones along their direction of projection. GetMTime() includes the camera's
 * modification time and the time the prop matrix's value last changed while silhouettes
 * are on (the value, not the matrix's MTime, which VTK bumps for a property change), so a pipeline
 * update after a camera move runs the extraction again, and one without a camera move does not.
 * SetCamera() and SetProp3D() do not call Modified(): GetSettingsMTime() leaves the view
 * out, so that vtkToonSilhouetteActor can tell, per renderer, whether lines extracted for
 * one camera are still current after another renderer set its own.
 *
 * Output: a vtkPolyData holding only line cells of two points, one per edge, never the same
 * edge twice. Its points are in the input's coordinates (an implementation may share the
 * input's vtkPoints). Each run makes its output's cell arrays anew rather than changing
 * those of an earlier output in place: vtkToonSilhouetteActor keeps a shallow copy of the
 * output per renderer. The cell array named GetEdgeKindArrayName() (vtkUnsignedCharArray,
 * one component) tells each line's EdgeKinds value; an edge that is both a silhouette and a
 * crease is a SilhouetteEdge. Which edges:
 * - SilhouetteEdge (when Silhouettes is on and a camera is set): an edge between two
 *   non-degenerate polygons of which one faces the viewer and the other faces away;
 * - CreaseEdge (when Creases is on): an edge between exactly two non-degenerate polygons
 *   whose normals differ by more than FeatureAngle;
 * - BorderEdge (when Borders is on): an edge used by exactly one polygon;
 * - NonManifoldEdge (when Creases is on): an edge used by three or more polygons.
 * Without a camera, only the view-independent kinds are produced, with no error. Empty
 * input, or input without polygons, gives an empty output, with no error.
 *
 * Ghost cells (a piece of distributed data with a layer of its neighbours' cells, flagged
 * vtkDataSetAttributes::DUPLICATECELL in the input's vtkGhostType cell array): an edge whose
 * polygons are all ghosts gives no line of any kind (the outer edge of the ghost layer is
 * where the piece was cut, not a border, and the neighbour draws what lies in its cells); an
 * edge between a real and a ghost polygon is classified as above, as an edge of two polygons,
 * so a piece boundary gets a line only where the whole data has one there.
 *
 * A SilhouetteEdge line need not be a mesh edge: an extractor may draw the silhouette of the
 * smooth surface the mesh stands for, inside its polygons, on points of the output's own
 * (vtkToonCPUSilhouetteExtractor::SmoothSilhouettesOn()). Such an output then carries the cell
 * array GetOutwardArrayName() (3 components, float or double): for each silhouette line, a
 * vector in the input's coordinates whose direction on screen points away from the object. A
 * silhouette line without it is given the outward side of the polygons on its mesh edge.
 *
 * vtkToonSilhouetteActor reads the kind array: it draws SilhouetteEdge lines moved off the
 * object, by half their width, and the others where they are. An extractor whose output
 * lacks the array gets all its lines drawn where they are.
 */
#ifndef vtkToonEdgeExtractor_h
#define vtkToonEdgeExtractor_h

#include "ToonVTKRenderingToonModule.h" // For export macro
#include "vtkMatrix4x4.h"               // For vtkMatrix4x4
#include "vtkNew.h"                     // For vtkNew
#include "vtkPolyDataAlgorithm.h"
#include "vtkTimeStamp.h"   // For vtkTimeStamp
#include "vtkWeakPointer.h" // For vtkWeakPointer

class vtkCamera;
class vtkProp3D;

class TOONVTKRENDERINGTOON_EXPORT vtkToonEdgeExtractor : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkToonEdgeExtractor, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// What a line of the output is; stored per line in the GetEdgeKindArrayName() array.
  enum EdgeKinds
  {
    SilhouetteEdge = 0,
    CreaseEdge = 1,
    BorderEdge = 2,
    NonManifoldEdge = 3
  };

  /// "ToonEdgeKind": the output's cell array of EdgeKinds values.
  static const char* GetEdgeKindArrayName();

  /// "ToonOutward": the output's optional cell array of outward vectors (see above).
  static const char* GetOutwardArrayName();

  /// "Silhouette", "Crease", "Border", "NonManifold"; nullptr for any other value.
  static const char* GetEdgeKindAsString(int kind);

  /// The range of FeatureAngle, in degrees.
  static constexpr double MinimumFeatureAngle = 0.0;
  static constexpr double MaximumFeatureAngle = 180.0;

  ///@{
  /**
   * The camera whose view the silhouette is computed for. Default none. Not reference
   * counted. vtkToonSilhouetteActor sets it to the active camera of the renderer it is
   * drawn in, before each draw.
   */
  void SetCamera(vtkCamera* camera);
  vtkCamera* GetCamera();
  ///@}

  ///@{
  /**
   * The prop whose matrix places the input in the world. Default none (identity). Not
   * reference counted. vtkToonSilhouetteActor sets it to its shaded actor.
   */
  void SetProp3D(vtkProp3D* prop);
  vtkProp3D* GetProp3D();
  ///@}

  ///@{
  /**
   * Which edges are extracted; see the class description. All on by default.
   */
  vtkSetMacro(Silhouettes, bool);
  vtkGetMacro(Silhouettes, bool);
  vtkBooleanMacro(Silhouettes, bool);
  vtkSetMacro(Creases, bool);
  vtkGetMacro(Creases, bool);
  vtkBooleanMacro(Creases, bool);
  vtkSetMacro(Borders, bool);
  vtkGetMacro(Borders, bool);
  vtkBooleanMacro(Borders, bool);
  ///@}

  ///@{
  /**
   * The angle in degrees between two polygons' normals above which their shared edge is a
   * crease. Default 30, the angle at which vtkToonSurfaceFilter splits shading normals, so
   * that every edge shaded hard gets a line. Clamped to [MinimumFeatureAngle,
   * MaximumFeatureAngle].
   */
  vtkSetClampMacro(FeatureAngle, double, MinimumFeatureAngle, MaximumFeatureAngle);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  /**
   * The extractor's own modification time, and while Silhouettes is on also its camera's
   * and the last change of its prop matrix's value, and the time the camera or the prop was last
   * replaced.
   */
  vtkMTimeType GetMTime() override;

  /**
   * The modification time of everything but the view: the settings and the input
   * connection, not SetCamera() or SetProp3D(), which do not call Modified(). An outline
   * drawn in several renderers compares it to decide whether one renderer's lines are still
   * current after another renderer's camera was set. A subclass with settings held in
   * other objects overrides it to include them.
   */
  virtual vtkMTimeType GetSettingsMTime();

protected:
  vtkToonEdgeExtractor() = default;
  ~vtkToonEdgeExtractor() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  vtkWeakPointer<vtkCamera> Camera;
  vtkWeakPointer<vtkProp3D> Prop3D;
  // When the camera or the prop was last replaced.
  vtkTimeStamp ViewTime;
  // The prop matrix as GetMTime() last saw it, and when its value last changed.
  vtkNew<vtkMatrix4x4> SeenMatrix;
  vtkTimeStamp MatrixTime;
  bool Silhouettes = true;
  bool Creases = true;
  bool Borders = true;
  double FeatureAngle = 30.0;

private:
  vtkToonEdgeExtractor(const vtkToonEdgeExtractor&) = delete;
  void operator=(const vtkToonEdgeExtractor&) = delete;
};

#endif
