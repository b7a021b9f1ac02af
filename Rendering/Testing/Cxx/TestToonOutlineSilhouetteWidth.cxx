// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Silhouette lines show their whole width, outside the object. Two spheres, near and far, get
// silhouette-actor outlines, and a plane facing the camera gets its border outlined. The
// mapping is K / d with K = 40. The checks, in words:
// - on each sphere, scanning out from its centre left, right, up and down, the run of
//   outline pixels between the sphere's pixels and the background is the mapping's width to
//   within 1 pixel, near and far (drawn on the silhouette, as before, the surface beside it
//   hid about half), so the near to far ratio of the measured widths is the mapping's ratio
//   to within a pixel each;
// - along those and the four diagonal scans the line touches the sphere and lies outside
//   it (at most one pixel of a run inside the sphere's own pixels), and no background pixel
//   lies between line and sphere anywhere along the sphere's contour;
// - the plane's border is not moved: its line is centred on the border, to within 1 pixel,
//   and only silhouette lines are in the moved set (GetSilhouetteLines());
// - a run counts the pixels at least half covered by the line (its long edges cover partial
//   pixels, so one soft pixel may lie between a run and the background);
// - a sphere wound inside out (its polygons reversed) is outlined the same way: the line
//   still moves away from the object, not into it;
// - so is a sphere whose model coordinates are 100 times larger, its actor scaled back (its
//   lines then span over 30 units, where VTK would shift and scale the line points' buffer
//   apart from the model-coordinate arrays the line shift reads).
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkReverseSense.h"
#include "vtkSphereSource.h"
#include "vtkToonSilhouetteActor.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include "vtkToonOutlineTestUtilities.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace
{
vtkSmartPointer<vtkActor> MakeActor(vtkAlgorithmOutput* port)
{
  auto actor = toonoutline::MakeActor(port, 0.3, 0.6, 0.9);
  // Unlit and flat, so that no shade of it can be mistaken for the outline or background.
  actor->GetProperty()->LightingOff();
  return actor;
}

// What one scan from inside an object out to the background finds.
struct Scan
{
  int Run = 0;          // consecutive outline pixels after the object's colour
  int Inside = 0;       // how many of them lie inside the object's own pixels
  bool Touches = false; // the pixel before the run is the object's colour, not background
  bool Ends = false;    // the pixel after the run is background
};

Scan ScanOut(const toontest::Image& image,
  const toonoutline::Mask& object,
  int x,
  int y,
  int dx,
  int dy,
  const std::function<bool(const toontest::RGB&)>& isOutline,
  const std::function<bool(const toontest::RGB&)>& isBackground)
{
  Scan scan;
  auto inImage = [&](int px, int py)
  { return px >= 0 && py >= 0 && px < image.Width && py < image.Height; };
  // Through the object's colour up to the first outline (or background) pixel.
  while (inImage(x, y) && !isOutline(image.At(x, y)) && !isBackground(image.At(x, y)))
  {
    x += dx;
    y += dy;
  }
  if (!inImage(x, y) || !isOutline(image.At(x, y)))
  {
    return scan;
  }
  scan.Touches = inImage(x - dx, y - dy) && !isBackground(image.At(x - dx, y - dy));
  while (inImage(x, y) && isOutline(image.At(x, y)))
  {
    ++scan.Run;
    scan.Inside += object.At(x, y) ? 1 : 0;
    x += dx;
    y += dy;
  }
  // The line's soft outer edge: a pixel it covers less than half.
  if (inImage(x, y) && !isBackground(image.At(x, y)))
  {
    x += dx;
    y += dy;
  }
  scan.Ends = inImage(x, y) && isBackground(image.At(x, y));
  return scan;
}

struct Direction
{
  int DX, DY;
  const char* Name;
};
// The first four are along the screen axes, where a run of pixels is a width in pixels.
constexpr int AxisDirections = 4;
const Direction Directions[] = { { 1, 0, "right" },
  { -1, 0, "left" },
  { 0, 1, "up" },
  { 0, -1, "down" },
  { 1, 1, "upper right" },
  { -1, 1, "upper left" },
  { 1, -1, "lower right" },
  { -1, -1, "lower left" } };

// The scans of one sphere from its centre, in the order of Directions.
struct SphereScans
{
  std::vector<Scan> Scans;
  double Median = 0.0; // the median run along the axes
  int Gaps = 0;        // contour pixels with background next to them outside the sphere
};

SphereScans MeasureSphere(vtkRenderer* renderer,
  const toontest::Image& image,
  const toonoutline::Mask& object,
  const double centre[3],
  const std::function<bool(const toontest::RGB&)>& isOutline,
  const std::function<bool(const toontest::RGB&)>& isBackground)
{
  renderer->SetWorldPoint(centre[0], centre[1], centre[2], 1.0);
  renderer->WorldToDisplay();
  const double* d = renderer->GetDisplayPoint();
  const int cx = static_cast<int>(std::lround(d[0]));
  const int cy = static_cast<int>(std::lround(d[1]));
  SphereScans scans;
  std::vector<int> axis;
  for (const Direction& direction : Directions)
  {
    scans.Scans.push_back(
      ScanOut(image, object, cx, cy, direction.DX, direction.DY, isOutline, isBackground));
    if (axis.size() < AxisDirections)
    {
      axis.push_back(scans.Scans.back().Run);
    }
  }
  std::sort(axis.begin(), axis.end());
  scans.Median = 0.5 * (axis[1] + axis[2]);
  scans.Gaps = toonoutline::CountGaps(toonoutline::Boundary(object), object, image, isBackground);
  return scans;
}

void Print(const char* name, double distance, double width, const SphereScans& scans)
{
  std::cout << "  " << name << " sphere: distance " << distance << ", width " << width
            << " px; runs of outline pixels";
  for (size_t i = 0; i < scans.Scans.size(); ++i)
  {
    std::cout << (i ? ", " : " ") << Directions[i].Name << " " << scans.Scans[i].Run;
    if (scans.Scans[i].Inside)
    {
      std::cout << " (" << scans.Scans[i].Inside << " inside)";
    }
    if (!scans.Scans[i].Touches)
    {
      std::cout << " (gap)";
    }
  }
  std::cout << "; " << scans.Gaps << " contour pixels next to background\n";
}

// Every axis run ends on background and is the width to within 1 pixel.
bool WidthsMatch(const SphereScans& scans, double width)
{
  return std::all_of(scans.Scans.begin(),
    scans.Scans.begin() + AxisDirections,
    [width](const Scan& scan) { return scan.Ends && std::abs(scan.Run - width) <= 1.0; });
}

// Every run touches the sphere and lies outside it, and nothing separates them elsewhere.
bool LiesOutside(const SphereScans& scans)
{
  return scans.Gaps == 0 &&
    std::all_of(scans.Scans.begin(),
      scans.Scans.end(),
      [](const Scan& scan) { return scan.Touches && scan.Inside <= 1; });
}
}

