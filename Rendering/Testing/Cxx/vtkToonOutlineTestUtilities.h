// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Helpers for the outline tests (header only, not installed), on top of
 * vtkToonTestUtilities.h:
 *
 * - Mask / MaskOf(): which pixels of a captured image a predicate accepts.
 * - Boundary(): the pixels of a mask with a 4-neighbour outside it.
 * - Coverage(): the fraction of boundary pixels that have an outline pixel within a few
 *   pixels (the "outline covers the object's contour" check).
 * - CountGaps(): boundary pixels with a background-coloured pixel next to them on the
 *   outside (the "no gap between hull and object" check).
 * - RunLength(): consecutive accepted pixels from a start pixel in one direction (the
 *   line-width measurement).
 * - InkAcross(): the width of a red line on white measured as the ink it lays down, partial
 *   pixels included (the sub-pixel line-width measurement).
 * - ObjectMask(): renders the shaded actors flat white on black with the outlines hidden
 *   (outline actors, and a screen outline pass: the renderer's pass is set aside) and
 *   returns their mask, restoring everything afterwards.
 *
 * Scene set-up shared by the outline tests:
 *
 * - MakeActor() / MakeShadedActor(): an actor for a pipeline output, in one colour (shaded:
 *   with ambient 0.1 and diffuse 0.9 for the toon painter).
 * - MakeCubeSource(): a cube source with all edges the same length.
 * - MakeWindowWith(): toontest::MakeWindow() with a renderer added.
 * - AimAtOrigin(): a camera at a point looking at the origin, y up, 30 degree view angle.
 * - AddOutlines(): each shaded actor added, painted and given a red outline of one kind.
 * - CountKinds(): the number of lines of each vtkToonEdgeExtractor::EdgeKinds value.
 *
 * Checks shared by the outline tests:
 *
 * - CheckContours(): the "outline covers 95% of each object's contour" check (and for hulls
 *   the "no background pixel between object and hull" check), printed per object.
 * - TurnOver(), ViewParallel(), CompareOutlines(): the "outline follows a 90 degree turn"
 *   and "holds under a parallel projection" steps.
 */
#ifndef vtkToonOutlineTestUtilities_h
#define vtkToonOutlineTestUtilities_h

#include "vtkActor.h"
#include "vtkAlgorithm.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCubeSource.h"
#include "vtkCylinderSource.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkLinearExtrusionFilter.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkSuperquadricSource.h"
#include "vtkToonEdgeExtractor.h"
#include "vtkToonOutline.h"
#include "vtkToonOutlineActor.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"

#include "vtkToonTestUtilities.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace toonoutline
{
using toontest::Image;
using toontest::RGB;

/// Accepts pixels within `tolerance` of `colour` in every channel.
inline std::function<bool(const RGB&)> IsColour(const RGB& colour, int tolerance = 8)
{
  return [colour, tolerance](const RGB& p)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (std::abs(int(p[c]) - int(colour[c])) > tolerance)
      {
        return false;
      }
    }
    return true;
  };
}

/// A boolean image, bottom row first like Image.
struct Mask
{
  int Width = 0;
  int Height = 0;
  std::vector<char> Bits;

  bool At(int x, int y) const
  {
    return x >= 0 && y >= 0 && x < this->Width && y < this->Height &&
      this->Bits[y * this->Width + x] != 0;
  }
  int Count() const
  {
    return static_cast<int>(std::count(this->Bits.begin(), this->Bits.end(), 1));
  }
};

inline Mask MaskOf(const Image& image, const std::function<bool(const RGB&)>& keep)
{
  Mask mask;
  mask.Width = image.Width;
  mask.Height = image.Height;
  mask.Bits.resize(image.Pixels.size());
  for (size_t i = 0; i < image.Pixels.size(); ++i)
  {
    mask.Bits[i] = keep(image.Pixels[i]) ? 1 : 0;
  }
  return mask;
}

