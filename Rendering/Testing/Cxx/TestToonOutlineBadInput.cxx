// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Bad input gives defined output and no crash, for both outline kinds. Expected errors and
// warnings are caught with vtkTest::ErrorObserver and checked; anything else would reach the
// output and fail the test. The checks, in words:
// - empty input, lines-only input: nothing is drawn, no lines, no error;
// - zero-area triangles and an edge shared by three triangles: the extractor gives exactly
//   the borders and the non-manifold edge, no crease or silhouette from the degenerate
//   triangles, and both actors draw them without error;
// - no camera yet: rendering the outline into a renderer that has no camera draws nothing
//   and does not create a camera; no shaded actor, a null one, a deleted one, an actor
//   without mapper or input: nothing is drawn, no error;
// - a composite input is refused with one warning, not one per frame;
// - a translucent outline is drawn (in the translucent pass) and follows the camera;
// - vtkToonOutline: kinds to and from strings, AddOutline with None, a null renderer or
//   actor, or an unknown kind;
// - null mappings and extractors are refused; widths outside [1, 64] are clamped, with a
//   warning; a NaN distance gives the minimum width.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkTestErrorObserver.h"
#include "vtkToonEdgeExtractor.h"
#include "vtkToonHullActor.h"
#include "vtkToonOutline.h"
#include "vtkToonPolyDataSilhouetteExtractor.h"
#include "vtkToonSilhouetteActor.h"
#include "vtkUnsignedCharArray.h"

#include "vtkToonOutlineTestUtilities.h"

#include <array>
#include <cmath>
#include <cstring>

