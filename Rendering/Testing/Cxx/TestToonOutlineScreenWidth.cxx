// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// The screen outline's line width follows each pixel's camera distance, as the mapping
// predicts. Two planes face the camera, one near (distance about 4) and one far (about 12);
// the mapping is K / d with K = 30, clamped to [1, 8]. The checks, in words:
// - the width measured on screen, as the run of outline pixels across the middle of each
//   plane's top and left borders, is the mapping's width at that border's distance
//   (ComputeWidth()) to within 1 pixel (lines are an odd number of pixels wide);
// - the near line is thicker than the far one by at least 3 pixels, and the mapping's
//   near/far ratio lies within the measured widths' ratio, each +-1 px;
// - the first check is made on the window's first frame, which is the same picture, pixel
//   for pixel, as its second;
// - in the distance reference's scene-size unit (a scene size of 2 world units), the
//   distances halve and the widths double, clamped at 8: measured again, to within 1 px;
// - so are the linear and logarithmic mappings' widths (near 3, far 14, in world units);
// - with the mapping clamped to [1, 1] (the pass then inks the seeds without its dilation
//   stage), every border is exactly 1 pixel wide, where the mappings above drew wider ones.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkToonOutline.h"
#include "vtkToonScreenOutlinePass.h"

#include "vtkToonOutlineTestUtilities.h"

#include <cmath>

namespace
{
// The run of outline pixels met first when scanning from (x, y) in steps of (dx, dy).
int Run(const toontest::Image& image, int x, int y, int dx, int dy)
{
  const auto isOutline = toonoutline::IsColour({ 255, 0, 0 });
  return toonoutline::FindFirst(image, x, y, dx, dy, isOutline)
    ? toonoutline::RunLength(image, x, y, dx, dy, isOutline)
    : 0;
}

double Distance(double x, double y, double z)
{
  return std::sqrt(x * x + y * y + z * z);
}
}