/// Pixels of the mask with a 4-neighbour outside it (or outside the image).
inline std::vector<std::pair<int, int>> Boundary(const Mask& mask)
{
  std::vector<std::pair<int, int>> boundary;
  for (int y = 0; y < mask.Height; ++y)
  {
    for (int x = 0; x < mask.Width; ++x)
    {
      if (mask.At(x, y) &&
        (!mask.At(x - 1, y) || !mask.At(x + 1, y) || !mask.At(x, y - 1) || !mask.At(x, y + 1)))
      {
        boundary.emplace_back(x, y);
      }
    }
  }
  return boundary;
}

/// Fraction of boundary pixels with an outline pixel at most `radius` pixels away.
inline double Coverage(const std::vector<std::pair<int, int>>& boundary,
  const Mask& outline,
  int radius)
{
  if (boundary.empty())
  {
    return 0.0;
  }
  int covered = 0;
  for (const auto& p : boundary)
  {
    bool found = false;
    for (int dy = -radius; dy <= radius && !found; ++dy)
    {
      for (int dx = -radius; dx <= radius && !found; ++dx)
      {
        found = outline.At(p.first + dx, p.second + dy);
      }
    }
    covered += found ? 1 : 0;
  }
  return static_cast<double>(covered) / boundary.size();
}

/**
 * Boundary pixels of `object` that have a pixel outside the object among their 8
 * neighbours which, in `image`, is background: a gap between object and outline.
 * Neighbours outside the image do not count.
 */
inline int CountGaps(const std::vector<std::pair<int, int>>& boundary,
  const Mask& object,
  const Image& image,
  const std::function<bool(const RGB&)>& isBackground)
{
  int gaps = 0;
  for (const auto& p : boundary)
  {
    bool gap = false;
    for (int dy = -1; dy <= 1; ++dy)
    {
      for (int dx = -1; dx <= 1; ++dx)
      {
        const int x = p.first + dx;
        const int y = p.second + dy;
        if (x < 0 || y < 0 || x >= image.Width || y >= image.Height || object.At(x, y))
        {
          continue;
        }
        gap = gap || isBackground(image.At(x, y));
      }
    }
    gaps += gap ? 1 : 0;
  }
  return gaps;
}

/// Number of consecutive pixels from (x, y) in steps of (dx, dy) that `keep` accepts.
inline int RunLength(const Image& image,
  int x,
  int y,
  int dx,
  int dy,
  const std::function<bool(const RGB&)>& keep)
{
  int n = 0;
  while (x >= 0 && y >= 0 && x < image.Width && y < image.Height && keep(image.At(x, y)))
  {
    ++n;
    x += dx;
    y += dy;
  }
  return n;
}

/**
 * The width in pixels of a red line on a white picture, across the line, measured as the ink
 * it lays down: over the strip of pixels whose centres lie within `halfLength` of the display
 * point (x, y) along the direction `degrees` (from the screen's x axis, counter-clockwise) and
 * within `halfAcross` across it, the ink of each pixel (1 - green / 255, the line's alpha over
 * white) summed, divided by the strip's length. A partly covered pixel counts by its share.
 */
inline double InkAcross(const Image& image,
  double x,
  double y,
  double degrees,
  double halfLength,
  double halfAcross)
{
  const double a = degrees * 3.14159265358979323846 / 180.0;
  const double along[2] = { std::cos(a), std::sin(a) };
  const double normal[2] = { -along[1], along[0] };
  const int reach = static_cast<int>(std::ceil(halfLength + halfAcross)) + 1;
  double ink = 0.0;
  for (int py = static_cast<int>(y) - reach; py <= static_cast<int>(y) + reach; ++py)
  {
    for (int px = static_cast<int>(x) - reach; px <= static_cast<int>(x) + reach; ++px)
    {
      if (px < 0 || py < 0 || px >= image.Width || py >= image.Height)
      {
        continue;
      }
      // The pixel's centre, relative to (x, y).
      const double cx = px + 0.5 - x;
      const double cy = py + 0.5 - y;
      if (std::abs(cx * along[0] + cy * along[1]) <= halfLength &&
        std::abs(cx * normal[0] + cy * normal[1]) <= halfAcross)
      {
        ink += 1.0 - image.At(px, py)[1] / 255.0;
      }
    }
  }
  return ink / (2.0 * halfLength);
}

