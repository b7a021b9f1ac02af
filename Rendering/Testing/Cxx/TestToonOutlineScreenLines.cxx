// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Where the screen outline (vtkToonScreenOutlinePass) draws lines, and where it does not.
// The checks, in words (each with a control that shows the check can see a failure):
// - no outline pixel inside a smooth sphere (its contour eroded by 8 pixels); with a
//   depth threshold of 0, depth noise does draw lines there (control);
// - no outline pixel inside a large plane seen at a grazing angle of 80 degrees, whose
//   depth steps between pixels are large, with a small near plane; control as above;
// - no line between the facets of a flat-shaded coarse sphere (facets meet at 22.5 degrees
//   or less, below the 30 degree feature angle); with a feature angle of 10 degrees the
//   facets' edges are drawn (control);
// - a cube seen corner-on has its three creases inked (95% of the points along them have an
//   outline pixel within 1 pixel); with a feature angle of 180 they are not (control);
// - a square in front of a wall parallel to it (same normal, same colour): 95% of its
//   contour, which lies over the wall everywhere, is inked; with a depth threshold of 1 (no depth
//   jump counts) it is not (control);
// - dolly invariance: after the camera dollies 1.5 times closer and 1.5 times farther,
//   all the checks above still hold (perspective); under a parallel projection, where a
//   dolly leaves the picture as it is, fewer than 5% of the outline pixels change. (Not 0:
//   on llvmpipe about 3% change, all at the smooth sphere's limb, where the normals rebuilt
//   from depth turn fastest and crease seeds come and go with the clipping range; the
//   depth-jump test alone changes none.)
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCubeSource.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkToonOutline.h"
#include "vtkToonScreenOutlinePass.h"

#include "vtkToonOutlineTestUtilities.h"

#include <cmath>

namespace
{
using toonoutline::Mask;
const toontest::RGB Red = { 255, 0, 0 };

// The mask shrunk by `pixels` (square erosion).
Mask Erode(const Mask& mask, int pixels)
{
  Mask out = mask;
  for (int y = 0; y < mask.Height; ++y)
  {
    for (int x = 0; x < mask.Width; ++x)
    {
      bool keep = mask.At(x, y);
      for (int dy = -pixels; dy <= pixels && keep; ++dy)
      {
        for (int dx = -pixels; dx <= pixels && keep; ++dx)
        {
          keep = mask.At(x + dx, y + dy);
        }
      }
      out.Bits[y * mask.Width + x] = keep ? 1 : 0;
    }
  }
  return out;
}

// Outline pixels inside the actor's eroded mask.
int CountInside(vtkRenderWindow* window, vtkRenderer* renderer, vtkActor* actor, int erosion)
{
  const Mask inside = Erode(toonoutline::ObjectMask(window, renderer, { actor }), erosion);
  const Mask outline = toonoutline::MaskOf(toontest::Capture(window), toonoutline::IsColour(Red));
  int n = 0;
  for (size_t i = 0; i < inside.Bits.size(); ++i)
  {
    n += inside.Bits[i] && outline.Bits[i] ? 1 : 0;
  }
  return n;
}

// Fraction of points along the world segments whose screen pixel has an outline pixel within
// 1 pixel.
double SegmentCoverage(vtkRenderWindow* window,
  vtkRenderer* renderer,
  const std::vector<std::array<double, 6>>& segments)
{
  const Mask outline = toonoutline::MaskOf(toontest::Capture(window), toonoutline::IsColour(Red));
  int total = 0;
  int covered = 0;
  for (const auto& s : segments)
  {
    for (int i = 2; i <= 8; ++i)
    {
      const double t = 0.1 * i;
      renderer->SetWorldPoint(
        s[0] + t * (s[3] - s[0]), s[1] + t * (s[4] - s[1]), s[2] + t * (s[5] - s[2]), 1.0);
      renderer->WorldToDisplay();
      const double* d = renderer->GetDisplayPoint();
      const int px = static_cast<int>(std::floor(d[0]));
      const int py = static_cast<int>(std::floor(d[1]));
      bool found = false;
      for (int dy = -1; dy <= 1 && !found; ++dy)
      {
        for (int dx = -1; dx <= 1 && !found; ++dx)
        {
          found = outline.At(px + dx, py + dy);
        }
      }
      ++total;
      covered += found ? 1 : 0;
    }
  }
  return total ? static_cast<double>(covered) / total : 0.0;
}

// Fraction of the near actor's contour with an outline pixel within 2 pixels.
double ContourCoverage(vtkRenderWindow* window, vtkRenderer* renderer, vtkActor* actor)
{
  const Mask outline = toonoutline::MaskOf(toontest::Capture(window), toonoutline::IsColour(Red));
  return toonoutline::Coverage(
    toonoutline::Boundary(toonoutline::ObjectMask(window, renderer, { actor })), outline, 2);
}

struct Scene
{
  vtkNew<vtkRenderer> Renderer;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkToonScreenOutlinePass* Pass = nullptr;
  vtkNew<vtkDistanceBinnedToonPainter> Painter;