namespace
{
using toonoutline::CountKinds;

vtkSmartPointer<vtkPolyData> MakeSurface(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::vector<vtkIdType>>& polys,
  const std::vector<std::vector<vtkIdType>>& lines = {})
{
  vtkNew<vtkPoints> pts;
  for (const auto& p : points)
  {
    pts->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> polyCells;
  for (const auto& c : polys)
  {
    polyCells->InsertNextCell(static_cast<vtkIdType>(c.size()), c.data());
  }
  vtkNew<vtkCellArray> lineCells;
  for (const auto& c : lines)
  {
    lineCells->InsertNextCell(static_cast<vtkIdType>(c.size()), c.data());
  }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(pts);
  surface->SetPolys(polyCells);
  surface->SetLines(lineCells);
  return surface;
}

vtkSmartPointer<vtkActor> MakeActor(vtkPolyData* data)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

// Renders both outline kinds of `shaded` and returns the silhouette actor's line count and
// the hull surface's triangle count (-1 for none); `kinds`, if given, gets the line count
// of each edge kind.
std::pair<vtkIdType, vtkIdType> RenderBoth(vtkRenderWindow* window,
  vtkRenderer* renderer,
  vtkActor* shaded,
  vtkTest::ErrorObserver* messages,
  std::array<int, 4>* kinds = nullptr)
{
  vtkNew<vtkToonSilhouetteActor> silhouette;
  vtkNew<vtkToonHullActor> hull;
  for (vtkToonOutlineActor* outline : { static_cast<vtkToonOutlineActor*>(silhouette.Get()),
         static_cast<vtkToonOutlineActor*>(hull.Get()) })
  {
    outline->SetShadedActor(shaded);
    outline->AddObserver(vtkCommand::ErrorEvent, messages);
    outline->AddObserver(vtkCommand::WarningEvent, messages);
    renderer->AddActor(outline);
  }
  renderer->AddActor(shaded);
  renderer->ResetCamera();
  window->Render();
  const vtkIdType lines = silhouette->GetLines()->GetNumberOfLines();
  if (kinds)
  {
    *kinds = CountKinds(silhouette->GetLines());
  }
  vtkPolyData* hullSurface = hull->GetHullSurface();
  const vtkIdType triangles = hullSurface ? hullSurface->GetNumberOfPolys() : -1;
  renderer->RemoveAllViewProps();
  return { lines, triangles };
}
}

int TestToonOutlineBadInput(int, char*[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  vtkNew<vtkTest::ErrorObserver> messages;
  vtkNew<vtkRenderer> renderer;
  auto window = toonoutline::MakeWindowWith(renderer, 200, 200);
  renderer->AddObserver(vtkCommand::ErrorEvent, messages);
  renderer->AddObserver(vtkCommand::WarningEvent, messages);
  bool ok = true;
  auto quiet = [&](const char* what)
  {
    const bool silent = !messages->GetError() && !messages->GetWarning();
    if (!silent)
    {
      std::cout << "  unexpected: " << messages->GetErrorMessage() << messages->GetWarningMessage()
                << "\n";
    }
    messages->Clear();
    return toontest::Check(silent, what);
  };

  // Empty and lines-only input.
  {
    vtkNew<vtkPolyData> empty;
    auto actor = MakeActor(empty);
    const auto drawn = RenderBoth(window, renderer, actor, messages);
    ok &= toontest::Check(
      drawn.first == 0 && drawn.second == 0, "empty input: no lines, no hull triangles");
    ok &= quiet("empty input: no error or warning");

    auto lines = MakeSurface({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 } }, {}, { { 0, 1, 2 } });
    auto lineActor = MakeActor(lines);
    const auto drawnLines = RenderBoth(window, renderer, lineActor, messages);
    ok &= toontest::Check(drawnLines.first == 0 && drawnLines.second == 0,
      "lines-only input: no outline lines, no hull triangles");
    ok &= quiet("lines-only input: no error or warning");
  }

  // Zero-area triangles: a unit square of two triangles, a triangle whose corners lie on one
  // line along the square's bottom edge, and one that repeats a point.
  {
    auto surface = MakeSurface({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 2, 0, 0 } },
      { { 0, 1, 2 }, { 0, 2, 3 }, { 1, 0, 4 }, { 2, 2, 3 } });
    vtkNew<vtkToonPolyDataSilhouetteExtractor> extractor;
    extractor->SetInputData(surface);
    vtkNew<vtkCamera> camera;
    camera->SetPosition(0.5, 0.5, 5.0);
    camera->SetFocalPoint(0.5, 0.5, 0.0);
    extractor->SetCamera(camera);
    extractor->Update();
    const auto kinds = CountKinds(extractor->GetOutput());
    std::cout << "  zero-area triangles: " << kinds[0] << " silhouette, " << kinds[1] << " crease, "
              << kinds[2] << " border, " << kinds[3] << " non-manifold\n";
    // The triangle repeating a point lies on the square's top side, so that side is no
    // border here.
    ok &= toontest::Check(kinds[0] == 0 && kinds[1] == 0 && kinds[2] == 4 && kinds[3] == 0,
      "zero-area triangles: the square's 2 free sides and the flat triangle's 2 free sides are "
      "borders; no crease or silhouette comes from a triangle without area");
    auto actor = MakeActor(surface);
    std::array<int, 4> drawnKinds;
    const auto drawn = RenderBoth(window, renderer, actor, messages, &drawnKinds);
    std::cout << "  drawn: " << drawn.first << " lines, " << drawn.second << " hull triangles\n";
    ok &= toontest::Check(drawnKinds[0] == 0 && drawnKinds[1] == 0 && drawnKinds[3] == 0,
      "zero-area triangles: the actor draws no silhouette, crease or non-manifold line");
    // Whether the merge keeps the triangle that repeats a point is vtkStaticCleanPolyData's
    // business (9.1 keeps it); the 4 free sides are borders either way.
    ok &= toontest::Check(drawn.first >= 4 && drawn.first <= 5 && drawn.second >= 3,
      "zero-area triangles: the actors draw the 4 or 5 border lines and at least the 3 "
      "triangles with distinct corners");
    ok &= quiet("zero-area triangles: no error or warning");
  }

