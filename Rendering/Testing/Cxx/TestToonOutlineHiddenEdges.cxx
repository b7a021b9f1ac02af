// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Hidden edges stay hidden. A cube seen face-on: its front square is silhouette, its back
// square and the four edges running back are creases behind the front face. Behind the cube
// stands a sphere whose silhouette passes behind it. The checks, in words:
// - the hidden edges are extracted (8 creases) and lie on screen inside the front face, and
//   the sphere's silhouette has points that project there too, so only the depth test can
//   keep them off the picture;
// - no outline pixel shows inside the front face, away from its own edges;
// - the front face's own edges, which lie on the surface, are drawn: the outline covers at
//   least 95% of the cube's contour.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCubeSource.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkToonEdgeExtractor.h"
#include "vtkToonSilhouetteActor.h"
#include "vtkUnsignedCharArray.h"

#include "vtkToonOutlineTestUtilities.h"

namespace
{
using toonoutline::MakeActor;

// How many line points of the given kind land inside the screen rectangle.
int PointsInside(vtkRenderer* renderer,
  vtkPolyData* lines,
  int kind,
  const toontest::Region& region)
{
  auto* kinds = vtkUnsignedCharArray::SafeDownCast(
    lines->GetCellData()->GetArray(vtkToonEdgeExtractor::GetEdgeKindArrayName()));
  int inside = 0;
  for (vtkIdType i = 0; kinds && i < lines->GetNumberOfCells(); ++i)
  {
    if (kinds->GetValue(i) != kind)
    {
      continue;
    }
    vtkIdType npts;
    const vtkIdType* pts;
    lines->GetCellPoints(i, npts, pts);
    for (vtkIdType j = 0; j < npts; ++j)
    {
      double p[3];
      lines->GetPoint(pts[j], p);
      renderer->SetWorldPoint(p[0], p[1], p[2], 1.0);
      renderer->WorldToDisplay();
      const double* d = renderer->GetDisplayPoint();
      inside += d[0] > region.X0 && d[0] < region.X1 && d[1] > region.Y0 && d[1] < region.Y1;
    }
  }
  return inside;
}
}

int TestToonOutlineHiddenEdges(int, char*[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  auto cubeSource = toonoutline::MakeCubeSource(1.4);
  vtkNew<vtkSphereSource> sphereSource;
  sphereSource->SetCenter(0.9, 0.6, -3.0);
  sphereSource->SetRadius(1.2);
  sphereSource->SetThetaResolution(48);
  sphereSource->SetPhiResolution(48);
  auto cube = MakeActor(cubeSource->GetOutputPort(), 0.9, 0.75, 0.2);
  auto sphere = MakeActor(sphereSource->GetOutputPort(), 0.3, 0.8, 0.4);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  auto window = toonoutline::MakeWindowWith(renderer, 300, 300);
  renderer->AddActor(cube);
  renderer->AddActor(sphere);
  vtkNew<vtkToonSilhouetteActor> cubeOutline;
  vtkNew<vtkToonSilhouetteActor> sphereOutline;
  cubeOutline->SetShadedActor(cube);
  sphereOutline->SetShadedActor(sphere);
  for (vtkToonSilhouetteActor* outline : { cubeOutline.Get(), sphereOutline.Get() })
  {
    outline->SetOutlineColor(1.0, 0.0, 0.0);
    outline->GetWidthMapping()->SetK(16.0);
    renderer->AddActor(outline);
  }
  toonoutline::AimAtOrigin(renderer, 0.0, 0.0, 5.0);

  const toontest::Image image = toontest::Capture(window);
  const toontest::RGB red = { 255, 0, 0 };
  const auto isOutline = toonoutline::IsColour(red);
  const double width = cubeOutline->GetLastWidth(renderer);

  // The front face on screen, and inside it the part away from its own edges.
  double front[6] = { -0.7, 0.7, -0.7, 0.7, 0.7, 0.7 };
  const toontest::Region face = toontest::ScreenRegion(renderer, front, 0);
  const int margin = static_cast<int>(std::ceil(width)) + 3;
  const toontest::Region inner = {
    face.X0 + margin, face.Y0 + margin, face.X1 - margin, face.Y1 - margin
  };

  vtkPolyData* cubeLines = cubeOutline->GetLines();
  vtkPolyData* sphereLines = sphereOutline->GetLines();
  const auto kinds = toonoutline::CountKinds(cubeLines);
  const int creases = kinds[vtkToonEdgeExtractor::CreaseEdge];
  const int silhouettes = kinds[vtkToonEdgeExtractor::SilhouetteEdge];
  const int hiddenCubePoints =
    PointsInside(renderer, cubeLines, vtkToonEdgeExtractor::CreaseEdge, inner);
  const int hiddenSpherePoints =
    PointsInside(renderer, sphereLines, vtkToonEdgeExtractor::SilhouetteEdge, inner);
  const int shown = toontest::CountPixels(image, inner, isOutline);
  std::cout << "  cube: " << silhouettes << " silhouette and " << creases << " crease edges, width "
            << width << " px; crease points inside the front face: " << hiddenCubePoints
            << "; sphere silhouette points there: " << hiddenSpherePoints
            << "; outline pixels there: " << shown << "\n";

  bool ok = true;
  ok &= toontest::Check(silhouettes == 4 && creases == 8,
    "seen face-on, the cube has 4 silhouette edges (its front square) and 8 hidden creases");
  ok &= toontest::Check(hiddenCubePoints == 12,
    "the back square's 8 crease end points and the back ends of the 4 creases running back "
    "(12 points) project inside the front face");
  ok &= toontest::Check(hiddenSpherePoints > 0,
    "part of the sphere's silhouette projects inside the cube's front face, behind it");
  ok &= toontest::Check(shown == 0, "no outline pixel shows through the cube's front face");

  const toonoutline::Mask object = toonoutline::ObjectMask(window, renderer, { cube });
  const double coverage =
    toonoutline::Coverage(toonoutline::Boundary(object), toonoutline::MaskOf(image, isOutline), 2);
  std::cout << "  cube contour covered: " << 100.0 * coverage << "%\n";
  ok &= toontest::Check(coverage >= 0.95, "the edges on the front face are drawn (95% coverage)");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
