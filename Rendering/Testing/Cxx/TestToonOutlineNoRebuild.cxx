// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Moving the camera and changing widths neither rebuilds shaders nor re-runs the
// view-independent pipeline stages.
//
// How shader builds are counted: vtkOpenGLPolyDataMapper calls every render pass on the
// actor's vtkOpenGLRenderPass::RenderPasses() key each time it builds shader source, which
// it does exactly when GetNeedToRebuildShaders() is true, and never otherwise. The test puts
// its own small pass (BuildCounter) on each outline actor's key and counts those calls; the
// hull actor's and the silhouette actor's own passes count the same way
// (GetShaderBuildCount()). The mapper's UpdateShaderEvent, sent at every draw with the
// program in use, shows the program object never changes either.
//
// The checks, in words, for a silhouette actor and a hull actor over 40 frames in which the
// camera turns and dollies and the width mapping changes:
// - the widths of the frames differ (so the test does change them);
// - no shader source is built after the first frame, and each mapper draws with one program;
// - the topology surface and the hull's normals are not recomputed (their modification
//   times stay), the silhouette extractor's edge table is built once, while the extraction
//   itself runs once per frame in which the camera moved and not in a frame where it did not;
// - a colour change on the shaded actor does not run the extraction again, in the outline
//   or in an extractor used on its own, while a rotation of the shaded actor does;
// - changing the value of a vtkShaderProperty custom uniform does not rebuild either (the
//   approach the hull's uniforms could also take).
#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkInformationObjectBaseVectorKey.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkShaderProperty.h"
#include "vtkSphereSource.h"
#include "vtkToonHullActor.h"
#include "vtkToonCPUSilhouetteExtractor.h"
#include "vtkToonSilhouetteActor.h"
#include "vtkUniforms.h"

#include "vtkToonOutlineTestUtilities.h"

#include <set>

namespace
{
// Counts the shader-source builds of the actors it is attached to.
class BuildCounter : public vtkOpenGLRenderPass
{
public:
  static BuildCounter* New();
  vtkTypeMacro(BuildCounter, vtkOpenGLRenderPass);
  void Render(const vtkRenderState*) override {}
  bool PostReplaceShaderValues(std::string&,
    std::string&,
    std::string&,
    vtkAbstractMapper*,
    vtkProp*) override
  {
    ++this->Builds;
    return true;
  }
  int Builds = 0;
};
vtkStandardNewMacro(BuildCounter);

void Attach(vtkActor* actor, BuildCounter* counter)
{
  vtkInformation* keys = actor->GetPropertyKeys();
  if (!keys)
  {
    vtkNew<vtkInformation> newKeys;
    actor->SetPropertyKeys(newKeys);
    keys = newKeys;
  }
  // Set() takes one reference, which the keys give back (VTK 9.1's Append() takes two).
  vtkOpenGLRenderPass::RenderPasses()->Set(
    keys, counter, keys->Length(vtkOpenGLRenderPass::RenderPasses()));
}

struct ProgramLog
{
  std::set<void*> Programs;
  int Draws = 0;
};

void LogProgram(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* log = static_cast<ProgramLog*>(clientData);
  log->Programs.insert(callData);
  ++log->Draws;
}

struct ExecutionCount
{
  int Runs = 0;
};

void CountRun(vtkObject*, unsigned long, void* clientData, void*)
{
  ++static_cast<ExecutionCount*>(clientData)->Runs;
}
}

