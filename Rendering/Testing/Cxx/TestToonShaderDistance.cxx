// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
//
// The painter measures each draw's distance in the fragment shader, from the draw's own
// model-view matrix, and evaluates the band mapping there. This test checks that the
// shader and the C++ side (GetBandCount(), vtkToonDistanceMapping) agree: for every
// mapping mode at three distances, in scene-size units, with bounds set from outside, for
// data far from the origin (where VTK shifts and scales vertex coordinates), the shading
// levels counted in the picture equal the band count reported. It also checks that a
// mapper whose light code lacks the variables the banding reads gets one warning, smooth
// shading, and no counted shader build.
#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShader.h"
#include "vtkSphereSource.h"
#include "vtkTestErrorObserver.h"
#include "vtkToonDistanceMapping.h"
#include "vtkToonDistanceReference.h"

#include "vtkToonTestUtilities.h"

#include <sstream>

namespace
{
/**
 * A poly-data mapper whose light code declares its light sums in another spelling, as
 * another VTK version might: `vec3 diffuse=` instead of `vec3 diffuse =`. Same GLSL.
 */
class RespelledLightMapper : public vtkOpenGLPolyDataMapper
{
public:
  static RespelledLightMapper* New();
  vtkTypeMacro(RespelledLightMapper, vtkOpenGLPolyDataMapper);

protected:
  void ReplaceShaderLight(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* actor) override
  {
    this->Superclass::ReplaceShaderLight(shaders, ren, actor);
    std::string source = shaders[vtkShader::Fragment]->GetSource();
    for (const char* name : { "diffuse", "specular" })
    {
      const std::string from = std::string("vec3 ") + name + " =";
      const std::string to = std::string("vec3 ") + name + "=";
      for (auto at = source.find(from); at != std::string::npos; at = source.find(from))
      {
        source.replace(at, from.size(), to);
      }
    }
    shaders[vtkShader::Fragment]->SetSource(source);
  }
};
vtkStandardNewMacro(RespelledLightMapper);

struct Scene
{
  vtkSmartPointer<vtkActor> Actor;
  vtkNew<vtkRenderer> Renderer;
  vtkSmartPointer<vtkRenderWindow> Window = toontest::MakeWindow(160, 160);

  explicit Scene(vtkSmartPointer<vtkActor> actor)
    : Actor(actor)
  {
    this->Renderer->SetBackground(1.0, 1.0, 1.0);
    this->Renderer->AddActor(actor);
    toontest::UseSideLight(this->Renderer);
    this->Window->AddRenderer(this->Renderer);
  }

  /// Puts the camera `distance` in front of the actor's centre, renders, counts levels.
  int LevelsAt(double distance)
  {
    const double* b = this->Actor->GetBounds();
    toontest::LookDownZ(this->Renderer, 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]),
      0.5 * (b[4] + b[5]) + distance);
    return this->Levels();
  }

  /// Renders from the camera as it is, counts levels.
  int Levels()
  {
    const toontest::Image image = toontest::Capture(this->Window);
    const toontest::RGB white = { 255, 255, 255 };
    return static_cast<int>(
      toontest::Levels(image, toontest::Region{ 0, 0, 160, 160 }, toontest::NotBackground(white))
        .size());
  }
};

/// Levels in the picture against the painter's band count, printed and checked.
bool Agree(Scene& scene, vtkDistanceBinnedToonPainter* painter, double distance, int expected,
  const std::string& what)
{
  const int levels = scene.LevelsAt(distance);
  const double bands = painter->GetBandCount(scene.Actor, scene.Renderer);
  std::ostringstream text;
  text << what << " at " << distance << ": " << levels << " levels, band count " << bands
       << ", expected " << expected;
  return toontest::Check(levels == expected && bands == expected, text.str());
}
}