/// First pixel from (x, y) in steps of (dx, dy) that `keep` accepts; false if none.
inline bool FindFirst(const Image& image,
  int& x,
  int& y,
  int dx,
  int dy,
  const std::function<bool(const RGB&)>& keep)
{
  while (x >= 0 && y >= 0 && x < image.Width && y < image.Height)
  {
    if (keep(image.At(x, y)))
    {
      return true;
    }
    x += dx;
    y += dy;
  }
  return false;
}

/**
 * The mask of the shaded actors alone: rendered unlit white on black with every other
 * visible prop of the renderer hidden and without the renderer's pass (a screen outline).
 * Restores properties, visibility, pass and background.
 */
inline Mask ObjectMask(vtkRenderWindow* window,
  vtkRenderer* renderer,
  const std::vector<vtkActor*>& shaded)
{
  struct Saved
  {
    vtkSmartPointer<vtkProperty> Property;
  };
  std::vector<Saved> saved;
  for (vtkActor* actor : shaded)
  {
    Saved s;
    s.Property = vtkSmartPointer<vtkProperty>::New();
    s.Property->DeepCopy(actor->GetProperty());
    saved.push_back(s);
    vtkProperty* p = actor->GetProperty();
    p->LightingOff();
    p->SetAmbient(1.0);
    p->SetDiffuse(0.0);
    p->SetSpecular(0.0);
    p->SetColor(1.0, 1.0, 1.0);
  }
  std::vector<vtkProp*> hidden;
  vtkPropCollection* props = renderer->GetViewProps();
  props->InitTraversal();
  while (vtkProp* prop = props->GetNextProp())
  {
    const bool isShaded =
      std::find(shaded.begin(), shaded.end(), vtkActor::SafeDownCast(prop)) != shaded.end();
    if (!isShaded && prop->GetVisibility())
    {
      prop->VisibilityOff();
      hidden.push_back(prop);
    }
  }
  double background[3];
  renderer->GetBackground(background);
  renderer->SetBackground(0.0, 0.0, 0.0);
  vtkSmartPointer<vtkRenderPass> pass = renderer->GetPass();
  renderer->SetPass(nullptr);

  const Image image = toontest::Capture(window);

  renderer->SetPass(pass);
  renderer->SetBackground(background);
  for (vtkProp* prop : hidden)
  {
    prop->VisibilityOn();
  }
  for (size_t i = 0; i < shaded.size(); ++i)
  {
    shaded[i]->GetProperty()->DeepCopy(saved[i].Property);
  }
  return MaskOf(image, [](const RGB& p) { return p[0] > 127 || p[1] > 127 || p[2] > 127; });
}

/// The mask of pixels that differ between two masks, counted.
inline int CountDifferent(const Mask& a, const Mask& b)
{
  int n = 0;
  for (size_t i = 0; i < a.Bits.size() && i < b.Bits.size(); ++i)
  {
    n += a.Bits[i] != b.Bits[i] ? 1 : 0;
  }
  return n;
}
/// An actor drawing `port` in the colour (r, g, b), with the default lighting.
inline vtkSmartPointer<vtkActor> MakeActor(vtkAlgorithmOutput* port, double r, double g, double b)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(port);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  return actor;
}