int TestToonOutlineNoRebuild(int, char*[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(48);
  source->SetPhiResolution(32);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkActor> shaded;
  shaded->SetMapper(mapper);
  vtkNew<vtkActor> shadedRight;
  shadedRight->SetMapper(mapper);
  shadedRight->SetPosition(1.5, 0.0, 0.0);

  vtkNew<vtkToonSilhouetteActor> silhouette;
  silhouette->SetShadedActor(shaded);
  vtkNew<vtkToonHullActor> hull;
  hull->SetShadedActor(shadedRight);
  hull->SetWidthMapping(silhouette->GetWidthMapping());
  silhouette->SetMaximumWidth(12.0);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(shaded);
  renderer->AddActor(shadedRight);
  renderer->AddActor(silhouette);
  renderer->AddActor(hull);
  auto window = toonoutline::MakeWindowWith(renderer, 300, 300);
  renderer->ResetCamera();

  vtkNew<BuildCounter> silhouetteBuilds;
  vtkNew<BuildCounter> hullBuilds;
  Attach(silhouette, silhouetteBuilds);
  Attach(hull, hullBuilds);

  ProgramLog silhouettePrograms, hullPrograms;
  vtkNew<vtkCallbackCommand> logSilhouette;
  logSilhouette->SetCallback(LogProgram);
  logSilhouette->SetClientData(&silhouettePrograms);
  silhouette->GetMapper()->AddObserver(vtkCommand::UpdateShaderEvent, logSilhouette);
  vtkNew<vtkCallbackCommand> logHull;
  logHull->SetCallback(LogProgram);
  logHull->SetClientData(&hullPrograms);
  hull->GetMapper()->AddObserver(vtkCommand::UpdateShaderEvent, logHull);

  ExecutionCount extractions;
  vtkNew<vtkCallbackCommand> countExtraction;
  countExtraction->SetCallback(CountRun);
  countExtraction->SetClientData(&extractions);
  silhouette->GetEdgeExtractor()->AddObserver(vtkCommand::StartEvent, countExtraction);

  window->Render();
  const int silhouetteFirst = silhouetteBuilds->Builds;
  const int hullFirst = hullBuilds->Builds;
  const int hullOwnFirst = hull->GetShaderBuildCount();
  const int silhouetteOwnFirst = silhouette->GetShaderBuildCount();
  const vtkMTimeType topologyTime = silhouette->GetTopologySurface()->GetMTime();
  const vtkMTimeType hullTopologyTime = hull->GetTopologySurface()->GetMTime();
  const vtkMTimeType hullSurfaceTime = hull->GetHullSurface()->GetMTime();
  auto* extractor =
    vtkToonCPUSilhouetteExtractor::SafeDownCast(silhouette->GetEdgeExtractor());
  const int tablesFirst = extractor ? extractor->GetEdgeTableBuildCount() : -1;
  const int extractionsFirst = extractions.Runs;
  silhouettePrograms = ProgramLog();
  hullPrograms = ProgramLog();

  constexpr int Frames = 40;
  std::set<double> widths;
  vtkCamera* camera = renderer->GetActiveCamera();
  for (int frame = 0; frame < Frames; ++frame)
  {
    camera->Azimuth(4.0);
    camera->Dolly(frame % 2 ? 1.03 : 0.99);
    silhouette->GetWidthMapping()->SetK(6.0 + 0.2 * frame);
    hull->SetDepthOffset(0.0001 + 0.00001 * frame);
    renderer->ResetCameraClippingRange();
    window->Render();
    widths.insert(silhouette->GetLastWidth(renderer));
    widths.insert(hull->GetLastWidth(renderer));
  }
  // One more frame without any change: no extraction.
  const int extractionsBeforeStill = extractions.Runs;
  window->Render();
  const int stillExtractions = extractions.Runs - extractionsBeforeStill;

  std::cout << "  " << widths.size() << " different widths over " << Frames << " frames\n"
            << "  shader builds, first frame / after: silhouette " << silhouetteFirst << " / "
            << silhouetteBuilds->Builds - silhouetteFirst << " (its own count "
            << silhouetteOwnFirst << " / " << silhouette->GetShaderBuildCount() - silhouetteOwnFirst
            << "), hull " << hullFirst << " / " << hullBuilds->Builds - hullFirst
            << " (hull's own count " << hullOwnFirst << " / "
            << hull->GetShaderBuildCount() - hullOwnFirst << ")\n"
            << "  programs used after the first frame: silhouette "
            << silhouettePrograms.Programs.size() << " in " << silhouettePrograms.Draws
            << " draws, hull " << hullPrograms.Programs.size() << " in " << hullPrograms.Draws
            << " draws\n"
            << "  extractions: " << extractionsFirst << " in the first frame, "
            << extractionsBeforeStill - extractionsFirst << " in " << Frames << " moving frames, "
            << stillExtractions << " in a still frame; edge tables built: "
            << (extractor ? extractor->GetEdgeTableBuildCount() : -1) << "\n";

  bool ok = true;
  ok &= toontest::Check(widths.size() > 20, "the widths change from frame to frame");
  ok &= toontest::Check(
    silhouetteFirst >= 1 && silhouetteOwnFirst >= 1 && hullFirst >= 1 && hullOwnFirst >= 1,
    "the first frame builds the outlines' shaders, the silhouette shift and the hull included");
  ok &= toontest::Check(silhouetteBuilds->Builds == silhouetteFirst &&
      silhouette->GetShaderBuildCount() == silhouetteOwnFirst,
    "turning, dollying and new widths never rebuild the silhouette actor's shaders");
  ok &=
    toontest::Check(hullBuilds->Builds == hullFirst && hull->GetShaderBuildCount() == hullOwnFirst,
      "turning, dollying, new widths and depth offsets never rebuild the hull actor's shaders");
  ok &=
    toontest::Check(silhouettePrograms.Programs.size() == 1 && hullPrograms.Programs.size() == 1,
      "each outline draws with one and the same shader program in every frame");
  ok &= toontest::Check(silhouette->GetTopologySurface()->GetMTime() == topologyTime &&
      hull->GetTopologySurface()->GetMTime() == hullTopologyTime,
    "the topology surfaces (triangulate, merge) are not recomputed when the camera moves");
  ok &= toontest::Check(hull->GetHullSurface()->GetMTime() == hullSurfaceTime,
    "the hull's averaged normals are not recomputed when the camera moves");
  ok &= toontest::Check(
    extractor && extractor->GetEdgeTableBuildCount() == tablesFirst && tablesFirst == 1,
    "the extractor's view-independent edge table is built once");
  ok &= toontest::Check(extractions.Runs - extractionsFirst == Frames && stillExtractions == 0,
    "the silhouette extraction runs once per camera move and not when nothing moved");

  // A new colour changes the shaded actor's MTime, and VTK then bumps its matrix's MTime,
  // but not the matrix: no extraction. A rotation: one.
  const int beforeColour = extractions.Runs;
  shaded->GetProperty()->SetColor(0.2, 0.4, 0.9);
  window->Render();
  const int colourExtractions = extractions.Runs - beforeColour;
  shaded->RotateZ(15.0);
  window->Render();
  const int rotateExtractions = extractions.Runs - beforeColour - colourExtractions;
  // The same for an extractor on its own, whose pipeline reads the prop matrix.
  vtkNew<vtkToonCPUSilhouetteExtractor> alone;
  alone->SetInputConnection(source->GetOutputPort());
  alone->SetCamera(camera);
  alone->SetProp3D(shaded);
  ExecutionCount aloneRuns;
  vtkNew<vtkCallbackCommand> countAlone;
  countAlone->SetCallback(CountRun);
  countAlone->SetClientData(&aloneRuns);
  alone->AddObserver(vtkCommand::StartEvent, countAlone);
  alone->Update();
  shaded->GetProperty()->SetColor(0.9, 0.4, 0.2);
  alone->Update();
  const int aloneColour = aloneRuns.Runs - 1;
  shaded->RotateZ(15.0);
  alone->Update();
  const int aloneRotate = aloneRuns.Runs - 1 - aloneColour;
  std::cout << "  extractions for a colour change / a rotation of the shaded actor: outline "
            << colourExtractions << " / " << rotateExtractions << ", extractor on its own "
            << aloneColour << " / " << aloneRotate << "\n";
  ok &= toontest::Check(colourExtractions == 0 && aloneColour == 0,
    "a colour change on the shaded actor does not run the extraction again");
  ok &= toontest::Check(
    rotateExtractions == 1 && aloneRotate == 1, "a rotation of the shaded actor runs it once");

  // The same property of vtkShaderProperty custom uniforms: a value change is no rebuild.
  hull->GetShaderProperty()->AddVertexShaderReplacement("//VTK::CustomEnd::Impl",
    true,
    "//VTK::CustomEnd::Impl\n  if (toonTestValue < -1.0e30) { gl_Position.x += 1.0; }\n",
    false);
  hull->GetShaderProperty()->GetVertexCustomUniforms()->SetUniformf("toonTestValue", 0.0f);
  window->Render();
  const int withUniform = hullBuilds->Builds;
  for (int frame = 0; frame < 10; ++frame)
  {
    hull->GetShaderProperty()->GetVertexCustomUniforms()->SetUniformf(
      "toonTestValue", static_cast<float>(frame));
    window->Render();
  }
  std::cout << "  hull builds with a custom uniform: " << withUniform - hullFirst << " to add it, "
            << hullBuilds->Builds - withUniform << " for 10 new values\n";
  ok &= toontest::Check(withUniform > hullFirst && hullBuilds->Builds == withUniform,
    "adding a vtkShaderProperty custom uniform rebuilds once; new values never do");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
