// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Band boundaries on a coarse finite-element mesh: a thick half cylinder shell of 8 x 2 cells
// of two wedges each, whose outer side is quads cut into triangles along alternating
// diagonals. Lit from the side, its bands run along the cylinder's axis, so each band
// boundary should be a straight line up the picture. The roughness of a boundary is the
// spread (largest minus smallest column) of its pixels over the rows of the picture.
// Measured, in words:
// - Gouraud and Phong interpolation give the same picture (VTK's OpenGL2 mapper lights every
//   fragment with an interpolated normal in both), so Phong is no remedy;
// - normals that count each triangle once (vtkPolyDataNormals) lean towards the quad whose
//   two halves share a point: the boundaries zig-zag along the diagonals;
// - angle-weighted normals (vtkToonSurfaceFilter::AngleWeightedNormals) make them straight:
//   their roughness is at most half the other's and at most 2 pixels;
// - the picture (uniform weights left, angle weights right) matches the baseline
//   TestToonCoarseShellShading.png.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkToonSurfaceFilter.h"

#include "vtkToonFiniteElementGrids.h"
#include "vtkToonTestUtilities.h"

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <map>
#include <vector>

namespace
{
// Neighbouring bands differ by more than this in some channel; rounding in the shader by less.
constexpr int MinimumStep = 8;

struct Roughness
{
  int Boundaries = 0;   // band boundaries found in most rows
  int Rows = 0;         // rows with that many boundaries
  double Mean = 0.0;    // mean spread of a boundary, pixels
  double Largest = 0.0; // largest spread, pixels
};

/**
 * The band boundaries of each row of region: columns where the colour changes by more than
 * MinimumStep between two non-background pixels. Uses the rows that have the most common number of
 * boundaries.
 */
Roughness Measure(const toontest::Image& image, const toontest::Region& region)
{
  const toontest::RGB white = { 255, 255, 255 };
  std::vector<std::vector<int>> rows;
  for (int y = region.Y0; y < region.Y1; ++y)
  {
    std::vector<int> columns;
    for (int x = region.X0 + 1; x < region.X1; ++x)
    {
      const toontest::RGB& a = image.At(x - 1, y);
      const toontest::RGB& b = image.At(x, y);
      int step = 0;
      for (int c = 0; c < 3; ++c)
      {
        step = std::max(step, std::abs(int(a[c]) - int(b[c])));
      }
      if (a != white && b != white && step > MinimumStep)
      {
        columns.push_back(x);
      }
    }
    rows.push_back(columns);
  }
  std::map<size_t, int> counts;
  for (const auto& columns : rows)
  {
    ++counts[columns.size()];
  }
  size_t mode = 0;
  int best = 0;
  for (const auto& entry : counts)
  {
    if (entry.first > 0 && entry.second > best)
    {
      mode = entry.first;
      best = entry.second;
    }
  }
  Roughness r;
  r.Boundaries = static_cast<int>(mode);
  r.Rows = best;
  for (size_t k = 0; k < mode; ++k)
  {
    int lo = image.Width;
    int hi = -1;
    for (const auto& columns : rows)
    {
      if (columns.size() == mode)
      {
        lo = std::min(lo, columns[k]);
        hi = std::max(hi, columns[k]);
      }
    }
    r.Mean += static_cast<double>(hi - lo) / mode;
    r.Largest = std::max(r.Largest, static_cast<double>(hi - lo));
  }
  return r;
}

void Print(const char* name, const Roughness& r)
{
  std::cout << "  " << name << ": " << r.Boundaries << " band boundaries in " << r.Rows
            << " rows, spread " << r.Mean << " px on average, " << r.Largest << " px at most\n";
}
}

