// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Smooth silhouettes with short strokes dropped, beside the mesh-edge kind, on a noisy sphere
// (a sphere of 20,480 near-equal triangles whose points moved radially by up to 0.5% of its
// radius, as on a scanned surface).
// Left: the mesh-edge silhouette, every line drawn. Right: the smooth silhouette
// (vtkToonCPUSilhouetteExtractor::SmoothSilhouettesOn()) with strokes shorter than
// vtkToonStrokeFilter::CleanStrokeLength pixels dropped. The checks, in words:
// - the right sphere shows at most a quarter of the strokes (connected groups of outline
//   pixels, counted in the picture) that the left one shows;
// - the smooth outline covers at least 95% of the right sphere's contour, also under a
//   parallel projection and after a turn;
// - the picture matches the baseline TestToonOutlineSmooth.png.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkToonCPUSilhouetteExtractor.h"
#include "vtkToonOutline.h"
#include "vtkToonSilhouetteActor.h"
#include "vtkToonStrokeFilter.h"
#include "vtkTrivialProducer.h"

#include "vtkToonBumpySpheres.h"
#include "vtkToonOutlineTestUtilities.h"

#include <string>
#include <vector>

namespace
{
// The 8-connected groups of outline pixels inside a region.
int CountStrokes(const toonoutline::Mask& ink, const toontest::Region& region)
{
  std::vector<char> seen(ink.Bits.size(), 0);
  int groups = 0;
  std::vector<std::pair<int, int>> stack;
  auto inside = [&](int x, int y)
  { return x >= region.X0 && x < region.X1 && y >= region.Y0 && y < region.Y1 && ink.At(x, y); };
  for (int y = region.Y0; y < region.Y1; ++y)
  {
    for (int x = region.X0; x < region.X1; ++x)
    {
      if (!inside(x, y) || seen[y * ink.Width + x])
      {
        continue;
      }
      ++groups;
      stack.emplace_back(x, y);
      seen[y * ink.Width + x] = 1;
      while (!stack.empty())
      {
        const auto p = stack.back();
        stack.pop_back();
        for (int dy = -1; dy <= 1; ++dy)
        {
          for (int dx = -1; dx <= 1; ++dx)
          {
            const int nx = p.first + dx;
            const int ny = p.second + dy;
            if (inside(nx, ny) && !seen[ny * ink.Width + nx])
            {
              seen[ny * ink.Width + nx] = 1;
              stack.emplace_back(nx, ny);
            }
          }
        }
      }
    }
  }
  return groups;
}
}

int TestToonOutlineSmooth(int argc, char* argv[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  vtkSmartPointer<vtkPolyData> noisy = toontest::MakeBumpySphere(5, 0.0, 0.005);
  vtkNew<vtkTrivialProducer> producer;
  producer->SetOutput(noisy);
  auto edgesSphere = toonoutline::MakeShadedActor(producer->GetOutputPort(), 0.3, 0.8, 0.4);
  edgesSphere->SetPosition(-1.2, 0.0, 0.0);
  auto smoothSphere = toonoutline::MakeShadedActor(producer->GetOutputPort(), 0.3, 0.8, 0.4);
  smoothSphere->SetPosition(1.2, 0.0, 0.0);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  auto window = toonoutline::MakeWindowWith(renderer, 600, 300);
  vtkNew<vtkDistanceBinnedToonPainter> painter;
  std::vector<vtkActor*> shaded = { edgesSphere, smoothSphere };
  std::vector<vtkSmartPointer<vtkToonSilhouetteActor>> outlines;
  bool ok = true;
  if (!toonoutline::AddOutlines<vtkToonSilhouetteActor>(renderer,
        painter,
        shaded,
        vtkToonOutline::Silhouette,
        "AddOutline(silhouette) makes a silhouette actor",
        outlines,
        ok))
  {
    return EXIT_FAILURE;
  }
  auto* smooth = vtkToonCPUSilhouetteExtractor::SafeDownCast(outlines[1]->GetEdgeExtractor());
  if (!toontest::Check(smooth != nullptr, "the default extractor is the CPU one"))
  {
    return EXIT_FAILURE;
  }
  smooth->SmoothSilhouettesOn();
  outlines[1]->SetMinimumStrokeLength(vtkToonStrokeFilter::CleanStrokeLength);
  toonoutline::AimAtOrigin(renderer, 0.0, 1.5, 8.0);

  const toonoutline::RGB red = { 255, 0, 0 };
  // The strokes in the picture of each sphere: groups of outline pixels near it.
  auto countBoth = [&](int strokes[2])
  {
    const toontest::Image image = toontest::Capture(window);
    const toonoutline::Mask ink = toonoutline::MaskOf(image, toonoutline::IsColour(red));
    for (int i = 0; i < 2; ++i)
    {
      double bounds[6];
      shaded[i]->GetBounds(bounds);
      strokes[i] = CountStrokes(ink, toontest::ScreenRegion(renderer, bounds, 8));
    }
  };
  auto measure = [&](const char* when)
  {
    int strokes[2];
    countBoth(strokes);
    std::cout << "  " << when << ": mesh-edge kind " << strokes[0] << " strokes ("
              << outlines[0]->GetLines()->GetNumberOfLines() << " lines), smooth kind with "
              << vtkToonStrokeFilter::CleanStrokeLength << " px minimum " << strokes[1]
              << " strokes (" << outlines[1]->GetLines()->GetNumberOfLines() << " lines)\n";
    bool all = toontest::Check(strokes[1] >= 1 && 4 * strokes[1] <= strokes[0],
      std::string("the smooth kind shows at most a quarter of the mesh-edge kind's strokes ") +
        when);
    const char* names[] = { "smooth sphere" };
    std::vector<vtkSmartPointer<vtkToonSilhouetteActor>> smoothOutline = { outlines[1] };
    all &= toonoutline::CheckContours(
      window, renderer, { smoothSphere }, smoothOutline, names, "smooth outline", false, when);
    return all;
  };
  ok &= measure("(front view)");
  {
    // For the record, not checked: what each half of the change does alone (the mesh-edge
    // kind with the minimum, the smooth kind without it).
    outlines[0]->SetMinimumStrokeLength(vtkToonStrokeFilter::CleanStrokeLength);
    outlines[1]->SetMinimumStrokeLength(0.0);
    int strokes[2];
    countBoth(strokes);
    std::cout << "  (front view, for comparison): mesh-edge kind with the minimum " << strokes[0]
              << " strokes, smooth kind without it " << strokes[1] << " strokes\n";
    outlines[0]->SetMinimumStrokeLength(0.0);
    outlines[1]->SetMinimumStrokeLength(vtkToonStrokeFilter::CleanStrokeLength);
  }

  toonoutline::TurnOver(renderer);
  ok &= measure("(after a 90 degree turn)");
  toonoutline::ViewParallel(renderer, 0.0, 1.5, 8.0, 1.6);
  ok &= measure("(parallel projection)");

  renderer->GetActiveCamera()->ParallelProjectionOff();
  toonoutline::AimAtOrigin(renderer, 0.0, 1.5, 8.0);
  window->Render();
  ok &= toontest::Check(toontest::CompareWithBaseline(argc, argv, window),
    "the picture matches the baseline TestToonOutlineSmooth.png");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