/// MakeActor() with ambient 0.1 and diffuse 0.9, the look of the painted test objects.
inline vtkSmartPointer<vtkActor> MakeShadedActor(vtkAlgorithmOutput* port,
  double r,
  double g,
  double b)
{
  auto actor = MakeActor(port, r, g, b);
  actor->GetProperty()->SetAmbient(0.1);
  actor->GetProperty()->SetDiffuse(0.9);
  return actor;
}

/// A cube source centred on the origin whose edges are all `edge` long.
inline vtkSmartPointer<vtkCubeSource> MakeCubeSource(double edge)
{
  auto cube = vtkSmartPointer<vtkCubeSource>::New();
  cube->SetXLength(edge);
  cube->SetYLength(edge);
  cube->SetZLength(edge);
  return cube;
}

/// An L-shaped polygon in the xy plane: a concave outline for the hull tests.
inline vtkSmartPointer<vtkPolyData> MakeLShape()
{
  const double corners[6][2] = {
    { 0.0, 0.0 }, { 1.4, 0.0 }, { 1.4, 0.5 }, { 0.5, 0.5 }, { 0.5, 1.4 }, { 0.0, 1.4 }
  };
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  polys->InsertNextCell(6);
  for (int i = 5; i >= 0; --i)
  {
    polys->InsertCellPoint(points->InsertNextPoint(corners[i][0] - 0.7, corners[i][1] - 0.7, -0.3));
  }
  auto shape = vtkSmartPointer<vtkPolyData>::New();
  shape->SetPoints(points);
  shape->SetPolys(polys);
  return shape;
}

/// The three shapes of one outline test, placed left, middle and right, with their sources.
struct Shapes
{
  std::vector<vtkSmartPointer<vtkActor>> Actors;
  std::vector<const char*> Names;
  std::vector<vtkSmartPointer<vtkAlgorithm>> Sources;
};

/// The silhouette tests' shapes: a capped cylinder (sharp creases), a cut sphere (open
/// borders) and a cube.
inline Shapes SilhouetteShapes()
{
  Shapes shapes;
  vtkNew<vtkCylinderSource> cylinderSource;
  cylinderSource->SetRadius(0.8);
  cylinderSource->SetHeight(1.5);
  cylinderSource->SetResolution(24);
  cylinderSource->CappingOn();
  vtkNew<vtkSphereSource> sphereSource;
  sphereSource->SetRadius(0.9);
  sphereSource->SetThetaResolution(32);
  sphereSource->SetPhiResolution(24);
  sphereSource->SetStartTheta(40.0);
  sphereSource->SetEndTheta(320.0);
  auto cubeSource = MakeCubeSource(1.3);
  auto cylinder = MakeShadedActor(cylinderSource->GetOutputPort(), 0.3, 0.6, 0.9);
  cylinder->SetPosition(-2.3, 0.0, 0.0);
  cylinder->RotateX(25.0);
  auto sphere = MakeShadedActor(sphereSource->GetOutputPort(), 0.3, 0.8, 0.4);
  sphere->RotateY(-60.0);
  auto cube = MakeShadedActor(cubeSource->GetOutputPort(), 0.9, 0.75, 0.2);
  cube->SetPosition(2.3, 0.0, 0.0);
  cube->RotateX(25.0);
  cube->RotateY(35.0);
  shapes.Actors = { cylinder, sphere, cube };
  shapes.Names = { "cylinder", "cut sphere", "cube" };
  shapes.Sources = { cylinderSource.Get(), sphereSource.Get(), cubeSource.Get() };
  return shapes;
}