int TestToonOutlineScreenWidth(int, char*[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  auto window = toonoutline::MakeWindowWith(renderer, 500, 300);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.0, 0.0, 0.0);
  camera->SetFocalPoint(0.0, 0.0, -1.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetViewAngle(30.0);
  // Near plane: x in [-1.4, -0.4], y in [-0.5, 0.5], z = -4. Far: x in [1.5, 3.5],
  // y in [-1, 1], z = -12.
  vtkNew<vtkPlaneSource> nearPlane;
  nearPlane->SetOrigin(-1.4, -0.5, -4.0);
  nearPlane->SetPoint1(-0.4, -0.5, -4.0);
  nearPlane->SetPoint2(-1.4, 0.5, -4.0);
  vtkNew<vtkPlaneSource> farPlane;
  farPlane->SetOrigin(1.5, -1.0, -12.0);
  farPlane->SetPoint1(3.5, -1.0, -12.0);
  farPlane->SetPoint2(1.5, 1.0, -12.0);
  auto nearActor = toonoutline::MakeActor(nearPlane->GetOutputPort(), 0.3, 0.6, 0.9);
  auto farActor = toonoutline::MakeActor(farPlane->GetOutputPort(), 0.3, 0.6, 0.9);
  renderer->AddActor(nearActor);
  renderer->AddActor(farActor);
  vtkToonScreenOutlinePass* pass = vtkToonOutline::AddScreenOutline(renderer);
  pass->GetWidthMapping()->SetK(30.0);
  pass->GetWidthMapping()->SetRange(1.0, 8.0);
  pass->SetOutlineColor(1.0, 0.0, 0.0);
  renderer->ResetCameraClippingRange();

  bool ok = true;
  auto measure = [&](const toontest::Image& image, const char* when)
  {
    const double unit = pass->GetDistanceReference()->GetUnitLength(nullptr);
    struct Border
    {
      vtkActor* Actor;
      double Top[3];  // the middle of the top border
      double Left[3]; // the middle of the left border
      const char* Name;
    };
    const Border borders[2] = { { nearActor, { -0.9, 0.5, -4.0 }, { -1.4, 0.0, -4.0 }, "near" },
      { farActor, { 2.5, 1.0, -12.0 }, { 1.5, 0.0, -12.0 }, "far" } };
    double widths[2];
    int measured[2];
    bool all = true;
    for (int i = 0; i < 2; ++i)
    {
      const Border& b = borders[i];
      const toontest::Region r = toontest::ScreenRegion(renderer, b.Actor->GetBounds(), 0);
      const int top = Run(image, (r.X0 + r.X1) / 2, std::min(image.Height - 1, r.Y1 + 10), 0, -1);
      const int left = Run(image, std::max(0, r.X0 - 10), (r.Y0 + r.Y1) / 2, 1, 0);
      const double topWidth = pass->ComputeWidth(Distance(b.Top[0], b.Top[1], b.Top[2]) / unit);
      const double leftWidth = pass->ComputeWidth(Distance(b.Left[0], b.Left[1], b.Left[2]) / unit);
      std::cout << "  " << b.Name << " plane " << when << ": top border width " << topWidth
                << " px, measured " << top << "; left border " << leftWidth << " px, measured "
                << left << "\n";
      all &= toontest::Check(std::abs(top - topWidth) <= 1.0 && std::abs(left - leftWidth) <= 1.0,
        std::string("the ") + b.Name +
          " plane's measured widths are the mapping's, to within 1 px " + when);
      widths[i] = topWidth;
      measured[i] = top;
    }
    const double ratio = widths[0] / widths[1];
    std::cout << "  ratio near/far " << when << ": mapping " << ratio << ", measured "
              << static_cast<double>(measured[0]) / std::max(1, measured[1]) << "\n";
    return all;
  };
  // The first measurement is of the window's first frame (Capture() renders): it once came
  // out inked all over (see vtkToonScreenOutlinePass.cxx on the viewport).
  const toontest::Image first = toontest::Capture(window);
  ok &= measure(first, "(world units, the window's first frame)");
  {
    const toontest::Image second = toontest::Capture(window);
    size_t differ = 0;
    for (size_t i = 0; i < first.Pixels.size(); ++i)
    {
      differ += first.Pixels[i] != second.Pixels[i] ? 1 : 0;
    }
    std::cout << "  first and second frames: " << differ << " pixels differ\n";
    ok &=
      toontest::Check(differ == 0, "the window's first frame is the same picture as its second");
  }
  {
    const toontest::Image image = toontest::Capture(window);
    const toontest::Region rn = toontest::ScreenRegion(renderer, nearActor->GetBounds(), 0);
    const toontest::Region rf = toontest::ScreenRegion(renderer, farActor->GetBounds(), 0);
    const int nearTop =
      Run(image, (rn.X0 + rn.X1) / 2, std::min(image.Height - 1, rn.Y1 + 10), 0, -1);
    const int farTop =
      Run(image, (rf.X0 + rf.X1) / 2, std::min(image.Height - 1, rf.Y1 + 10), 0, -1);
    const double nearWidth = pass->ComputeWidth(Distance(-0.9, 0.5, -4.0));
    const double farWidth = pass->ComputeWidth(Distance(2.5, 1.0, -12.0));
    const double ratio = nearWidth / farWidth;
    ok &= toontest::Check(
      nearTop >= farTop + 3, "the near line is thicker than the far by 3 px or more");
    ok &= toontest::Check((nearTop - 1.0) / (farTop + 1.0) <= ratio &&
        (farTop <= 1 || ratio <= (nearTop + 1.0) / (farTop - 1.0)),
      "the mapping's near/far ratio lies within the measured widths' ratio, each +-1 px");
  }
  pass->GetDistanceReference()->SetUnitToSceneSize();
  pass->GetDistanceReference()->SetSceneSize(2.0);
  ok &= measure(toontest::Capture(window), "(scene size 2)");
  // The other modes, through the GLSL mapping the painter shares (vtkToonMappingDec.glsl).
  pass->GetDistanceReference()->SetUnitToWorld();
  pass->GetWidthMapping()->SetModeToLinear();
  pass->GetWidthMapping()->SetNearDistance(3.0);
  pass->GetWidthMapping()->SetFarDistance(14.0);
  ok &= measure(toontest::Capture(window), "(linear, 3 to 14)");
  pass->GetWidthMapping()->SetModeToLogarithmic();
  ok &= measure(toontest::Capture(window), "(logarithmic, 3 to 14)");
  pass->GetWidthMapping()->SetRange(1.0, 1.0);
  {
    const toontest::Image image = toontest::Capture(window);
    bool single = true;
    for (vtkActor* actor : { nearActor.Get(), farActor.Get() })
    {
      const toontest::Region r = toontest::ScreenRegion(renderer, actor->GetBounds(), 0);
      const int top = Run(image, (r.X0 + r.X1) / 2, std::min(image.Height - 1, r.Y1 + 10), 0, -1);
      const int left = Run(image, std::max(0, r.X0 - 10), (r.Y0 + r.Y1) / 2, 1, 0);
      std::cout << "  widths [1, 1]: top border " << top << " px, left border " << left << " px\n";
      single &= top == 1 && left == 1;
    }
    ok &= toontest::Check(single, "with the widths clamped to [1, 1], every border is 1 px wide");
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
