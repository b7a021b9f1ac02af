// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonScreenOutlinePass
 * @brief   Render pass that inks outlines where the depth picture jumps or folds, each line
 *          as wide as its camera distance says.
 *
 * The screen outline kind (vtkToonOutline::Screen). A vtkImageProcessingPass: it renders
 * its delegate (usually a vtkRenderStepsPass, see vtkToonOutline::AddScreenOutline()) into
 * a framebuffer with a colour and a 32-bit depth texture, then finds the lines in that
 * picture alone and writes the picture, inked, with its depth, to the renderer's
 * framebuffer: the picture and its depth by one copy (glBlitFramebuffer), then the lines
 * drawn over it; where that copy is refused (a destination whose depth format is not
 * 32-bit fixed point, or multisampled), by a full-screen draw that writes both (the same
 * picture, at more cost on a software GL such as llvmpipe). Its cost grows with the picture's size and
 * the widest line, not with the number of triangles or props; nothing is added to any
 * mapper's shader.
 *
 * A pixel is on a line where, towards one of its four neighbours:
 * - a surface meets the background (the contour of an object);
 * - the depth jumps: the neighbour lies farther off this pixel's tangent plane than
 *   DepthThreshold times the camera distance (an object in front of another). The test is
 *   in view space, relative to depth: the depth buffer's precision, a grazing angle, a
 *   zoom or a dolly do not change which jumps count. Under a parallel projection, where
 *   the camera's distance changes nothing in the picture, the threshold is relative to
 *   ParallelScale / tan(ViewAngle / 2), the distance at which a perspective camera shows
 *   the same picture;
 * - the surface folds: the geometric normals, rebuilt from the depth picture, differ by
 *   more than FeatureAngle (a crease). Geometric normals are those of the facets, so a
 *   flat-shaded surface shows no lines between facets that meet below the feature angle,
 *   and smooth shading does not hide creases.
 * The line is put on the nearer side of the edge, one pixel wide, then widened to a disc
 * around each of its pixels whose diameter is GetWidthMapping()->Evaluate(d) pixels,
 * clamped to [1, MaximumWidth]; d is that pixel's camera distance in the unit of
 * GetDistanceReference() (distance / GetUnitLength(nullptr): world units, or the scene size
 * set on the reference with SetSceneSize() or SetBounds()). Near lines are thick, far lines
 * thin, across one object too. Measured across a straight line, a width w gives the odd
 * number of pixels 2 floor(w / 2) + 1 (7.3 gives 7, 2.4 gives 3, 1.6 gives 1). Lines are
 * drawn opaque in OutlineColor, not
 * antialiased, over the delegate's picture, and are not in its depth.
 *
 * Caveats: lines come from what is visible; a translucent surface is seen through. Edges
 * narrower than a pixel (thin gaps, far small details) are missed or merged. Multisampled
 * windows are not supported (the delegate's picture is single-sampled).
 */
#ifndef vtkToonScreenOutlinePass_h
#define vtkToonScreenOutlinePass_h

#include "ToonVTKRenderingToonModule.h" // For export macro
#include "vtkImageProcessingPass.h"
#include "vtkSmartPointer.h" // For members

#include <memory> // For std::unique_ptr

class vtkMatrix4x4;
class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkToonDistanceMapping;
class vtkToonDistanceReference;

class TOONVTKRENDERINGTOON_EXPORT vtkToonScreenOutlinePass : public vtkImageProcessingPass
{
public:
  static vtkToonScreenOutlinePass* New();
  vtkTypeMacro(vtkToonScreenOutlinePass, vtkImageProcessingPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The range of FeatureAngle, in degrees.
  enum FeatureAngleLimits
  {
    LowestFeatureAngle = 0,
    HighestFeatureAngle = 180
  };

  /// The range of MaximumWidth, in pixels (as vtkToonOutlineActor's widths).
  enum WidthLimits
  {
    LowestWidth = 1,
    HighestWidth = 64
  };

  ///@{
  /**
   * The distance-to-width mapping, in pixels. Default: K / d with K = 12, clamped to
   * [1, 4], as vtkToonOutlineActor's. It may be shared with outline actors or a painter.
   * nullptr is refused with an error.
   */
  vtkToonDistanceMapping* GetWidthMapping();
  void SetWidthMapping(vtkToonDistanceMapping* mapping);
  ///@}

  ///@{
  /**
   * The unit of the distances given to the width mapping: GetUnitLength(nullptr) world
   * units make one (1 for WorldUnits; the scene size for SceneSizeUnits, which must then be
   * set on it with SetSceneSize() or SetBounds(), else it is 1). Its reference point is not
   * used: each pixel is measured from the camera to the surface it shows. Default: world
   * units. nullptr is refused with an error.
   */
  vtkToonDistanceReference* GetDistanceReference();
  void SetDistanceReference(vtkToonDistanceReference* reference);
  ///@}

  ///@{
  /**
   * The widest line drawn, in pixels, whatever the mapping says; it also bounds the cost
   * (two reads per pixel for each pixel of width). Default 16, range [LowestWidth,
   * HighestWidth].
   */
  vtkSetClampMacro(MaximumWidth, double, LowestWidth, HighestWidth);
  vtkGetMacro(MaximumWidth, double);
  ///@}

  ///@{
  /**
   * The angle between the normals of two neighbouring pixels above which a crease is
   * drawn, in degrees. Default 30, the silhouette actor's crease angle
   * (vtkToonEdgeExtractor's FeatureAngle). Range [0, 180]: 180 draws no creases.
   */
  vtkSetClampMacro(FeatureAngle, double, LowestFeatureAngle, HighestFeatureAngle);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /**
   * The depth jump that makes a line, relative to the camera distance: a neighbour farther
   * than DepthThreshold * distance off a pixel's tangent plane. Default 0.02 (2 cm at 1 m).
   * Range [0, 1].
   */
  vtkSetClampMacro(DepthThreshold, double, 0.0, 1.0);
  vtkGetMacro(DepthThreshold, double);
  ///@}

  ///@{
  /**
   * Whether the stages run only where the renderer's props are: inside the screen
   * rectangle of the visible props' bounds (vtkRenderer::ComputeVisiblePropBounds()),
   * widened by the widest line, by 2 pixels for the normals and by the widest line of the
   * renderer's visible vtkToonOutlineActors (a hull or silhouette line reaches that far past
   * its prop's bounds); the whole picture when the camera is inside those bounds. Outside the
   * rectangle the picture is copied, not searched, so the cost follows the part of the
   * picture the data covers. Default off: turn it on only where the delegate draws this
   * renderer's own props and nothing else (vtkToonOutline::AddScreenOutline() does when it
   * makes the delegate itself), never behind a compositing delegate, whose picture holds
   * other processes' props (ParaView's Toon Render View). Props that report no bounds
   * (UseBounds off) get no line outside the others' rectangle.
   */
  vtkSetMacro(RestrictToPropBounds, bool);
  vtkGetMacro(RestrictToPropBounds, bool);
  vtkBooleanMacro(RestrictToPropBounds, bool);
  ///@}

  /**
   * The part of the picture (0 to 1) the last Render() searched for lines: 1 unless
   * RestrictToPropBounds is on.
   */
  vtkGetMacro(LastStageArea, double);

  /**
   * Whether the last Render() read the camera's whole inverse projection: true for a stereo
   * eye, a view shear, a user or an explicit projection; false for the usual perspective and
   * parallel projections (on or off axis, tiled), whose inverse the stages read in a few
   * entries, at less cost a pixel (glsl/vtkToonScreenCommon.glsl). Switching from one to the
   * other builds the stages' shaders again.
   */
  bool GetLastGeneralProjection() const;

  ///@{
  /**
   * The colour of the lines, RGB in [0, 1]. Default black.
   */
  vtkSetVector3Macro(OutlineColor, double);
  vtkGetVector3Macro(OutlineColor, double);
  ///@}

  /**
   * The width in pixels a line at this camera distance (in the distance unit) gets:
   * GetWidthMapping()->Evaluate(distance) clamped to [1, MaximumWidth].
   */
  double ComputeWidth(double distance) const;

  /**
   * Renders the delegate and inks its picture. Without a delegate it warns and draws
   * nothing.
   */
  void Render(const vtkRenderState* s) override;

  void ReleaseGraphicsResources(vtkWindow* w) override;

protected:
  vtkToonScreenOutlinePass();
  ~vtkToonScreenOutlinePass() override;

private:
  vtkToonScreenOutlinePass(const vtkToonScreenOutlinePass&) = delete;
  void operator=(const vtkToonScreenOutlinePass&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;

  vtkSmartPointer<vtkToonDistanceMapping> WidthMapping;
  vtkSmartPointer<vtkToonDistanceReference> DistanceReference;
  double MaximumWidth = 16.0;
  double FeatureAngle = 30.0;
  double DepthThreshold = 0.02;
  bool RestrictToPropBounds = false;
  double LastStageArea = 0.0;
  double OutlineColor[3] = { 0.0, 0.0, 0.0 };
};

#endif
