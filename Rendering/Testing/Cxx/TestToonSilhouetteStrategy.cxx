// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkToonSilhouetteActor's strategy seam (vtkToonSilhouetteStrategy). The checks, in words:
// - by default the strategy is the built-in CPU kind (vtkToonCPUSilhouetteStrategy), and
//   SetSilhouetteExtractorToGPU() makes it the built-in GPU kind;
// - a minimal strategy of the test's own, plugged in with SetSilhouetteStrategy(), is the one
//   used: it is attached once, asked to prepare and to draw at every frame in each of two
//   renderers, with that renderer's active camera, the topology port, a width above 0 and the
//   renderer's size; the actor's release of graphics resources reaches it; the built-in
//   kinds do nothing meanwhile (the edge extractor never runs, GetLines() stays empty, no
//   outline pixel is drawn);
// - nullptr is refused with exactly one error, the strategy staying what it was;
// - SetSilhouetteExtractorToCPU() puts the built-in CPU kind back and detaches the test's
//   strategy once; the CPU kind then draws its lines again.
#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkToonCPUSilhouetteExtractor.h"
#include "vtkToonCPUSilhouetteStrategy.h"
#include "vtkToonGPUSilhouetteStrategy.h"
#include "vtkToonSilhouetteActor.h"
#include "vtkToonSilhouetteStrategy.h"

#include "vtkToonOutlineTestUtilities.h"

#include <string>

namespace
{
// Draws nothing; counts what it is asked and checks what it is given.
class CountingStrategy : public vtkToonSilhouetteStrategy
{
public:
  static CountingStrategy* New();
  vtkTypeMacro(CountingStrategy, vtkToonSilhouetteStrategy);

  void AttachTo(vtkToonSilhouetteActor*) override { ++this->Attached; }
  void DetachFrom(vtkToonSilhouetteActor*) override { ++this->Detached; }
  bool Prepare(vtkToonSilhouetteActor*,
    vtkRenderer* renderer,
    vtkCamera* camera,
    vtkAlgorithmOutput* topology,
    double width,
    const int size[2]) override
  {
    int tiled[2], origin[2];
    renderer->GetTiledSizeAndOrigin(&tiled[0], &tiled[1], &origin[0], &origin[1]);
    this->GivenRight = this->GivenRight && camera == renderer->GetActiveCamera() && topology &&
      width > 0.0 && size[0] == tiled[0] && size[1] == tiled[1];
    ++this->Prepared;
    this->Last = renderer;
    return true;
  }
  void Render(vtkToonSilhouetteActor*, vtkRenderer* renderer) override
  {
    this->InOrder = this->InOrder && renderer == this->Last;
    ++this->Rendered;
  }
  void ReleaseGraphicsResources(vtkWindow*) override { ++this->Released; }

  int Attached = 0;
  int Detached = 0;
  int Prepared = 0;
  int Rendered = 0;
  int Released = 0;
  bool GivenRight = true;
  bool InOrder = true;
  vtkRenderer* Last = nullptr;

protected:
  CountingStrategy() = default;
  ~CountingStrategy() override = default;
};
vtkStandardNewMacro(CountingStrategy);
}

