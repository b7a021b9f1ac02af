// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Line width follows camera distance, as the mapping predicts. Two planes facing the camera,
// one near and one far, get silhouette-actor outlines (their borders); two spheres, near
// and far, get hull outlines. The mapping is K / d with K = 24. The checks, in words:
// - each outline's width is the mapping's value for its distance (GetLastWidth());
// - the width measured on screen, as the run of outline pixels (at least half covered by
//   the line: its long edges cover partial pixels) across a straight border of
//   each plane (top and left), is that width to within 1 pixel, near and far, so the near to
//   far ratio of the measured widths is the mapping's ratio to within a pixel;
// - along each border every column (row) has that run: no stippling, no gap where the line
//   lies on the plane;
// - the hull's thickness measured beyond each sphere's contour, left and right, is the
//   mapping's width to within 1 pixel.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkToonHullActor.h"
#include "vtkToonSilhouetteActor.h"

#include "vtkToonOutlineTestUtilities.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
vtkSmartPointer<vtkActor> MakeActor(vtkAlgorithmOutput* port)
{
  return toonoutline::MakeActor(port, 0.3, 0.6, 0.9);
}

int Median(std::vector<int> values)
{
  if (values.empty())
  {
    return 0;
  }
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

// Runs of outline pixels across the plane's top border (scanning down each column) and its
// left border (scanning right along each row), over the middle of each border.
struct BorderRuns
{
  std::vector<int> Top;
  std::vector<int> Left;
};

BorderRuns MeasureBorders(const toontest::Image& image,
  const toontest::Region& region,
  const std::function<bool(const toontest::RGB&)>& isOutline)
{
  BorderRuns runs;
  const int w = region.X1 - region.X0;
  const int h = region.Y1 - region.Y0;
  for (int x = region.X0 + w / 5; x < region.X1 - w / 5; ++x)
  {
    int px = x;
    int py = std::min(image.Height - 1, region.Y1 + 4);
    runs.Top.push_back(toonoutline::FindFirst(image, px, py, 0, -1, isOutline)
        ? toonoutline::RunLength(image, px, py, 0, -1, isOutline)
        : 0);
  }
  for (int y = region.Y0 + h / 5; y < region.Y1 - h / 5; ++y)
  {
    int px = std::max(0, region.X0 - 4);
    int py = y;
    runs.Left.push_back(toonoutline::FindFirst(image, px, py, 1, 0, isOutline)
        ? toonoutline::RunLength(image, px, py, 1, 0, isOutline)
        : 0);
  }
  return runs;
}

bool AllWithin(const std::vector<int>& runs, int value, int tolerance)
{
  return !runs.empty() &&
    std::all_of(runs.begin(),
      runs.end(),
      [&](int run) { return run > 0 && std::abs(run - value) <= tolerance; });
}
}