int TestToonCoarseShellShading(int argc, char* argv[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  auto shell = toonfem::MakeCylinderShell(8, 2);
  vtkNew<vtkToonSurfaceFilter> uniform;
  uniform->SetInputData(shell);
  uniform->AngleWeightedNormalsOff();
  vtkNew<vtkToonSurfaceFilter> weighted;
  weighted->SetInputData(shell);
  weighted->AngleWeightedNormalsOn();

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(uniform->GetOutputPort(vtkToonSurfaceFilter::ShadingSurfacePort));
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.95, 0.6, 0.3);
  actor->GetProperty()->SetAmbient(0.0);
  actor->GetProperty()->SetDiffuse(1.0);
  actor->GetProperty()->SetSpecular(0.0);
  vtkNew<vtkDistanceBinnedToonPainter> painter;
  painter->GetBandMapping()->SetRange(6.0, 6.0);
  bool ok = painter->Attach(actor);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->AddActor(actor);
  auto window = toontest::MakeWindow(300, 300);
  window->AddRenderer(renderer);
  toontest::UseSideLight(renderer, -1.0, 0.0, 0.4);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.0, 7.0, 0.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(30.0);
  renderer->ResetCameraClippingRange();

  // The middle rows of the shell, away from its top and bottom edges.
  window->Render();
  toontest::Region region = toontest::ScreenRegion(renderer, actor->GetBounds(), 0);
  const int margin = (region.Y1 - region.Y0) / 8;
  region.Y0 += margin;
  region.Y1 -= margin;

  actor->GetProperty()->SetInterpolationToGouraud();
  const toontest::Image gouraud = toontest::Capture(window);
  actor->GetProperty()->SetInterpolationToPhong();
  const toontest::Image phong = toontest::Capture(window);
  int different = 0;
  for (size_t p = 0; p < gouraud.Pixels.size(); ++p)
  {
    different += gouraud.Pixels[p] != phong.Pixels[p] ? 1 : 0;
  }
  std::cout << "  Gouraud and Phong: " << different << " pixels differ\n";
  ok &= toontest::Check(different == 0, "Phong gives Gouraud's picture: no remedy");

  actor->GetProperty()->SetInterpolationToGouraud();
  const Roughness once = Measure(gouraud, region);
  mapper->SetInputConnection(weighted->GetOutputPort(vtkToonSurfaceFilter::ShadingSurfacePort));
  const Roughness angle = Measure(toontest::Capture(window), region);
  Print("each triangle once", once);
  Print("angle-weighted", angle);
  ok &= toontest::Check(once.Boundaries >= 4 && angle.Boundaries == once.Boundaries,
    "both show the same band boundaries, at least 4");
  ok &=
    toontest::Check(once.Largest >= 4.0, "counting each triangle once zig-zags by 4 px or more");
  ok &= toontest::Check(angle.Largest <= 2.0 && angle.Mean <= 0.5 * once.Mean,
    "angle weights make the boundaries straight: at most 2 px, half the spread or less");

  // The picture: each triangle once on the left, angle-weighted on the right.
  vtkNew<vtkPolyDataMapper> leftMapper;
  leftMapper->SetInputConnection(uniform->GetOutputPort(vtkToonSurfaceFilter::ShadingSurfacePort));
  vtkNew<vtkActor> left;
  left->SetMapper(leftMapper);
  left->SetProperty(actor->GetProperty());
  ok &= painter->Attach(left);
  vtkNew<vtkRenderer> leftRenderer;
  leftRenderer->SetBackground(1.0, 1.0, 1.0);
  leftRenderer->AddActor(left);
  leftRenderer->SetActiveCamera(camera);
  toontest::UseSideLight(leftRenderer, -1.0, 0.0, 0.4);
  leftRenderer->SetViewport(0.0, 0.0, 0.5, 1.0);
  renderer->SetViewport(0.5, 0.0, 1.0, 1.0);
  window->AddRenderer(leftRenderer);
  window->SetSize(600, 300);
  window->Render();
  ok &= toontest::Check(toontest::CompareWithBaseline(argc, argv, window),
    "the picture matches the baseline TestToonCoarseShellShading.png");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