int TestToonSilhouetteStrategy(int, char*[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(40);
  sphere->SetPhiResolution(30);
  auto shaded = toonoutline::MakeActor(sphere->GetOutputPort(), 0.8, 0.8, 0.8);
  vtkNew<vtkToonSilhouetteActor> outline;
  outline->SetShadedActor(shaded);
  outline->SetOutlineColor(1.0, 0.0, 0.0);
  int errors = 0;
  vtkNew<vtkCallbackCommand> countErrors;
  countErrors->SetClientData(&errors);
  countErrors->SetCallback(
    [](vtkObject*, unsigned long, void* count, void*) { ++*static_cast<int*>(count); });
  outline->AddObserver(vtkCommand::ErrorEvent, countErrors);

  // Two renderers side by side, one actor in both.
  vtkNew<vtkRenderer> left, right;
  left->SetViewport(0.0, 0.0, 0.5, 1.0);
  right->SetViewport(0.5, 0.0, 1.0, 1.0);
  auto window = toonoutline::MakeWindowWith(left, 400, 200);
  window->AddRenderer(right);
  for (vtkRenderer* renderer : { left.Get(), right.Get() })
  {
    renderer->SetBackground(1.0, 1.0, 1.0);
    renderer->AddActor(shaded);
    renderer->AddActor(outline);
    toonoutline::AimAtOrigin(renderer, 0.0, 0.5, 3.5);
  }
  const toontest::RGB red = { 255, 0, 0 };
  auto outlinePixels = [&]()
  { return toonoutline::MaskOf(toontest::Capture(window), toonoutline::IsColour(red)).Count(); };

  bool ok = true;
  ok &= toontest::Check(
    vtkToonCPUSilhouetteStrategy::SafeDownCast(outline->GetSilhouetteStrategy()) != nullptr,
    "the default strategy is the built-in CPU kind");
  outline->SetSilhouetteExtractorToGPU();
  ok &= toontest::Check(
    vtkToonGPUSilhouetteStrategy::SafeDownCast(outline->GetSilhouetteStrategy()) != nullptr,
    "SetSilhouetteExtractorToGPU() makes it the built-in GPU kind");
  outline->SetSilhouetteExtractorToCPU();
  window->Render();
  const int cpuPixels = outlinePixels();
  std::cout << "CPU kind: " << outline->GetLines()->GetNumberOfLines() << " lines, " << cpuPixels
            << " outline pixels\n";
  ok &= toontest::Check(
    outline->GetLines()->GetNumberOfLines() > 0 && cpuPixels > 100, "the CPU kind draws its lines");

  // A fresh extractor, to see whether anything runs it while the test's strategy draws.
  vtkNew<vtkToonCPUSilhouetteExtractor> extractor;
  outline->SetEdgeExtractor(extractor);
  vtkNew<CountingStrategy> counting;
  outline->SetSilhouetteStrategy(counting);
  const int frames = 3;
  for (int frame = 0; frame < frames; ++frame)
  {
    left->GetActiveCamera()->Azimuth(10.0);
    window->Render();
  }
  const int customPixels = outlinePixels(); // one more frame
  std::cout << "test strategy: attached " << counting->Attached << ", prepared "
            << counting->Prepared << ", drawn " << counting->Rendered << " times in " << frames + 1
            << " frames of two renderers; " << customPixels
            << " outline pixels; extractor runs: " << extractor->GetEdgeTableBuildCount() << "\n";
  ok &= toontest::Check(outline->GetSilhouetteStrategy() == counting.Get() &&
      counting->Attached == 1 && counting->Detached == 0,
    "SetSilhouetteStrategy() plugs the test's strategy in, attached once");
  ok &= toontest::Check(counting->Prepared == 2 * (frames + 1) &&
      counting->Rendered == 2 * (frames + 1) && counting->GivenRight && counting->InOrder,
    "it prepares and draws every frame in each renderer, after its own Prepare(), given the "
    "renderer's camera, the topology port, a width and the renderer's size");
  ok &= toontest::Check(extractor->GetEdgeTableBuildCount() == 0 &&
      outline->GetLines()->GetNumberOfLines() == 0 && customPixels == 0,
    "the built-in kinds do nothing meanwhile: no extraction, no lines, no outline pixel");

  outline->SetSilhouetteStrategy(nullptr);
  ok &= toontest::Check(errors == 1 && outline->GetSilhouetteStrategy() == counting.Get(),
    "nullptr is refused with one error, the strategy staying the test's");

  outline->ReleaseGraphicsResources(window);
  ok &= toontest::Check(counting->Released == 1, "the actor's release reaches the strategy");

  outline->SetSilhouetteExtractorToCPU();
  window->Render();
  const int backPixels = outlinePixels();
  std::cout << "back to the CPU kind: detached " << counting->Detached << ", extractor runs "
            << extractor->GetEdgeTableBuildCount() << ", "
            << outline->GetLines()->GetNumberOfLines() << " lines, " << backPixels
            << " outline pixels\n";
  ok &= toontest::Check(
    vtkToonCPUSilhouetteStrategy::SafeDownCast(outline->GetSilhouetteStrategy()) != nullptr &&
      counting->Detached == 1 && extractor->GetEdgeTableBuildCount() == 1 &&
      outline->GetLines()->GetNumberOfLines() > 0 && backPixels > 100,
    "SetSilhouetteExtractorToCPU() puts the CPU kind back, detaching the test's strategy once; "
    "it draws again with the extractor set meanwhile");
  ok &= toontest::Check(errors == 1, "no other error");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
