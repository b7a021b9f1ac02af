// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// The GPU silhouette kind (vtkToonSilhouetteActor::SetSilhouetteExtractorToGPU()) against the
// CPU kind, on the silhouette tests' three shapes (a capped cylinder, a cut sphere with open
// borders, a cube). The checks, in words:
// - the GPU kind's picture is the CPU kind's: at most 3% of the outline pixels differ, and
//   at least 99% of each kind's outline pixels have one of the other's within 1 pixel; so too
//   after a 90 degree turn, under a parallel projection, and in a second renderer of the same
//   window with a camera of its own (one actor drawn in both);
// - the outline covers at least 95% of each object's contour, and has the CPU kind's width;
// - a camera move changes uniforms only: over ten camera moves in two renderers the edges are
//   uploaded once, no shader is built again and the edge segments are not made again, while
//   the picture changes;
// - in a second window the GPU kind matches the CPU kind too, and the first window's upload is
//   kept;
// - the picture matches the baseline TestToonOutlineGPUSilhouette.png.
#include "vtkCamera.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkToonGPUSilhouetteMapper.h"
#include "vtkToonOutline.h"
#include "vtkToonSilhouetteActor.h"

#include "vtkToonOutlineTestUtilities.h"

#include <sstream>

namespace
{
using toonoutline::Mask;

std::vector<std::pair<int, int>> PixelsOf(const Mask& mask)
{
  std::vector<std::pair<int, int>> pixels;
  for (int y = 0; y < mask.Height; ++y)
  {
    for (int x = 0; x < mask.Width; ++x)
    {
      if (mask.At(x, y))
      {
        pixels.emplace_back(x, y);
      }
    }
  }
  return pixels;
}

void UseExtractor(const std::vector<vtkSmartPointer<vtkToonSilhouetteActor>>& outlines,
  int extractor)
{
  for (const auto& outline : outlines)
  {
    outline->SetSilhouetteExtractor(extractor);
  }
}

// Renders the window with each kind and compares the red outline pixels of one renderer's
// viewport (the whole window when region is empty).
bool SameAsCPU(vtkRenderWindow* window,
  const std::vector<vtkSmartPointer<vtkToonSilhouetteActor>>& outlines,
  const std::string& when)
{
  const toontest::RGB red = { 255, 0, 0 };
  UseExtractor(outlines, vtkToonSilhouetteActor::CPUExtractor);
  const Mask cpu = toonoutline::MaskOf(toontest::Capture(window), toonoutline::IsColour(red));
  UseExtractor(outlines, vtkToonSilhouetteActor::GPUExtractor);
  const Mask gpu = toonoutline::MaskOf(toontest::Capture(window), toonoutline::IsColour(red));
  const int differ = toonoutline::CountDifferent(cpu, gpu);
  const double cpuNear = toonoutline::Coverage(PixelsOf(cpu), gpu, 1);
  const double gpuNear = toonoutline::Coverage(PixelsOf(gpu), cpu, 1);
  std::cout << "  " << when << ": " << cpu.Count() << " CPU and " << gpu.Count()
            << " GPU outline pixels, " << differ << " differ (" << 100.0 * differ / cpu.Count()
            << "%); " << 100.0 * cpuNear << "% of the CPU's and " << 100.0 * gpuNear
            << "% of the GPU's have one of the other's within 1 px\n";
  bool ok = toontest::Check(cpu.Count() > 0 && differ <= 0.03 * cpu.Count(),
    "the GPU kind's outline pixels are the CPU kind's but for at most 3% " + when);
  ok &= toontest::Check(cpuNear >= 0.99 && gpuNear >= 0.99,
    "99% of each kind's outline pixels are within 1 pixel of the other's " + when);
  return ok;
}
}

