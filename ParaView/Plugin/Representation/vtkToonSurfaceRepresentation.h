// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonSurfaceRepresentation
 * @brief   ParaView's "Toon Surface": the Surface representation, cel shaded, with an outline.
 *
 * Everything "Surface" does is kept (this is a vtkGeometryRepresentationWithFaces, and the
 * proxy shares SurfaceRepresentation's properties): colouring by point or cell arrays through
 * ParaView's colour maps, opacity, block colours, selection, LOD while interacting. On top:
 *
 * - a vtkDistanceBinnedToonPainter on the actor: the light is clamped into N bands, N from the
 *   distance between the camera and the centre of the actor's bounds, through the band
 *   mapping (BandMappingMode: K / d, linear or logarithmic; BandK, BandNear, BandFar;
 *   clamped to [MinimumBands, MaximumBands]), or FixedBands bands whatever the distance;
 *   SpecularBands levels of highlight; SmoothTransitions blends neighbouring band counts;
 * - an outline actor (OutlineKind: vtkToonOutline::Silhouette, Hull, or None for no outline)
 *   whose width in pixels follows its own mapping (OutlineWidthK with the band mapping's mode,
 *   near and far; clamped to [MinimumOutlineWidth, MaximumOutlineWidth]), in OutlineColor.
 *   Its surface is port 1 (TopologySurfacePort) of a vtkToonSurfaceFilter run on the geometry
 *   delivered to this process for rendering (the mapper's input), so the outline follows
 *   exactly what is drawn. ParaView's own geometry, with its block structure, is what the
 *   actor draws; the ToonVTK filter only feeds the outline.
 *
 * Distances: painter and outline share one vtkToonDistanceReference, whose bounds are the
 * rendered data's bounds placed by the actor's matrix: every distance is measured to their
 * centre, in scene sizes (their diagonal) unless WorldUnits is on, so BandK, BandNear, BandFar
 * and OutlineWidthK look the same on data in millimetres and in kilometres (toon-render's
 * rule).
 *
 * In parallel (pvbatch, pvserver on MPI ranks; each rank draws its piece, IceT composites):
 * - the bounds are those of the whole data, reduced over all ranks, so every piece gets the
 *   bands and line width that the whole data gets on one rank (GlobalDistances, default on);
 * - one layer of ghost cells is requested, made where the source gives none
 *   (vtkGhostCellsGenerator), and the outline is computed on the piece with its ghost cells
 *   (GhostCellOutline, default on): the edge extractor draws no line on ghost cells and
 *   classifies an edge between a real and a ghost cell as in the whole data, so a piece
 *   boundary gets no border or silhouette line where the whole data has none, and the hull's
 *   normals agree across it. ParaView's geometry, the drawn surface, is left as "Surface"
 *   makes it (its normals are the data's, or flat).
 * Both switches are advanced properties, there to show what they prevent.
 *
 * GetBandCount() (for the view's camera now), GetOutlineWidth() (of the last draw) and
 * GetSceneSize() are exposed by the proxy as information properties.
 *
 * Degenerate data: an empty data set, or one with points and lines only, is drawn as
 * "Surface" draws it (no bands where VTK does not light, an empty outline), with one warning
 * per data change naming what is missing. Out-of-range settings are clamped with a warning.
 */
#ifndef vtkToonSurfaceRepresentation_h
#define vtkToonSurfaceRepresentation_h

#include "ToonVTKParaViewToonModule.h" // For export macro
#include "vtkGeometryRepresentationWithFaces.h"
#include "vtkNew.h"          // For vtkNew
#include "vtkSmartPointer.h" // For vtkSmartPointer
#include "vtkWeakPointer.h"  // For vtkWeakPointer

class vtkDistanceBinnedToonPainter;
class vtkRenderer;
class vtkToonDistanceMapping;
class vtkToonDistanceReference;
class vtkToonOutlineActor;
class vtkToonSurfaceFilter;
class vtkView;

class TOONVTKPARAVIEWTOON_EXPORT vtkToonSurfaceRepresentation
  : public vtkGeometryRepresentationWithFaces
{
public:
  static vtkToonSurfaceRepresentation* New();
  vtkTypeMacro(vtkToonSurfaceRepresentation, vtkGeometryRepresentationWithFaces);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  int ProcessViewRequest(vtkInformationRequestKey* request_type,
    vtkInformation* inInfo,
    vtkInformation* outInfo) override;

  ///@{
  /**
   * The band mapping's mode: vtkToonDistanceMapping::InverseDistance (0, K / d, the default),
   * Linear (1) or Logarithmic (2). The outline width uses the same mode. Other values are
   * refused with a warning that lists the valid ones.
   */
  void SetBandMappingMode(int mode);
  int GetBandMappingMode() const { return this->BandMappingMode; }
  ///@}

  ///@{
  /**
   * K of K / d (default 10.5: 8 bands up to 1.3 scene sizes away, 2 beyond 4.2), and the
   * distances where linear and log give MaximumBands (BandNear, default 1.5) and
   * MinimumBands (BandFar, default 4.5). In scene sizes, or world units with WorldUnits.
   * Must be positive; other values are refused with a warning.
   */
  void SetBandK(double k);
  void SetBandNear(double d);
  void SetBandFar(double d);
  ///@}

  ///@{
  /**
   * The band count's range, 1 to 64 (defaults 2 and 8), and a fixed count that overrides the
   * mapping (default 0: from the distance).
   */
  void SetMinimumBands(int bands);
  void SetMaximumBands(int bands);
  void SetFixedBands(int bands);
  ///@}

  ///@{
  /**
   * The painter's highlight: SpecularBands levels (1 to 16, default 1: a hard spot), or
   * VTK's smooth highlight with QuantizeSpecular off; and its SmoothTransitions (default
   * off). The highlight shows where the surface has Specular above 0 (Properties >
   * Lighting).
   */
  void SetSpecularBands(int bands);
  void SetQuantizeSpecular(int quantize);
  void SetSmoothTransitions(int smooth);
  ///@}

  ///@{
  /**
   * The outline: vtkToonOutline::Silhouette (1, the default), Hull (2), Screen (3) or None
   * (0); other values are refused with a warning. Screen draws no actor: it asks the view
   * for its screen-space outline pass, which a vtkToonRenderView ("Toon Render View")
   * installs while a visible representation asks for it. That pass inks everything visible
   * in the view, not only this representation, with the view's outline settings. In any
   * other view Screen draws no outline and warns once, naming the Toon Render View.
   */
  void SetOutlineKind(int kind);
  int GetOutlineKind() const { return this->OutlineKind; }
  ///@}

  ///@{
  /**
   * The outline width mapping: K in pixels at distance 1 (default 5, scene sizes unless
   * WorldUnits), clamped to [MinimumOutlineWidth, MaximumOutlineWidth] (defaults 1 and 4,
   * each 1 to 64 pixels); and the outline colour (default black).
   */
  void SetOutlineWidthK(double k);
  void SetMinimumOutlineWidth(double width);
  void SetMaximumOutlineWidth(double width);
  void SetOutlineColor(double r, double g, double b);
  ///@}

  ///@{
  /**
   * Distances (BandK, BandNear, BandFar, OutlineWidthK) in world units instead of scene
   * sizes. Default off.
   */
  void SetWorldUnits(int worldUnits);
  ///@}

  ///@{
  /**
   * Parallel rules (see the class notes), both default on; off gives each rank's piece its
   * own distances, or an outline computed on the piece without ghost cells (lines along the
   * piece boundaries), as before they existed. No effect on one rank.
   */
  void SetGlobalDistances(int global);
  void SetGhostCellOutline(int ghosts);
  ///@}

  ///@{
  /**
   * The band count for the view's camera now (-1 before the representation is in a view),
   * the outline width in pixels of its last draw (0 without an outline or before its first
   * draw), and the scene size of the last render, the rendered data's bounds diagonal
   * (0 for empty data).
   */
  double GetBandCount();
  double GetOutlineWidth();
  double GetSceneSize() const { return this->SceneSize; }
  ///@}

  /**
   * The painter, for tests and C++ callers; its mappings are overwritten from this
   * representation's settings before every render.
   */
  vtkDistanceBinnedToonPainter* GetPainter();

protected:
  vtkToonSurfaceRepresentation();
  ~vtkToonSurfaceRepresentation() override;

  int RequestUpdateExtent(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;

private:
  vtkToonSurfaceRepresentation(const vtkToonSurfaceRepresentation&) = delete;
  void operator=(const vtkToonSurfaceRepresentation&) = delete;

  // The rendered data changed: feed the outline, measure the scene, warn about what cannot
  // be cel shaded.
  void UpdateRenderedData(vtkDataObject* data);
  // The data's bounds and the unit into the distance reference shared by painter and
  // outline; the settings into their mappings.
  void UpdateDistanceReference();
  // The bounds of the geometry of all ranks, into GlobalBoundsModel (collective).
  void ReduceBounds();
  void UpdateDistanceMappings();
  void UpdateOutline();
  // OutlineKind Screen in a view that is not a Toon Render View: one warning.
  void WarnIfScreenUnavailable();

  vtkNew<vtkDistanceBinnedToonPainter> Painter;
  vtkNew<vtkToonDistanceMapping> WidthMapping;
  vtkNew<vtkToonDistanceReference> Reference;
  vtkNew<vtkToonSurfaceFilter> TopologyFilter;
  vtkSmartPointer<vtkToonOutlineActor> Outline;
  vtkWeakPointer<vtkRenderer> Renderer;
  vtkWeakPointer<vtkView> View;
  bool WarnedAboutScreen = false;
  vtkWeakPointer<vtkDataObject> RenderedData;
  vtkMTimeType RenderedDataTime = 0;
  // This rank's piece with a layer of ghost cells, which the outline is computed on; null on
  // one rank, with GhostCellOutline off, or where this process holds no input (a client).
  vtkSmartPointer<vtkDataObject> GhostedPiece;
  vtkMTimeType GhostedPieceTime = 0;
  vtkMTimeType UsedGhostedPieceTime = 0;

  int BandMappingMode = 0;
  double BandK = 10.5;
  double BandNear = 1.5;
  double BandFar = 4.5;
  int MinimumBands = 2;
  int MaximumBands = 8;
  int FixedBands = 0;
  int OutlineKind = 1;
  double OutlineWidthK = 5.0;
  double MinimumOutlineWidth = 1.0;
  double MaximumOutlineWidth = 4.0;
  double OutlineColor[3] = { 0.0, 0.0, 0.0 };
  bool WorldUnits = false;
  double SceneSize = 0.0;
  bool GlobalDistances = true;
  bool GhostCellOutline = true;
  bool HasDataBounds = false;
  double DataBoundsModel[6] = { 1.0, -1.0, 1.0, -1.0, 1.0, -1.0 };
  bool HasGlobalBounds = false;
  double GlobalBoundsModel[6] = { 1.0, -1.0, 1.0, -1.0, 1.0, -1.0 };
};

#endif
