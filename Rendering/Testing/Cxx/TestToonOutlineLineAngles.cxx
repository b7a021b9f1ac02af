// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Outline lines are as wide on screen in every direction, and a fractional width shows as
// fractional. Five squares in a row, turned by 0, 22.5, 45, 67.5 and 90 degrees about the
// view axis, get silhouette-actor outlines of their border lines (unlit white squares on
// white, red lines, a parallel camera). The width across a line is measured as the ink it
// lays down: over a strip along the middle of each square's top edge, the red share of every
// pixel (1 - green / 255, the ink's alpha over white) summed, divided by the strip's length.
// The checks, in words:
// - at each width (1.5, 2.2, 2.4, 2.6, 2.8, 3.3 pixels), every direction measures the mapped
//   width to within 0.3 px, so the five directions also agree with each other to within that
//   (OpenGL's own wide lines are up to 1.4 times thinner at 45 degrees);
// - from 2.2 to 2.8 pixels in steps of 0.2 the measured width grows by 0.2 (to within
//   0.08 px) at every step, rather than in whole-pixel jumps;
// - the picture at 3.3 pixels matches its baseline.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkToonDistanceMapping.h"
#include "vtkToonSilhouetteActor.h"

#include "vtkToonOutlineTestUtilities.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace
{
constexpr double Angles[] = { 0.0, 22.5, 45.0, 67.5, 90.0 };
constexpr int SquareCount = 5;
// The squares' side and spacing in world units; the camera shows PixelsPerUnit pixels a unit.
constexpr double Side = 1.0;
constexpr double Spacing = 1.6;
constexpr double PixelsPerUnit = 100.0;

// The width across the line along the top edge of a square centred at `centre` (world) and
// turned by `degrees`, measured over the edge's middle half.
double MeasureWidth(vtkRenderer* renderer,
  const toontest::Image& image,
  const double centre[2],
  double degrees,
  double width)
{
  const double a = vtkMath::RadiansFromDegrees(degrees);
  // The edge's middle on screen, in display coordinates.
  renderer->SetWorldPoint(
    centre[0] - 0.5 * Side * std::sin(a), centre[1] + 0.5 * Side * std::cos(a), 0.0, 1.0);
  renderer->WorldToDisplay();
  const double* middle = renderer->GetDisplayPoint();
  return toonoutline::InkAcross(
    image, middle[0], middle[1], degrees, 0.25 * Side * PixelsPerUnit, 0.5 * width + 3.0);
}
}

int TestToonOutlineLineAngles(int argc, char* argv[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  const int width = static_cast<int>(SquareCount * Spacing * PixelsPerUnit);
  const int height = static_cast<int>(1.8 * PixelsPerUnit);
  auto window = toonoutline::MakeWindowWith(renderer, width, height);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetParallelScale(0.5 * height / PixelsPerUnit);
  camera->SetPosition(0.0, 0.0, 10.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetClippingRange(5.0, 15.0);

  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-0.5 * Side, -0.5 * Side, 0.0);
  plane->SetPoint1(0.5 * Side, -0.5 * Side, 0.0);
  plane->SetPoint2(-0.5 * Side, 0.5 * Side, 0.0);
  std::vector<vtkSmartPointer<vtkToonSilhouetteActor>> outlines;
  std::vector<std::array<double, 2>> centres;
  vtkNew<vtkToonDistanceMapping> mapping;
  for (int i = 0; i < SquareCount; ++i)
  {
    auto square = toonoutline::MakeActor(plane->GetOutputPort(), 1.0, 1.0, 1.0);
    // Unlit white on white: every pixel that is not pure white is ink.
    square->GetProperty()->LightingOff();
    const double x = (i - 0.5 * (SquareCount - 1)) * Spacing;
    square->SetPosition(x, -0.1, 0.0);
    square->RotateZ(Angles[i]);
    centres.push_back({ x, -0.1 });
    renderer->AddActor(square);
    auto outline = vtkSmartPointer<vtkToonSilhouetteActor>::New();
    outline->SetShadedActor(square);
    outline->SetWidthMapping(mapping);
    outline->SetOutlineColor(1.0, 0.0, 0.0);
    renderer->AddActor(outline);
    outlines.push_back(outline);
  }

  bool ok = true;
  const double widths[] = { 1.5, 2.2, 2.4, 2.6, 2.8, 3.3 };
  std::vector<double> means;
  for (double w : widths)
  {
    // A range of one value: the mapping gives w at every distance.
    mapping->SetRange(w, w);
    const toontest::Image image = toontest::Capture(window);
    double measured[SquareCount];
    std::cout << "  width " << w << " px, measured across:";
    for (int i = 0; i < SquareCount; ++i)
    {
      measured[i] = MeasureWidth(renderer, image, centres[i].data(), Angles[i], w);
      std::cout << " " << Angles[i] << " deg " << measured[i] << (i + 1 < SquareCount ? "," : "\n");
    }
    const double lo = *std::min_element(measured, measured + SquareCount);
    const double hi = *std::max_element(measured, measured + SquareCount);
    double sum = 0.0;
    for (int i = 0; i < SquareCount; ++i)
    {
      sum += measured[i];
      ok &= toontest::Check(
        std::abs(measured[i] - w) <= 0.3 && outlines[i]->GetLastWidth(renderer) == w,
        "the line at " + std::to_string(Angles[i]) + " degrees is " + std::to_string(w) +
          " px wide across, to within 0.3 px");
    }
    std::cout << "  spread over the directions " << hi - lo << " px\n";
    ok &= toontest::Check(hi - lo <= 0.3,
      "the five directions measure the same width to within 0.3 px at " + std::to_string(w) +
        " px");
    means.push_back(sum / SquareCount);
  }
  // Widths 2.2, 2.4, 2.6, 2.8 are means[1..4].
  for (int i = 1; i < 4; ++i)
  {
    const double step = means[i + 1] - means[i];
    std::cout << "  from " << widths[i] << " to " << widths[i + 1] << " px the mean width grows by "
              << step << " px\n";
    ok &= toontest::Check(std::abs(step - 0.2) <= 0.08,
      "a width 0.2 px larger draws 0.2 px wider (to within 0.08), from " +
        std::to_string(widths[i]) + " px: fractional widths show as fractional");
  }

  mapping->SetRange(3.3, 3.3);
  window->Render();
  ok &= toontest::Check(toontest::CompareWithBaseline(argc, argv, window),
    "the picture of the five turned squares matches its baseline");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