int TestToonShaderDistance(int, char*[])
{
  if (toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  bool ok = true;

  // Every mapping mode, evaluated in the shader, at three distances.
  Scene scene(toontest::MakeSphereActor(0.0, 0.0, 0.0));
  vtkNew<vtkDistanceBinnedToonPainter> painter;
  vtkToonDistanceMapping* mapping = painter->GetBandMapping();
  mapping->SetRange(2.0, 8.0);
  ok &= painter->Attach(scene.Actor);
  mapping->SetModeToInverseDistance();
  mapping->SetK(30.0);
  ok &= Agree(scene, painter, 4.3, 7, "K/d, K = 30");  // 6.98
  ok &= Agree(scene, painter, 9.0, 3, "K/d, K = 30");  // 3.33
  ok &= Agree(scene, painter, 13.0, 2, "K/d, K = 30"); // 2.31
  mapping->SetModeToLinear();
  mapping->SetNearDistance(3.0);
  mapping->SetFarDistance(15.0);
  ok &= Agree(scene, painter, 4.3, 7, "linear 3..15"); // 7.35
  ok &= Agree(scene, painter, 9.3, 5, "linear 3..15"); // 4.85
  ok &= Agree(scene, painter, 13.0, 3, "linear 3..15"); // 3.0
  mapping->SetModeToLogarithmic();
  mapping->SetNearDistance(2.0);
  mapping->SetFarDistance(20.0);
  ok &= Agree(scene, painter, 4.3, 6, "log 2..20"); // 6.01
  ok &= Agree(scene, painter, 9.0, 4, "log 2..20"); // 4.08
  ok &= Agree(scene, painter, 13.0, 3, "log 2..20"); // 3.12

  // The draws keep the reference point from frame to frame while nothing it is computed from
  // changes; moved data is measured to its new centre in the next frame.
  mapping->SetModeToInverseDistance();
  mapping->SetK(30.0);
  ok &= Agree(scene, painter, 4.3, 7, "K/d, K = 30, before the sphere moves");
  auto* source = vtkSphereSource::SafeDownCast(scene.Actor->GetMapper()->GetInputAlgorithm());
  source->SetCenter(0.0, 0.0, -5.0); // 9.3 from the camera, which stays: 3.2 bands
  scene.Renderer->ResetCameraClippingRange();
  const int movedLevels = scene.Levels();
  const double movedBands = painter->GetBandCount(scene.Actor, scene.Renderer);
  std::cout << "sphere moved 5 away: " << movedLevels << " levels, band count " << movedBands
            << ", expected 3\n";
  ok &= toontest::Check(movedLevels == 3 && movedBands == 3,
    "the shader measures to the moved sphere's centre, as GetBandCount() does");
  source->SetCenter(0.0, 0.0, 0.0);

  // Scene-size units: K = 15 scene sizes of 2 world units is K = 30 world units.
  mapping->SetModeToInverseDistance();
  mapping->SetK(15.0);
  painter->GetDistanceReference()->SetUnitToSceneSize();
  painter->GetDistanceReference()->SetSceneSize(2.0);
  ok &= Agree(scene, painter, 4.3, 7, "K/d in scene sizes, K = 15, size 2");
  // Bounds set from outside: measured to their centre, 5 behind the sphere; their diagonal
  // (2 * sqrt(3) * 2) is the scene size once SetSceneSize is back to 0 (derived).
  painter->GetDistanceReference()->SetBounds(-2.0, 2.0, -2.0, 2.0, -7.0, -3.0);
  painter->GetDistanceReference()->SetSceneSize(0.0);
  mapping->SetK(3.2 * 9.3 / (4.0 * std::sqrt(3.0))); // 3.2 bands at 9.3 world units
  ok &= Agree(scene, painter, 4.3, 3, "K/d to the centre of outside bounds");
  ok &= toontest::Check(std::abs(painter->GetDistance(scene.Actor, scene.Renderer) -
                          9.3 / (4.0 * std::sqrt(3.0))) < 1e-9,
    "the reported distance is to the outside bounds' centre, in units of their diagonal");

  // Data far from the origin: VTK stores its vertices shifted and scaled, and the painter
  // moves its reference point into those coordinates.
  Scene far(toontest::MakeSphereActor(4.0e6, -3.0e6, 2.0e6));
  vtkNew<vtkDistanceBinnedToonPainter> farPainter;
  farPainter->GetBandMapping()->SetK(30.0);
  farPainter->GetBandMapping()->SetRange(2.0, 8.0);
  ok &= farPainter->Attach(far.Actor);
  ok &= Agree(far, farPainter, 4.3, 7, "K/d far from the origin");
  ok &= Agree(far, farPainter, 9.0, 3, "K/d far from the origin");
  auto* farMapper = vtkOpenGLPolyDataMapper::SafeDownCast(far.Actor->GetMapper());
  vtkOpenGLVertexBufferObject* vbo =
    farMapper && farMapper->GetVBOs() ? farMapper->GetVBOs()->GetVBO("vertexMC") : nullptr;
  ok &= toontest::Check(vbo && vbo->GetCoordShiftAndScaleEnabled(),
    "VTK did shift and scale the far sphere's vertices (the case this checks)");

  // Light code that does not read as the painter expects: one warning, VTK's shading.
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(96);
  sphere->SetPhiResolution(96);
  auto respelled = toontest::MakeSphereActor(0.0, 0.0, 0.0);
  vtkNew<RespelledLightMapper> respelledMapper;
  respelledMapper->SetInputConnection(sphere->GetOutputPort());
  respelled->SetMapper(respelledMapper);
  Scene odd(respelled);
  vtkNew<vtkDistanceBinnedToonPainter> oddPainter;
  vtkNew<vtkTest::ErrorObserver> warnings;
  oddPainter->AddObserver(vtkCommand::WarningEvent, warnings);
  int warningCount = 0;
  vtkNew<vtkCallbackCommand> counter;
  counter->SetClientData(&warningCount);
  counter->SetCallback([](vtkObject*, unsigned long, void* count, void*)
    { ++*static_cast<int*>(count); });
  oddPainter->AddObserver(vtkCommand::WarningEvent, counter);
  ok &= oddPainter->Attach(respelled);
  const int smooth = odd.LevelsAt(4.3);
  odd.Actor->GetProperty()->SetInterpolationToFlat(); // a second shader build
  odd.LevelsAt(4.3);
  std::cout << "respelled light code: " << smooth << " levels, "
            << warningCount << " warning(s), "
            << oddPainter->GetShaderBuildCount() << " counted builds\n";
  ok &= toontest::Check(smooth > 10, "it is drawn with VTK's smooth shading");
  ok &= toontest::Check(warningCount == 1 &&
      warnings->GetWarningMessage().find("diffuse") != std::string::npos,
    "the painter warns once, naming what it looked for");
  ok &= toontest::Check(
    oddPainter->GetShaderBuildCount() == 0, "builds it did not change are not counted");

  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