  Scene()
  {
    this->Renderer->SetBackground(1.0, 1.0, 1.0);
    this->Window = toonoutline::MakeWindowWith(this->Renderer, 400, 300);
    this->Pass = vtkToonOutline::AddScreenOutline(this->Renderer);
    this->Pass->GetWidthMapping()->SetRange(3.0, 3.0);
    this->Pass->SetOutlineColor(1.0, 0.0, 0.0);
  }
  vtkSmartPointer<vtkActor> Add(vtkAlgorithmOutput* port, double r, double g, double b)
  {
    auto actor = toonoutline::MakeShadedActor(port, r, g, b);
    this->Renderer->AddActor(actor);
    this->Painter->Attach(actor);
    return actor;
  }
};
}

int TestToonOutlineScreenLines(int, char*[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  bool ok = true;

  // The scene of the dolly checks: a smooth sphere, a cube corner-on, a sphere before a wall.
  Scene scene;
  vtkNew<vtkSphereSource> smoothSource;
  smoothSource->SetThetaResolution(64);
  smoothSource->SetPhiResolution(64);
  smoothSource->SetRadius(0.6);
  smoothSource->SetCenter(-1.1, 0.5, 0.0);
  auto smooth = scene.Add(smoothSource->GetOutputPort(), 0.3, 0.8, 0.4);
  auto cubeSource = toonoutline::MakeCubeSource(0.8);
  auto cube = scene.Add(cubeSource->GetOutputPort(), 0.9, 0.75, 0.2);
  cube->SetPosition(1.1, 0.5, 0.0);
  cube->SetOrientation(35.0, -45.0, 0.0);
  // A square facing the camera in front of a wall parallel to it: only the depth jump
  // tells them apart (same normal, same colour).
  vtkNew<vtkPlaneSource> wallSource;
  wallSource->SetOrigin(-0.9, -1.3, -1.0);
  wallSource->SetPoint1(0.9, -1.3, -1.0);
  wallSource->SetPoint2(-0.9, -0.1, -1.0);
  auto wall = scene.Add(wallSource->GetOutputPort(), 0.6, 0.6, 0.9);
  vtkNew<vtkPlaneSource> frontSource;
  frontSource->SetOrigin(-0.3, -1.0, 0.0);
  frontSource->SetPoint1(0.3, -1.0, 0.0);
  frontSource->SetPoint2(-0.3, -0.4, 0.0);
  auto front = scene.Add(frontSource->GetOutputPort(), 0.6, 0.6, 0.9);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, 0.0, 9.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetViewAngle(30.0);
  scene.Renderer->ResetCameraClippingRange();
  // The cube's corner nearest the camera and its three edges, in world coordinates.
  std::vector<std::array<double, 6>> creases;
  {
    double corners[8][3];
    int nearest = 0;
    for (int i = 0; i < 8; ++i)
    {
      double p[4] = { i & 1 ? 0.4 : -0.4, i & 2 ? 0.4 : -0.4, i & 4 ? 0.4 : -0.4, 1.0 };
      cube->GetMatrix()->MultiplyPoint(p, p);
      std::copy(p, p + 3, corners[i]);
      nearest = corners[i][2] > corners[nearest][2] ? i : nearest;
    }
    for (int bit : { 1, 2, 4 })
    {
      const double* a = corners[nearest];
      const double* b = corners[nearest ^ bit];
      creases.push_back({ a[0], a[1], a[2], b[0], b[1], b[2] });
    }
  }

  struct Result
  {
    int Smooth;
    double Creases;
    double Front;
  };
  auto measure = [&](const char* when)
  {
    scene.Renderer->ResetCameraClippingRange();
    Result r;
    r.Smooth = CountInside(scene.Window, scene.Renderer, smooth, 8);
    r.Creases = SegmentCoverage(scene.Window, scene.Renderer, creases);
    r.Front = ContourCoverage(scene.Window, scene.Renderer, front);
    std::cout << "  " << when << ": " << r.Smooth << " outline pixels inside the smooth sphere, "
              << 100.0 * r.Creases << "% of the cube's creases and " << 100.0 * r.Front
              << "% of the front square's contour inked\n";
    return r;
  };
  auto checkAll = [&](const Result& r, const std::string& when)
  {
    bool all = true;
    all &= toontest::Check(r.Smooth == 0, "no outline pixel inside a smooth sphere " + when);
    all &= toontest::Check(r.Creases >= 0.95, "the cube's three creases are inked " + when);
    all &= toontest::Check(
      r.Front >= 0.95, "a square in front of a wall is outlined against it " + when);
    return all;
  };
  ok &= checkAll(measure("camera at 9"), "(camera at 9)");

  // Controls.
  scene.Pass->SetDepthThreshold(0.0);
  const int noisy = CountInside(scene.Window, scene.Renderer, smooth, 8);
  scene.Pass->SetDepthThreshold(0.02);
  scene.Pass->SetFeatureAngle(180.0);
  const double noCreases = SegmentCoverage(scene.Window, scene.Renderer, creases);
  scene.Pass->SetFeatureAngle(30.0);
  scene.Pass->SetDepthThreshold(1.0);
  const double noJump = ContourCoverage(scene.Window, scene.Renderer, front);
  scene.Pass->SetDepthThreshold(0.02);
  std::cout << "  controls: depth threshold 0 puts " << noisy
            << " outline pixels inside the sphere; feature angle 180 inks " << 100.0 * noCreases
            << "% of the creases; depth threshold 1 inks " << 100.0 * noJump
            << "% of the front square's contour\n";
  ok &= toontest::Check(noisy > 100, "control: with depth threshold 0, noise draws lines inside");
  ok &= toontest::Check(noCreases < 0.3, "control: with feature angle 180, no creases are drawn");
  ok &= toontest::Check(noJump < 0.8, "control: with depth threshold 1, no depth jump is drawn");

  // Dolly.
  camera->Dolly(1.5);
  ok &= checkAll(measure("camera at 6"), "(after dollying 1.5 times closer)");
  camera->Dolly(1.0 / 2.25);
  ok &= checkAll(measure("camera at 13.5"), "(after dollying 1.5 times farther)");
  camera->SetPosition(0.0, 0.0, 9.0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(2.6);
  scene.Renderer->ResetCameraClippingRange();
  const toontest::Image parallelBefore = toontest::Capture(scene.Window);
  camera->Dolly(2.0);
  scene.Renderer->ResetCameraClippingRange();
  const toontest::Image parallelAfter = toontest::Capture(scene.Window);
  const auto change = toonoutline::CompareOutlines(parallelBefore, parallelAfter);
  std::cout << "  parallel projection, camera at 9 then 4.5: " << change.Before << " and "
            << change.After << " outline pixels, " << change.Changed << " changed\n";
  ok &= toontest::Check(change.Before > 0 && change.Changed * 20 < change.Before,
    "under a parallel projection a dolly changes fewer than 5% of the outline pixels");

  // A flat-shaded coarse sphere: no lines between facets below the feature angle.
  {
    Scene flat;
    vtkNew<vtkSphereSource> coarseSource;
    coarseSource->SetThetaResolution(16);
    coarseSource->SetPhiResolution(14);
    auto coarse = flat.Add(coarseSource->GetOutputPort(), 0.3, 0.8, 0.4);
    coarse->GetProperty()->SetInterpolationToFlat();
    toonoutline::AimAtOrigin(flat.Renderer, 0.0, 1.0, 4.0);
    const int facets = CountInside(flat.Window, flat.Renderer, coarse, 6);
    flat.Pass->SetFeatureAngle(10.0);
    const int drawn = CountInside(flat.Window, flat.Renderer, coarse, 6);
    std::cout << "  flat-shaded sphere (facets 22.5 degrees apart): " << facets
              << " outline pixels inside at feature angle 30, " << drawn << " at 10\n";
    ok &=
      toontest::Check(facets == 0, "no line between flat-shaded facets below the feature angle");
    ok &= toontest::Check(drawn > 200, "control: facets above the feature angle are drawn");
  }

  // A large plane at a grazing angle, a small near plane.
  {
    Scene grazing;
    vtkNew<vtkPlaneSource> floorSource;
    floorSource->SetOrigin(-6.0, 0.0, -6.0);
    floorSource->SetPoint1(6.0, 0.0, -6.0);
    floorSource->SetPoint2(-6.0, 0.0, 6.0);
    floorSource->SetResolution(8, 8);
    auto floor = grazing.Add(floorSource->GetOutputPort(), 0.6, 0.6, 0.9);
    vtkCamera* grazingCamera = grazing.Renderer->GetActiveCamera();
    grazingCamera->SetPosition(0.0, 1.0, 7.0);
    grazingCamera->SetFocalPoint(0.0, 1.0 - std::tan(vtkMath::RadiansFromDegrees(10.0)), 6.0);
    grazingCamera->SetViewUp(0.0, 1.0, 0.0);
    grazingCamera->SetClippingRange(0.01, 100.0);
    const int inside = CountInside(grazing.Window, grazing.Renderer, floor, 6);
    grazing.Pass->SetDepthThreshold(0.0);
    grazingCamera->SetClippingRange(0.01, 100.0);
    const int noisy2 = CountInside(grazing.Window, grazing.Renderer, floor, 6);
    std::cout << "  plane at 80 degrees, near plane 0.01: " << inside << " outline pixels inside; "
              << noisy2 << " with depth threshold 0\n";
    ok &= toontest::Check(inside == 0, "no outline pixel inside a plane seen at a grazing angle");
    ok &= toontest::Check(
      noisy2 > 100, "control: with depth threshold 0, the grazing plane has noise lines");
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