int TestToonOutlineGPUSilhouette(int argc, char* argv[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }

  const toonoutline::Shapes shapes = toonoutline::SilhouetteShapes();
  std::vector<vtkActor*> shaded;
  for (const auto& actor : shapes.Actors)
  {
    shaded.push_back(actor);
  }
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  auto window = toonoutline::MakeWindowWith(renderer, 600, 300);
  vtkNew<vtkDistanceBinnedToonPainter> painter;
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
  ok &= toontest::Check(vtkToonSilhouetteActor::GetSilhouetteExtractorFromString("GPU") ==
        vtkToonSilhouetteActor::GPUExtractor &&
      vtkToonSilhouetteActor::GetSilhouetteExtractorFromString("cpu") ==
        vtkToonSilhouetteActor::CPUExtractor &&
      vtkToonSilhouetteActor::GetSilhouetteExtractorFromString("fast") == -1 &&
      vtkToonSilhouetteActor::GetSilhouetteExtractorFromString(nullptr) == -1,
    "the extractors are named cpu and gpu; other names give -1");
  toonoutline::AimAtOrigin(renderer, 0.0, 2.0, 9.0);

  ok &= SameAsCPU(window, outlines, "(front view)");
  std::vector<double> cpuWidths;
  UseExtractor(outlines, vtkToonSilhouetteActor::CPUExtractor);
  window->Render();
  for (const auto& outline : outlines)
  {
    cpuWidths.push_back(outline->GetLastWidth(renderer));
  }
  UseExtractor(outlines, vtkToonSilhouetteActor::GPUExtractor);
  ok &= toonoutline::CheckContours(
    window, renderer, shaded, outlines, shapes.Names.data(), "GPU outline", false, "(front view)");
  bool sameWidths = true;
  for (size_t i = 0; i < outlines.size(); ++i)
  {
    sameWidths &= outlines[i]->GetLastWidth(renderer) == cpuWidths[i];
  }
  ok &= toontest::Check(sameWidths, "each GPU outline is as wide as the CPU one");

  const toontest::Image before = toontest::Capture(window);
  toonoutline::TurnOver(renderer);
  ok &= SameAsCPU(window, outlines, "(after a 90 degree turn)");
  const toontest::Image after = toontest::Capture(window);
  const toonoutline::OutlineChange change = toonoutline::CompareOutlines(before, after);
  ok &= toontest::Check(change.Changed > change.Before / 2,
    "after a 90 degree turn, more than half as many GPU outline pixels changed as there were");
  toonoutline::ViewParallel(renderer, 0.0, 2.0, 9.0, 2.5);
  ok &= SameAsCPU(window, outlines, "(parallel projection)");
  renderer->GetActiveCamera()->ParallelProjectionOff();
  toonoutline::AimAtOrigin(renderer, 0.0, 2.0, 9.0);

  // One actor in two renderers of one window, each with its own camera: the left half keeps
  // the front view, the right half looks from the side. The window is resized first and drawn
  // once: VTK's OSMesa window makes a new OpenGL context on every resize (so everything is
  // uploaded again), the X one keeps its context.
  renderer->SetViewport(0.0, 0.0, 0.5, 1.0);
  window->SetSize(800, 300);
  toontest::Capture(window);
  std::vector<int> oneRenderer;
  for (const auto& outline : outlines)
  {
    oneRenderer.push_back(outline->GetGPUSilhouetteMapper()->GetBufferBuildCount());
  }
  vtkNew<vtkRenderer> side;
  side->SetBackground(1.0, 1.0, 1.0);
  window->AddRenderer(side);
  side->SetViewport(0.5, 0.0, 1.0, 1.0);
  for (size_t i = 0; i < shaded.size(); ++i)
  {
    side->AddActor(shaded[i]);
    side->AddActor(outlines[i]);
  }
  toonoutline::AimAtOrigin(side, 7.0, 3.0, 5.0);
  ok &= SameAsCPU(window, outlines, "(two renderers, two cameras)");

  // Camera moves change uniforms only.
  toontest::Capture(window);
  std::vector<int> uploads, builds;
  std::vector<vtkMTimeType> segmentTimes;
  for (const auto& outline : outlines)
  {
    vtkToonGPUSilhouetteMapper* mapper = outline->GetGPUSilhouetteMapper();
    uploads.push_back(mapper->GetBufferBuildCount());
    builds.push_back(outline->GetShaderBuildCount());
    segmentTimes.push_back(mapper->GetInput()->GetMTime());
  }
  const toontest::Image still = toontest::Capture(window);
  for (int move = 0; move < 10; ++move)
  {
    renderer->GetActiveCamera()->Azimuth(7.0);
    side->GetActiveCamera()->Elevation(5.0);
    side->GetActiveCamera()->OrthogonalizeViewUp();
    renderer->ResetCameraClippingRange();
    side->ResetCameraClippingRange();
    window->Render();
  }
  const toontest::Image moved = toontest::Capture(window);
  bool uniformsOnly = true;
  std::ostringstream counts;
  for (size_t i = 0; i < outlines.size(); ++i)
  {
    vtkToonGPUSilhouetteMapper* mapper = outlines[i]->GetGPUSilhouetteMapper();
    counts << "  " << shapes.Names[i] << ": uploads " << oneRenderer[i] << " (one renderer), "
           << uploads[i] << " (two) -> "
           << mapper->GetBufferBuildCount() << ", shader builds " << builds[i] << " -> "
           << outlines[i]->GetShaderBuildCount() << ", segments "
           << (mapper->GetInput()->GetMTime() == segmentTimes[i] ? "kept" : "made again") << "\n";
    // The second renderer drew from the first one's upload, and the camera moves uploaded
    // nothing.
    uniformsOnly &= uploads[i] == oneRenderer[i] && mapper->GetBufferBuildCount() == uploads[i] &&
      outlines[i]->GetShaderBuildCount() == builds[i] &&
      mapper->GetInput()->GetMTime() == segmentTimes[i];
  }
  std::cout << counts.str();
  ok &= toontest::Check(uniformsOnly,
    "a second renderer and ten camera moves upload nothing, build no shader and make no segments");
  ok &= toontest::Check(
    toonoutline::CompareOutlines(still, moved).Changed > 0, "the camera moves changed the picture");

  // A second window (another OpenGL context) gets a mapper and an upload of its own; the first
  // window's are kept.
  {
    vtkNew<vtkRenderer> other;
    other->SetBackground(1.0, 1.0, 1.0);
    auto second = toonoutline::MakeWindowWith(other, 300, 300);
    for (size_t i = 0; i < shaded.size(); ++i)
    {
      other->AddActor(shaded[i]);
      other->AddActor(outlines[i]);
    }
    toonoutline::AimAtOrigin(other, -4.0, 4.0, 6.0);
    ok &= SameAsCPU(second, outlines, "(in a second window)");
    // (Changing the kind modifies the actor, which VTK's mapper answers with a new upload.)
    toontest::Capture(window);
    std::vector<int> firstUploads;
    for (const auto& outline : outlines)
    {
      firstUploads.push_back(outline->GetGPUSilhouetteMapper()->GetBufferBuildCount());
    }
    for (int turn = 0; turn < 3; ++turn)
    {
      other->GetActiveCamera()->Azimuth(10.0);
      toontest::Capture(second);
      toontest::Capture(window);
    }
    bool kept = true;
    for (size_t i = 0; i < outlines.size(); ++i)
    {
      kept &= outlines[i]->GetGPUSilhouetteMapper()->GetBufferBuildCount() == firstUploads[i];
    }
    ok &= toontest::Check(
      kept, "drawing in turn in a second window uploads nothing again in the first");
  }

  // The baseline: the GPU kind, black outlines, both renderers.
  for (auto& outline : outlines)
  {
    outline->SetOutlineColor(0.0, 0.0, 0.0);
  }
  window->Render();
  ok &= toontest::Check(toontest::CompareWithBaseline(argc, argv, window),
    "the picture matches the baseline TestToonOutlineGPUSilhouette.png");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
