// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkToonScreenOutlinePass::RestrictToPropBounds: the stages search only the screen
// rectangle of the visible props' bounds, and the picture does not change. The checks:
// - vtkToonOutline::AddScreenOutline() turns it on (it makes the delegate itself), and a
//   pass made with New() has it off;
// - a small sphere in a corner of the picture: the part searched is under a quarter of the
//   picture with it on, all of it with it off, and the two pictures are the same pixel for
//   pixel;
// - the sphere moved to the other corner: the picture is still the unrestricted one and no
//   line is left where the sphere was (texels of the earlier frame outside the new
//   rectangle are not read);
// - a hull outline 12 pixels wide around the sphere: the rectangle widens by it, and the
//   pictures are the same;
// - with the sphere hidden, nothing is searched and no line is drawn; with the camera inside
//   the sphere's bounds the whole picture is searched.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkToonDistanceMapping.h"
#include "vtkToonOutline.h"
#include "vtkToonOutlineActor.h"
#include "vtkToonScreenOutlinePass.h"

#include "vtkToonOutlineTestUtilities.h"

#include <iostream>
#include <string>

namespace
{
const toontest::RGB Red = { 255, 0, 0 };

/// Draws with the restriction on and then off; checks the pictures are the same and the
/// part searched with it on is under `most`. Returns the restricted picture.
toontest::Image SameEitherWay(vtkRenderWindow* window,
  vtkToonScreenOutlinePass* pass,
  double most,
  const std::string& when,
  bool& ok)
{
  pass->RestrictToPropBoundsOn();
  const toontest::Image restricted = toontest::Capture(window);
  const double area = pass->GetLastStageArea();
  pass->RestrictToPropBoundsOff();
  const toontest::Image whole = toontest::Capture(window);
  const double wholeArea = pass->GetLastStageArea();
  pass->RestrictToPropBoundsOn();
  int differ = 0;
  for (size_t i = 0; i < whole.Pixels.size(); ++i)
  {
    differ += restricted.Pixels[i] == whole.Pixels[i] ? 0 : 1;
  }
  const int lines =
    toonoutline::MaskOf(restricted, toonoutline::IsColour(Red)).Count();
  std::cout << "  " << when << ": searched " << 100.0 * area << "% of the picture (" << 100.0 * wholeArea
            << "% unrestricted), " << lines << " outline pixels, " << differ
            << " pixels differ\n";
  ok &= toontest::Check(area > 0.0 && area < most && wholeArea == 1.0,
    "restricted, the stages search under " + std::to_string(static_cast<int>(100 * most)) +
      "% of the picture, unrestricted all of it " + when);
  ok &= toontest::Check(lines > 0 && differ == 0,
    "the restricted picture has lines and is the unrestricted one " + when);
  return restricted;
}

/// Outline pixels in the columns [x0, x1) of an image.
int LinesIn(const toontest::Image& image, int x0, int x1)
{
  const toonoutline::Mask mask = toonoutline::MaskOf(image, toonoutline::IsColour(Red));
  int count = 0;
  for (int y = 0; y < mask.Height; ++y)
  {
    for (int x = x0; x < x1; ++x)
    {
      count += mask.At(x, y) ? 1 : 0;
    }
  }
  return count;
}
}

int TestToonOutlineScreenRestrict(int, char*[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  bool ok = true;
  vtkNew<vtkToonScreenOutlinePass> made;
  ok &= toontest::Check(!made->GetRestrictToPropBounds(), "a new pass searches the whole picture");

  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(48);
  source->SetPhiResolution(48);
  source->SetRadius(0.5);
  auto sphere = toonoutline::MakeShadedActor(source->GetOutputPort(), 0.9, 0.9, 0.9);
  sphere->SetPosition(-2.2, 1.2, 0.0);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->AddActor(sphere);
  vtkNew<vtkDistanceBinnedToonPainter> painter;
  ok &= painter->Attach(sphere);
  auto window = toonoutline::MakeWindowWith(renderer, 400, 300);
  vtkToonScreenOutlinePass* pass = vtkToonOutline::AddScreenOutline(renderer);
  ok &= toontest::Check(pass && pass->GetRestrictToPropBounds(),
    "AddScreenOutline() makes a pass that keeps to the props' rectangle");
  if (!pass)
  {
    return EXIT_FAILURE;
  }
  pass->SetOutlineColor(1.0, 0.0, 0.0);
  pass->GetWidthMapping()->SetK(30.0);
  pass->GetWidthMapping()->SetMaximum(5.0);
  toonoutline::AimAtOrigin(renderer, 0.0, 0.0, 9.0);

  std::cout << "a small sphere:\n";
  SameEitherWay(window, pass, 0.25, "(sphere top left)", ok);

  // The other corner: the earlier frame's seeds and budgets top left are outside the new
  // rectangle, and must not be read.
  pass->RestrictToPropBoundsOn();
  toontest::Capture(window);
  sphere->SetPosition(2.2, -1.2, 0.0);
  const toontest::Image moved = SameEitherWay(window, pass, 0.25, "(moved bottom right)", ok);
  const int leftBehind = LinesIn(moved, 0, moved.Width / 2);
  std::cout << "  outline pixels in the left half after the move: " << leftBehind << "\n";
  ok &= toontest::Check(leftBehind == 0, "no line is left where the sphere was");

  // A hull outline 12 pixels wide reaches past the sphere's bounds.
  std::cout << "with a wide hull outline:\n";
  vtkToonOutlineActor* hull = vtkToonOutline::AddOutline(renderer, sphere, vtkToonOutline::Hull);
  ok &= toontest::Check(hull != nullptr, "a hull outline is added");
  if (hull)
  {
    hull->SetOutlineColor(0.0, 0.0, 1.0);
    hull->GetWidthMapping()->SetRange(12.0, 12.0);
    SameEitherWay(window, pass, 0.35, "(hull 12 px)", ok);
    hull->VisibilityOff();
  }

  // Nothing visible, then the camera inside the sphere's bounds.
  sphere->VisibilityOff();
  const toontest::Image empty = toontest::Capture(window);
  const int none = toonoutline::MaskOf(empty, toonoutline::IsColour(Red)).Count();
  std::cout << "hidden: searched " << 100.0 * pass->GetLastStageArea() << "%, " << none
            << " outline pixels\n";
  ok &= toontest::Check(pass->GetLastStageArea() == 0.0 && none == 0,
    "with no prop visible nothing is searched and no line drawn");
  sphere->VisibilityOn();
  sphere->SetPosition(0.0, 0.0, 0.0);
  source->SetRadius(3.0);
  toonoutline::AimAtOrigin(renderer, 0.0, 0.0, 2.9);
  renderer->GetActiveCamera()->SetFocalPoint(0.0, 0.0, 0.0);
  renderer->ResetCameraClippingRange();
  toontest::Capture(window);
  std::cout << "camera inside the bounds: searched " << 100.0 * pass->GetLastStageArea() << "%\n";
  ok &= toontest::Check(pass->GetLastStageArea() == 1.0,
    "with the camera inside the props' bounds the whole picture is searched");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
