// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// A colour-mapped dataset shows banded light over its colour map, and opacity
// is kept. The sphere's cells carry 0 on the left half and 1 on the right,
// mapped to red and blue by a lookup table; 5 bands are forced (Minimum =
// Maximum = 5). Numeric checks: the red half shows 5 levels, all pure red, the
// blue half 5 levels, all pure blue; a translucent copy blends with the white
// background in every band.
#include "vtkActor.h"
#include "vtkCellData.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkFloatArray.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkToonDistanceMapping.h"

#include "vtkToonTestUtilities.h"

namespace
{
vtkSmartPointer<vtkActor> MakeTwoColourSphere(double x, vtkLookupTable* lut)
{
  vtkNew<vtkSphereSource> source;
  source->SetCenter(x, 0.0, 0.0);
  source->SetThetaResolution(96);
  source->SetPhiResolution(96);
  source->Update();
  vtkNew<vtkPolyData> sphere;
  sphere->DeepCopy(source->GetOutput());
  vtkNew<vtkFloatArray> side;
  side->SetName("Side");
  side->SetNumberOfTuples(sphere->GetNumberOfCells());
  double bounds[6];
  for (vtkIdType c = 0; c < sphere->GetNumberOfCells(); ++c)
  {
    sphere->GetCellBounds(c, bounds);
    side->SetValue(c, 0.5 * (bounds[0] + bounds[1]) < x ? 0.0f : 1.0f);
  }
  sphere->GetCellData()->SetScalars(side);

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(sphere);
  mapper->SetLookupTable(lut);
  mapper->SetScalarRange(0.0, 1.0);
  mapper->SetScalarModeToUseCellData();
  mapper->ScalarVisibilityOn();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(0.0);
  actor->GetProperty()->SetDiffuse(1.0);
  actor->GetProperty()->SetSpecular(0.0);
  return actor;
}

bool PureRed(const toontest::RGB& p)
{
  return p[0] > 20 && p[1] < 3 && p[2] < 3;
}
bool PureBlue(const toontest::RGB& p)
{
  return p[2] > 20 && p[0] < 3 && p[1] < 3;
}
}

int TestToonScalarColors(int argc, char* argv[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  vtkNew<vtkLookupTable> lut;
  lut->SetNumberOfTableValues(2);
  lut->SetTableValue(0, 1.0, 0.0, 0.0, 1.0);
  lut->SetTableValue(1, 0.0, 0.0, 1.0, 1.0);
  lut->Build();

  auto opaque = MakeTwoColourSphere(-1.2, lut);
  auto translucent = MakeTwoColourSphere(1.2, lut);
  translucent->GetProperty()->SetOpacity(0.5);
  // Only the front layer, so each pixel is one banded colour over white.
  translucent->GetProperty()->BackfaceCullingOn();

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->AddActor(opaque);
  renderer->AddActor(translucent);
  toontest::UseSideLight(renderer, 0.0, 1.0, 0.8); // lights both halves alike
  toontest::LookDownZ(renderer, 0.0, 0.0, 6.5);
  auto window = toontest::MakeWindow(400, 220);
  window->AddRenderer(renderer);

  vtkNew<vtkDistanceBinnedToonPainter> painter;
  painter->SetMinimumBands(5);
  painter->SetMaximumBands(5);
  bool ok = painter->Attach(opaque) && painter->Attach(translucent);

  const toontest::Image image = toontest::Capture(window);
  const auto opaqueRegion = toontest::ScreenRegion(renderer, opaque->GetBounds());
  const auto translucentRegion = toontest::ScreenRegion(renderer, translucent->GetBounds());
  const toontest::RGB white = { 255, 255, 255 };

  const auto red = toontest::Levels(image, opaqueRegion, PureRed);
  const auto blue = toontest::Levels(image, opaqueRegion, PureBlue);
  const int objectPixels =
    toontest::CountPixels(image, opaqueRegion, toontest::NotBackground(white));
  const int pure = toontest::CountPixels(image, opaqueRegion, PureRed) +
    toontest::CountPixels(image, opaqueRegion, PureBlue);
  std::cout << "red levels " << red.size() << ", blue levels " << blue.size() << ", " << pure
            << " of " << objectPixels << " pixels pure red or blue\n";
  ok &= toontest::Check(red.size() == 5, "the red half shows 5 bands of red");
  ok &= toontest::Check(blue.size() == 5, "the blue half shows 5 bands of blue");
  ok &= toontest::Check(pure > 0.99 * objectPixels,
    "over 99% of the opaque sphere's pixels keep the colour map's hue exactly");

  // Translucent: every pixel is lighter than the opaque one's band would be,
  // since the white background shows through, and 5 levels per colour remain.
  auto reddish = [](const toontest::RGB& p) { return p[0] > p[2] + 20; };
  const auto translucentRed = toontest::Levels(image, translucentRegion, reddish);
  bool blended = true;
  for (const auto& level : translucentRed)
  {
    blended &= level.first[1] >= 120 && level.first[2] >= 120;
  }
  ok &= toontest::Check(translucentRed.size() == 5 && blended,
    "the translucent sphere's red half shows 5 bands, each blended with the white background");
  ok &= toontest::Check(toontest::CompareWithBaseline(argc, argv, window),
    "the picture matches the baseline TestToonScalarColors.png");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