/// The hull tests' shapes: a cube, a torus and an extruded L (concave).
inline Shapes HullShapes()
{
  Shapes shapes;
  auto cubeSource = MakeCubeSource(1.3);
  vtkNew<vtkSuperquadricSource> torusSource;
  torusSource->ToroidalOn();
  torusSource->SetThetaRoundness(1.0);
  torusSource->SetPhiRoundness(1.0);
  torusSource->SetSize(1.0);
  torusSource->SetThickness(0.4);
  torusSource->SetThetaResolution(48);
  torusSource->SetPhiResolution(24);
  vtkNew<vtkTriangleFilter> lTriangles;
  // Triangulated first: VTK's mapper draws a concave polygon as a fan, wrongly.
  lTriangles->SetInputData(MakeLShape());
  vtkNew<vtkLinearExtrusionFilter> lSource;
  lSource->SetInputConnection(lTriangles->GetOutputPort());
  lSource->SetExtrusionTypeToNormalExtrusion();
  lSource->SetVector(0.0, 0.0, 1.0);
  lSource->SetScaleFactor(0.6);
  lSource->CappingOn();
  auto cube = MakeShadedActor(cubeSource->GetOutputPort(), 0.9, 0.75, 0.2);
  cube->SetPosition(-2.4, 0.0, 0.0);
  cube->RotateX(25.0);
  cube->RotateY(35.0);
  auto torus = MakeShadedActor(torusSource->GetOutputPort(), 0.3, 0.8, 0.4);
  torus->RotateX(25.0);
  auto lShape = MakeShadedActor(lSource->GetOutputPort(), 0.3, 0.6, 0.9);
  lShape->SetPosition(2.4, 0.0, 0.0);
  lShape->RotateX(-30.0);
  lShape->RotateY(30.0);
  shapes.Actors = { cube, torus, lShape };
  shapes.Names = { "cube", "torus", "L-shape" };
  shapes.Sources = { cubeSource.Get(), torusSource.Get(), lSource.Get(), lTriangles.Get() };
  return shapes;
}

/// toontest::MakeWindow() (offscreen, no multisampling) showing `renderer`.
inline vtkSmartPointer<vtkRenderWindow> MakeWindowWith(vtkRenderer* renderer, int width, int height)
{
  auto window = toontest::MakeWindow(width, height);
  window->AddRenderer(renderer);
  return window;
}

/**
 * Puts the renderer's camera at (x, y, z) looking at the origin, y up, with a 30 degree
 * view angle, and resets its clipping range. Returns the camera.
 */
inline vtkCamera* AimAtOrigin(vtkRenderer* renderer, double x, double y, double z)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(x, y, z);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetViewAngle(30.0);
  renderer->ResetCameraClippingRange();
  return camera;
}

/**
 * For each shaded actor: adds it to the renderer, attaches the painter (ok &= the result),
 * and adds an outline of `kind` (vtkToonOutline::AddOutline) with K = 30, at most 5 pixels
 * wide, in red, appended to `outlines`. Checks, in the words of `what`, that each outline
 * is an `Expected`. Returns false, at once, when an outline is not a `Kept` (the test
 * cannot go on); `ok` then holds the failed check.
 */
template<class Expected, class Kept>
bool AddOutlines(vtkRenderer* renderer,
  vtkDistanceBinnedToonPainter* painter,
  const std::vector<vtkActor*>& shaded,
  int kind,
  const std::string& what,
  std::vector<vtkSmartPointer<Kept>>& outlines,
  bool& ok)
{
  for (vtkActor* actor : shaded)
  {
    renderer->AddActor(actor);
    ok &= painter->Attach(actor);
    vtkSmartPointer<vtkToonOutlineActor> made = vtkToonOutline::AddOutline(renderer, actor, kind);
    ok &= toontest::Check(Expected::SafeDownCast(made) != nullptr, what);
    Kept* outline = Kept::SafeDownCast(made);
    if (!outline)
    {
      return false;
    }
    outline->GetWidthMapping()->SetK(30.0);
    outline->SetMaximumWidth(5.0);
    outline->SetOutlineColor(1.0, 0.0, 0.0);
    outlines.push_back(outline);
  }
  return true;
}