int TestToonOutlineWidth(int, char*[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  constexpr double K = 24.0;
  const toontest::RGB red = { 255, 0, 0 };
  // At least half the line's colour: a line pixel that is at least half covered.
  const auto isOutline = toonoutline::IsColour(red, 127);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  auto window = toonoutline::MakeWindowWith(renderer, 500, 300);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.0, 0.0, 0.0);
  camera->SetFocalPoint(0.0, 0.0, -1.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetViewAngle(30.0);

  bool ok = true;

  // Silhouette actor: borders of two planes facing the camera.
  {
    vtkNew<vtkPlaneSource> nearPlane;
    nearPlane->SetOrigin(-1.4, -0.5, -4.0);
    nearPlane->SetPoint1(-0.4, -0.5, -4.0);
    nearPlane->SetPoint2(-1.4, 0.5, -4.0);
    vtkNew<vtkPlaneSource> farPlane;
    farPlane->SetOrigin(1.5, -1.0, -12.0);
    farPlane->SetPoint1(3.5, -1.0, -12.0);
    farPlane->SetPoint2(1.5, 1.0, -12.0);
    auto nearActor = MakeActor(nearPlane->GetOutputPort());
    auto farActor = MakeActor(farPlane->GetOutputPort());
    vtkNew<vtkToonSilhouetteActor> nearOutline;
    vtkNew<vtkToonSilhouetteActor> farOutline;
    nearOutline->SetShadedActor(nearActor);
    farOutline->SetShadedActor(farActor);
    // One mapping for both, as a command-line tool would share it.
    farOutline->SetWidthMapping(nearOutline->GetWidthMapping());
    nearOutline->GetWidthMapping()->SetK(K);
    nearOutline->SetMinimumWidth(1.0);
    nearOutline->SetMaximumWidth(8.0);
    for (vtkToonSilhouetteActor* outline : { nearOutline.Get(), farOutline.Get() })
    {
      outline->SetOutlineColor(1.0, 0.0, 0.0);
    }
    renderer->AddActor(nearActor);
    renderer->AddActor(farActor);
    renderer->AddActor(nearOutline);
    renderer->AddActor(farOutline);
    renderer->ResetCameraClippingRange();

    const toontest::Image image = toontest::Capture(window);
    const double nearWidth = nearOutline->GetLastWidth(renderer);
    const double farWidth = farOutline->GetLastWidth(renderer);
    const double nearDistance = nearOutline->GetLastDistance(renderer);
    const double farDistance = farOutline->GetLastDistance(renderer);

    const auto nearRuns =
      MeasureBorders(image, toontest::ScreenRegion(renderer, nearActor->GetBounds(), 0), isOutline);
    const auto farRuns =
      MeasureBorders(image, toontest::ScreenRegion(renderer, farActor->GetBounds(), 0), isOutline);
    const int nearTop = Median(nearRuns.Top);
    const int nearLeft = Median(nearRuns.Left);
    const int farTop = Median(farRuns.Top);
    const int farLeft = Median(farRuns.Left);
    std::cout << "  near plane: distance " << nearDistance << ", width " << nearWidth
              << " px, measured " << nearTop << " (top) and " << nearLeft << " (left)\n"
              << "  far plane:  distance " << farDistance << ", width " << farWidth
              << " px, measured " << farTop << " (top) and " << farLeft << " (left)\n"
              << "  ratio near/far: mapping " << nearWidth / farWidth << ", measured "
              << static_cast<double>(nearTop) / std::max(1, farTop) << "\n";

    ok &= toontest::Check(
      std::abs(nearWidth - K / nearDistance) < 1e-9 && std::abs(farWidth - K / farDistance) < 1e-9,
      "each silhouette outline's width is K / d for its distance");
    ok &= toontest::Check(nearWidth > farWidth + 3.0, "the near outline is thicker than the far");
    ok &=
      toontest::Check(std::abs(nearTop - nearWidth) <= 1.0 && std::abs(nearLeft - nearWidth) <= 1.0,
        "the near border's measured width is the mapping's, to within 1 px");
    ok &= toontest::Check(std::abs(farTop - farWidth) <= 1.0 && std::abs(farLeft - farWidth) <= 1.0,
      "the far border's measured width is the mapping's, to within 1 px");
    // Widths measured to +-1 px bound the ratio: (near - 1) / (far + 1) .. (near + 1) / (far - 1).
    const double ratio = nearWidth / farWidth;
    ok &= toontest::Check((nearTop - 1.0) / (farTop + 1.0) <= ratio &&
        (farTop <= 1 || ratio <= (nearTop + 1.0) / (farTop - 1.0)),
      "the mapping's near/far ratio lies within the measured widths' ratio, each +-1 px");
    ok &=
      toontest::Check(AllWithin(nearRuns.Top, nearTop, 1) && AllWithin(nearRuns.Left, nearLeft, 1),
        "every column and row across the near borders has the line, the same width: no stippling");
    ok &= toontest::Check(AllWithin(farRuns.Top, farTop, 1) && AllWithin(farRuns.Left, farLeft, 1),
      "every column and row across the far borders has the line, the same width: no stippling");

    renderer->RemoveAllViewProps();
  }

  // Hull actor: two spheres.
  {
    vtkNew<vtkSphereSource> nearSphere;
    nearSphere->SetCenter(-1.0, 0.0, -4.5);
    nearSphere->SetRadius(0.8);
    nearSphere->SetThetaResolution(96);
    nearSphere->SetPhiResolution(96);
    vtkNew<vtkSphereSource> farSphere;
    farSphere->SetCenter(2.5, 0.0, -12.0);
    farSphere->SetRadius(1.2);
    farSphere->SetThetaResolution(96);
    farSphere->SetPhiResolution(96);
    auto nearActor = MakeActor(nearSphere->GetOutputPort());
    auto farActor = MakeActor(farSphere->GetOutputPort());
    vtkNew<vtkToonHullActor> nearHull;
    vtkNew<vtkToonHullActor> farHull;
    nearHull->SetShadedActor(nearActor);
    farHull->SetShadedActor(farActor);
    farHull->SetWidthMapping(nearHull->GetWidthMapping());
    nearHull->GetWidthMapping()->SetK(K);
    nearHull->SetMinimumWidth(1.0);
    nearHull->SetMaximumWidth(8.0);
    nearHull->SetOutlineColor(1.0, 0.0, 0.0);
    farHull->SetOutlineColor(1.0, 0.0, 0.0);
    renderer->AddActor(nearActor);
    renderer->AddActor(farActor);
    renderer->AddActor(nearHull);
    renderer->AddActor(farHull);
    renderer->ResetCameraClippingRange();

    const toontest::Image image = toontest::Capture(window);
    struct Measured
    {
      double Width;
      int Left, Right;
    };
    auto measure = [&](vtkActor* actor, vtkToonHullActor* hull)
    {
      const toontest::Region region = toontest::ScreenRegion(renderer, actor->GetBounds(), 0);
      const int row = (region.Y0 + region.Y1) / 2;
      int lx = std::max(0, region.X0 - 12), ly = row;
      int rx = std::min(image.Width - 1, region.X1 + 12), ry = row;
      Measured m;
      m.Width = hull->GetLastWidth(renderer);
      m.Left = toonoutline::FindFirst(image, lx, ly, 1, 0, isOutline)
        ? toonoutline::RunLength(image, lx, ly, 1, 0, isOutline)
        : 0;
      m.Right = toonoutline::FindFirst(image, rx, ry, -1, 0, isOutline)
        ? toonoutline::RunLength(image, rx, ry, -1, 0, isOutline)
        : 0;
      return m;
    };
    const Measured nearM = measure(nearActor, nearHull);
    const Measured farM = measure(farActor, farHull);
    std::cout << "  near sphere: distance " << nearHull->GetLastDistance(renderer) << ", width "
              << nearM.Width << " px, measured " << nearM.Left << " (left) and " << nearM.Right
              << " (right)\n"
              << "  far sphere:  distance " << farHull->GetLastDistance(renderer) << ", width "
              << farM.Width << " px, measured " << farM.Left << " (left) and " << farM.Right
              << " (right)\n";
    ok &= toontest::Check(nearM.Width > farM.Width + 3.0, "the near hull is thicker than the far");
    ok &= toontest::Check(
      std::abs(nearM.Left - nearM.Width) <= 1.0 && std::abs(nearM.Right - nearM.Width) <= 1.0,
      "the near hull's measured thickness is the mapping's width, to within 1 px");
    ok &= toontest::Check(
      std::abs(farM.Left - farM.Width) <= 1.0 && std::abs(farM.Right - farM.Width) <= 1.0,
      "the far hull's measured thickness is the mapping's width, to within 1 px");
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