  // Non-manifold: three triangles on one edge.
  {
    auto surface =
      MakeSurface({ { 0, 0, 0 }, { 0, 1, 0 }, { 1, 0, 0 }, { -1, 0, 0.3 }, { 0, 0, 1 } },
        { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } });
    vtkNew<vtkToonPolyDataSilhouetteExtractor> extractor;
    extractor->SetInputData(surface);
    extractor->Update();
    const auto kinds = CountKinds(extractor->GetOutput());
    ok &= toontest::Check(kinds[3] == 1 && kinds[2] == 6 && kinds[0] == 0,
      "three triangles on one edge: 1 non-manifold edge, 6 borders (no camera: no silhouette)");
    auto actor = MakeActor(surface);
    const auto drawn = RenderBoth(window, renderer, actor, messages);
    ok &= toontest::Check(drawn.first >= 7 && drawn.second == 3,
      "non-manifold: all its edges are drawn, the hull has its 3 triangles");
    ok &= quiet("non-manifold input: no error or warning");
  }

  // No camera yet, no shaded actor, a null, deleted or incomplete one.
  {
    vtkNew<vtkSphereSource> sphere;
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    vtkNew<vtkRenderer> bare;
    vtkNew<vtkToonSilhouetteActor> silhouette;
    vtkNew<vtkToonHullActor> hull;
    silhouette->SetShadedActor(actor);
    hull->SetShadedActor(actor);
    const int drawn = silhouette->RenderOpaqueGeometry(bare) + hull->RenderOpaqueGeometry(bare);
    ok &= toontest::Check(drawn == 0 && !bare->IsActiveCameraCreated(),
      "rendered before its renderer has a camera: nothing drawn, no camera created");
    ok &= toontest::Check(silhouette->GetLastWidth() == -1.0 && hull->GetLastWidth() == -1.0,
      "before any draw the last width is -1");
    ok &= toontest::Check(
      silhouette->GetBounds() && hull->GetBounds(), "bounds are available before any render");

    vtkNew<vtkToonSilhouetteActor> orphan;
    vtkNew<vtkToonHullActor> orphanHull;
    renderer->AddActor(orphan);
    renderer->AddActor(orphanHull);
    renderer->AddActor(actor);
    window->Render();
    ok &= toontest::Check(orphan->GetLastWidth(renderer) == -1.0 &&
        orphan->GetLines()->GetNumberOfCells() == 0 && orphanHull->GetLastWidth(renderer) == -1.0,
      "an outline without a shaded actor draws nothing");
    orphan->SetShadedActor(nullptr);
    orphanHull->SetShadedActor(nullptr);
    window->Render();
    ok &= toontest::Check(orphan->GetTopologySurface() == nullptr, "a null shaded actor is none");

    {
      vtkNew<vtkActor> doomed;
      doomed->SetMapper(mapper);
      orphan->SetShadedActor(doomed);
      orphanHull->SetShadedActor(doomed);
      renderer->AddActor(doomed);
      window->Render();
      ok &= toontest::Check(orphan->GetLastWidth(renderer) > 0.0, "the outline follows it");
      renderer->RemoveActor(doomed);
    }
    window->Render();
    ok &= toontest::Check(
      orphan->GetShadedActor() == nullptr && orphanHull->GetShadedActor() == nullptr,
      "a deleted shaded actor is forgotten, and rendering goes on");

    vtkNew<vtkActor> noMapper;
    vtkNew<vtkActor> noInput;
    vtkNew<vtkPolyDataMapper> emptyMapper;
    noInput->SetMapper(emptyMapper);
    orphan->SetShadedActor(noMapper);
    orphanHull->SetShadedActor(noInput);
    window->Render();
    ok &= toontest::Check(
      orphan->GetTopologySurface() == nullptr && orphanHull->GetTopologySurface() == nullptr,
      "an actor without mapper, or a mapper without input, gives no surface");
    ok &= quiet("no camera, no actor, deleted or incomplete actors: no error or warning");
    renderer->RemoveAllViewProps();
  }

  // A translucent outline is drawn in the translucent pass, prepared the same way.
  {
    vtkNew<vtkSphereSource> sphere;
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    vtkNew<vtkToonHullActor> outline;
    outline->SetShadedActor(actor);
    outline->SetOutlineColor(1.0, 0.0, 0.0);
    outline->GetProperty()->SetOpacity(0.5);
    renderer->AddActor(actor);
    renderer->AddActor(outline);
    renderer->SetBackground(1.0, 1.0, 1.0);
    renderer->ResetCamera();
    window->Render();
    const double first = outline->GetLastWidth(renderer);
    renderer->GetActiveCamera()->Dolly(1.5);
    renderer->ResetCameraClippingRange();
    const toontest::Image image = toontest::Capture(window);
    const double second = outline->GetLastWidth(renderer);
    const int reddish = toontest::CountPixels(image,
      toontest::Region{ 0, 0, 200, 200 },
      [](const toontest::RGB& p) { return p[0] > 200 && p[1] > 100 && p[1] < 160 && p[2] < 160; });
    std::cout << "  translucent hull: widths " << first << " then " << second << " px, " << reddish
              << " half-red pixels\n";
    ok &= toontest::Check(first > 0.0 && second > first && reddish > 50,
      "a translucent outline is drawn, blended, and follows the camera");
    ok &= quiet("translucent outline: no error or warning");
    renderer->RemoveAllViewProps();
    renderer->SetBackground(0.0, 0.0, 0.0);
  }

  // Composite input: refused once, with a warning.
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->Update();
    vtkNew<vtkMultiBlockDataSet> blocks;
    blocks->SetNumberOfBlocks(1);
    blocks->SetBlock(0, sphere->GetOutput());
    vtkNew<vtkCompositePolyDataMapper2> mapper;
    mapper->SetInputDataObject(blocks);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    vtkNew<vtkToonSilhouetteActor> outline;
    vtkNew<vtkTest::ErrorObserver> outlineMessages;
    outline->AddObserver(vtkCommand::WarningEvent, outlineMessages);
    outline->SetShadedActor(actor);
    renderer->AddActor(actor);
    renderer->AddActor(outline);
    renderer->ResetCamera();
    window->Render();
    const bool warned = outlineMessages->GetWarning() &&
      outlineMessages->GetWarningMessage().find("not a vtkPolyData") != std::string::npos;
    outlineMessages->Clear();
    window->Render();
    ok &= toontest::Check(warned && !outlineMessages->GetWarning(),
      "a composite input is refused with one warning naming the fix, not one per frame");
    ok &= quiet("composite input: nothing else reported");
    renderer->RemoveAllViewProps();
  }

  // vtkToonOutline.
  {
    ok &= toontest::Check(
      vtkToonOutline::GetKindFromString("silhouette") == vtkToonOutline::Silhouette &&
        vtkToonOutline::GetKindFromString("HULL") == vtkToonOutline::Hull &&
        vtkToonOutline::GetKindFromString("none") == vtkToonOutline::NoOutline &&
        vtkToonOutline::GetKindFromString("bogus") == -1 &&
        vtkToonOutline::GetKindFromString(nullptr) == -1,
      "kinds from strings: silhouette, hull, none; -1 for anything else");
    bool roundTrip = true;
    for (int kind = vtkToonOutline::NoOutline; kind <= vtkToonOutline::Hull; ++kind)
    {
      roundTrip &= vtkToonOutline::GetKindFromString(vtkToonOutline::GetKindAsString(kind)) == kind;
    }
    ok &= toontest::Check(roundTrip && vtkToonOutline::GetKindAsString(7) == nullptr,
      "kind names round-trip; an unknown kind has no name");

    vtkNew<vtkSphereSource> sphere;
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->AddObserver(vtkCommand::ErrorEvent, messages);
    ok &= toontest::Check(
      vtkToonOutline::AddOutline(renderer, actor, vtkToonOutline::NoOutline) == nullptr &&
        renderer->GetViewProps()->GetNumberOfItems() == 0,
      "AddOutline(none) adds nothing and returns nullptr");
    ok &= quiet("AddOutline(none): no error");
    ok &= toontest::Check(
      vtkToonOutline::AddOutline(nullptr, actor, vtkToonOutline::Silhouette) == nullptr &&
        messages->GetError(),
      "AddOutline without renderer: nullptr and an error");
    messages->Clear();
    ok &= toontest::Check(
      vtkToonOutline::AddOutline(renderer, nullptr, vtkToonOutline::Hull) == nullptr &&
        messages->GetError(),
      "AddOutline without actor: nullptr and an error");
    messages->Clear();
    ok &= toontest::Check(vtkToonOutline::AddOutline(renderer, actor, 7) == nullptr &&
        messages->GetError() && renderer->GetViewProps()->GetNumberOfItems() == 0,
      "AddOutline with an unknown kind: nullptr, an error, nothing added");
    messages->Clear();
  }

  // Refused and clamped settings.
  {
    vtkNew<vtkToonSilhouetteActor> outline;
    vtkNew<vtkTest::ErrorObserver> outlineMessages;
    outline->AddObserver(vtkCommand::ErrorEvent, outlineMessages);
    outline->AddObserver(vtkCommand::WarningEvent, outlineMessages);
    vtkToonDistanceMapping* mapping = outline->GetWidthMapping();
    outline->SetWidthMapping(nullptr);
    ok &= toontest::Check(outlineMessages->GetError() && outline->GetWidthMapping() == mapping,
      "SetWidthMapping(nullptr) is refused with an error");
    outlineMessages->Clear();
    vtkToonEdgeExtractor* extractor = outline->GetEdgeExtractor();
    outline->SetEdgeExtractor(nullptr);
    ok &= toontest::Check(outlineMessages->GetError() && outline->GetEdgeExtractor() == extractor,
      "SetEdgeExtractor(nullptr) is refused with an error");
    outlineMessages->Clear();
    outline->SetMinimumWidth(0.2);
    const bool lowWarned = outlineMessages->GetWarning();
    outlineMessages->Clear();
    outline->SetMaximumWidth(1000.0);
    const bool highWarned = outlineMessages->GetWarning();
    outlineMessages->Clear();
    ok &= toontest::Check(lowWarned && highWarned && mapping->GetMinimum() == 1.0 &&
        mapping->GetMaximum() == vtkToonOutlineActor::HighestWidth,
      "widths outside [1, 64] are clamped with a warning");
    ok &= toontest::Check(outline->ComputeWidth(std::nan("")) == mapping->GetMinimum() &&
        outline->ComputeWidth(0.0) == mapping->GetMaximum(),
      "a NaN distance gives the minimum width, a zero distance the maximum");
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