/**
 * The contour checks on a picture of red outlines on a white background: captures the
 * window, and for each shaded actor (named `names[i]`, outlined by `outlines[i]`) prints its
 * contour size, the coverage and the outline width, and checks that "the `outlineWord`
 * covers at least 95% of the <name>'s contour <when>". With `checkGaps` it also counts and
 * prints the contour pixels next to background and checks "no background pixel between the
 * <name> and its hull <when>". Returns whether all checks passed.
 */
template<class OutlineT>
bool CheckContours(vtkRenderWindow* window,
  vtkRenderer* renderer,
  const std::vector<vtkActor*>& shaded,
  const std::vector<vtkSmartPointer<OutlineT>>& outlines,
  const char* const names[],
  const char* outlineWord,
  bool checkGaps,
  const char* when)
{
  const RGB red = { 255, 0, 0 };
  const RGB white = { 255, 255, 255 };
  const Image image = toontest::Capture(window);
  const Mask outlinePixels = MaskOf(image, IsColour(red));
  bool all = true;
  for (size_t i = 0; i < shaded.size(); ++i)
  {
    const Mask object = ObjectMask(window, renderer, { shaded[i] });
    const auto boundary = Boundary(object);
    const double coverage = Coverage(boundary, outlinePixels, 2);
    std::cout << "  " << names[i] << " " << when << ": " << boundary.size() << " contour pixels, "
              << 100.0 * coverage << "% within 2 px of the outline, ";
    int gaps = 0;
    if (checkGaps)
    {
      gaps = CountGaps(boundary, object, image, IsColour(white, 0));
      std::cout << gaps << " next to background, ";
    }
    std::cout << "width " << outlines[i]->GetLastWidth(renderer) << " px\n";
    all &= toontest::Check(coverage >= 0.95,
      std::string("the ") + outlineWord + " covers at least 95% of the " + names[i] +
        "'s contour " + when);
    if (checkGaps)
    {
      all &= toontest::Check(gaps == 0,
        std::string("no background pixel between the ") + names[i] + " and its hull " + when);
    }
  }
  return all;
}

/// Turns the renderer's camera by 90 degrees up over the scene and resets the clipping range.
inline void TurnOver(vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->Elevation(90.0);
  camera->OrthogonalizeViewUp();
  renderer->ResetCameraClippingRange();
}

/**
 * Puts the renderer's camera back at (x, y, z), y up, with a parallel projection of the given
 * scale, and resets the clipping range. The focal point is kept.
 */
inline void ViewParallel(vtkRenderer* renderer, double x, double y, double z, double scale)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(x, y, z);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(scale);
  renderer->ResetCameraClippingRange();
}

/// Red outline pixels in two pictures, and how many of them differ between the two.
struct OutlineChange
{
  int Before = 0;
  int After = 0;
  int Changed = 0;
};

inline OutlineChange CompareOutlines(const Image& before, const Image& after)
{
  const RGB red = { 255, 0, 0 };
  const Mask maskBefore = MaskOf(before, IsColour(red));
  const Mask maskAfter = MaskOf(after, IsColour(red));
  OutlineChange change;
  change.Before = maskBefore.Count();
  change.After = maskAfter.Count();
  change.Changed = CountDifferent(maskBefore, maskAfter);
  return change;
}

/**
 * The number of lines of each vtkToonEdgeExtractor::EdgeKinds value (silhouette, crease,
 * border, non-manifold) in an extractor's output; all zero without the kind array.
 */
inline std::array<int, 4> CountKinds(vtkPolyData* lines)
{
  std::array<int, 4> counts = { 0, 0, 0, 0 };
  auto* kinds = vtkUnsignedCharArray::SafeDownCast(
    lines->GetCellData()->GetArray(vtkToonEdgeExtractor::GetEdgeKindArrayName()));
  for (vtkIdType i = 0; kinds && i < kinds->GetNumberOfTuples(); ++i)
  {
    ++counts[kinds->GetValue(i) & 3];
  }
  return counts;
}
}

#endif