int TestToonOutlineSilhouetteWidth(int, char*[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  constexpr double K = 40.0;
  const toontest::RGB red = { 255, 0, 0 };
  const toontest::RGB white = { 255, 255, 255 };
  // At least half the line's colour: a line pixel that is at least half covered.
  const auto isOutline = toonoutline::IsColour(red, 127);
  const auto isBackground = toonoutline::IsColour(white, 2);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  auto window = toonoutline::MakeWindowWith(renderer, 600, 400);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.0, 0.0, 0.0);
  camera->SetFocalPoint(0.0, 0.0, -1.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetViewAngle(30.0);

  const double nearCentre[3] = { -0.9, 0.2, -4.5 };
  const double farCentre[3] = { 2.2, 0.5, -12.0 };
  vtkNew<vtkSphereSource> nearSphere;
  nearSphere->SetCenter(nearCentre[0], nearCentre[1], nearCentre[2]);
  nearSphere->SetRadius(0.7);
  vtkNew<vtkSphereSource> farSphere;
  farSphere->SetCenter(farCentre[0], farCentre[1], farCentre[2]);
  farSphere->SetRadius(1.4);
  for (vtkSphereSource* sphere : { nearSphere.Get(), farSphere.Get() })
  {
    sphere->SetThetaResolution(96);
    sphere->SetPhiResolution(96);
  }
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(0.1, -1.5, -6.0);
  plane->SetPoint1(1.1, -1.5, -6.0);
  plane->SetPoint2(0.1, -0.8, -6.0);
  const double borderPoint[3] = { 0.6, -0.8, -6.0 }; // the middle of the top border

  auto nearActor = MakeActor(nearSphere->GetOutputPort());
  auto farActor = MakeActor(farSphere->GetOutputPort());
  auto planeActor = MakeActor(plane->GetOutputPort());
  vtkNew<vtkToonSilhouetteActor> nearOutline;
  vtkNew<vtkToonSilhouetteActor> farOutline;
  vtkNew<vtkToonSilhouetteActor> planeOutline;
  nearOutline->SetShadedActor(nearActor);
  farOutline->SetShadedActor(farActor);
  planeOutline->SetShadedActor(planeActor);
  nearOutline->GetWidthMapping()->SetK(K);
  nearOutline->SetMinimumWidth(1.0);
  nearOutline->SetMaximumWidth(12.0);
  const std::vector<vtkToonSilhouetteActor*> outlines = { nearOutline, farOutline, planeOutline };
  for (vtkToonSilhouetteActor* outline : outlines)
  {
    // One mapping for all, as a command-line tool would share it.
    outline->SetWidthMapping(nearOutline->GetWidthMapping());
    outline->SetOutlineColor(1.0, 0.0, 0.0);
  }
  for (vtkActor* actor : { nearActor.Get(), farActor.Get(), planeActor.Get() })
  {
    renderer->AddActor(actor);
  }
  for (vtkToonSilhouetteActor* outline : outlines)
  {
    renderer->AddActor(outline);
  }
  // The clipping range as tight as the scene allows. VTK's own reset pads the range so much
  // here (the camera sits inside the padded bounds) that the near plane lands at a
  // thousandth of the far one; the depth buffer is then so coarse at the spheres that the
  // lines' coincident offset alone lifts a line in front of the surface beside it, which a
  // scene framed as usual does not allow.
  camera->SetClippingRange(3.5, 14.0);

  window->Render();
  toonoutline::Mask nearMask = toonoutline::ObjectMask(window, renderer, { nearActor });
  const toonoutline::Mask farMask = toonoutline::ObjectMask(window, renderer, { farActor });

  auto measure = [&](const std::string& how)
  {
    std::cout << " " << how << ":\n";
    const toontest::Image image = toontest::Capture(window);
    const double nearWidth = nearOutline->GetLastWidth(renderer);
    const double farWidth = farOutline->GetLastWidth(renderer);
    const SphereScans nearM =
      MeasureSphere(renderer, image, nearMask, nearCentre, isOutline, isBackground);
    const SphereScans farM =
      MeasureSphere(renderer, image, farMask, farCentre, isOutline, isBackground);
    Print("near", nearOutline->GetLastDistance(renderer), nearWidth, nearM);
    Print("far", farOutline->GetLastDistance(renderer), farWidth, farM);
    std::cout << "  ratio near/far: mapping " << nearWidth / farWidth
              << ", measured (medians along the axes) " << nearM.Median / std::max(1.0, farM.Median)
              << "\n";

    // The plane's top border, scanned down each column over its middle: where the run of
    // outline pixels is centred, against the border's own row.
    const toontest::Region region = toontest::ScreenRegion(renderer, planeActor->GetBounds(), 0);
    renderer->SetWorldPoint(borderPoint[0], borderPoint[1], borderPoint[2], 1.0);
    renderer->WorldToDisplay();
    const double borderRow = renderer->GetDisplayPoint()[1];
    std::vector<double> centres;
    const int w = region.X1 - region.X0;
    for (int x = region.X0 + w / 4; x < region.X1 - w / 4; ++x)
    {
      int px = x;
      int py = std::min(image.Height - 1, region.Y1 + 12);
      if (toonoutline::FindFirst(image, px, py, 0, -1, isOutline))
      {
        const int run = toonoutline::RunLength(image, px, py, 0, -1, isOutline);
        // Rows py down to py - run + 1, each centred half a pixel above its index.
        centres.push_back(py + 1.0 - 0.5 * run);
      }
    }
    std::sort(centres.begin(), centres.end());
    const double borderCentre = centres.empty() ? -1e9 : centres[centres.size() / 2];
    std::cout << "  plane border: at row " << borderRow << ", its line centred at row "
              << borderCentre << " (width " << planeOutline->GetLastWidth(renderer) << " px)\n";

    const std::string when = " (" + how + ")";
    bool all = true;
    all &= toontest::Check(nearWidth > farWidth + 3.0, "the near outline is thicker than the far");
    all &= toontest::Check(WidthsMatch(nearM, nearWidth),
      "the near sphere's silhouette line is the mapping's width left, right, up and down, to "
      "within 1 px" +
        when);
    all &= toontest::Check(WidthsMatch(farM, farWidth),
      "the far sphere's silhouette line is the mapping's width left, right, up and down, to "
      "within 1 px" +
        when);
    // Widths measured to +-1 px bound the ratio: (near - 1) / (far + 1) .. (near + 1) / (far - 1).
    const double ratio = nearWidth / farWidth;
    all &= toontest::Check((nearM.Median - 1.0) / (farM.Median + 1.0) <= ratio &&
        (farM.Median <= 1.0 || ratio <= (nearM.Median + 1.0) / (farM.Median - 1.0)),
      "the mapping's near/far ratio lies within the measured widths' ratio, each +-1 px" + when);
    all &= toontest::Check(LiesOutside(nearM) && LiesOutside(farM),
      "the silhouette lines touch their spheres all round and lie outside them (at most 1 px "
      "inside, in eight directions)" +
        when);
    all &= toontest::Check(std::abs(borderCentre - borderRow) <= 1.0,
      "the plane's border line stays centred on the border, to within 1 px" + when);
    return all;
  };

  bool ok = measure("as drawn");
  const vtkIdType silhouettes = nearOutline->GetSilhouetteLines()->GetNumberOfLines();
  const vtkIdType planeShifted = planeOutline->GetSilhouetteLines()->GetNumberOfLines();
  std::cout << "  moved lines: near sphere " << silhouettes << " of "
            << nearOutline->GetLines()->GetNumberOfLines() << ", plane " << planeShifted << " of "
            << planeOutline->GetLines()->GetNumberOfLines() << "\n";
  ok &=
    toontest::Check(silhouettes > 0 && silhouettes == nearOutline->GetLines()->GetNumberOfLines(),
      "every line of a sphere is a silhouette line, and all of them are moved");
  ok &= toontest::Check(planeShifted == 0 && planeOutline->GetLines()->GetNumberOfLines() == 4,
    "the plane's 4 border lines are not moved");

  // The near sphere wound inside out: its mask is the same, its outline must be too.
  vtkNew<vtkReverseSense> reverse;
  reverse->SetInputConnection(nearSphere->GetOutputPort());
  reverse->ReverseCellsOn();
  reverse->ReverseNormalsOn();
  nearActor->GetMapper()->SetInputConnection(reverse->GetOutputPort());
  nearMask = toonoutline::ObjectMask(window, renderer, { nearActor });
  ok &= measure("the near sphere wound inside out");

  // The near sphere in model coordinates 100 times larger, its actor scaled back: the same
  // picture.
  vtkNew<vtkTransform> grow;
  grow->Scale(100.0, 100.0, 100.0);
  vtkNew<vtkTransformPolyDataFilter> large;
  large->SetInputConnection(nearSphere->GetOutputPort());
  large->SetTransform(grow);
  nearActor->GetMapper()->SetInputConnection(large->GetOutputPort());
  nearActor->SetScale(0.01);
  nearMask = toonoutline::ObjectMask(window, renderer, { nearActor });
  ok &= measure("the near sphere's model 100 times larger, its actor scaled back");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
