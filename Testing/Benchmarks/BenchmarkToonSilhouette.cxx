// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Silhouette costs measured side by side in one run, printed as ratios:
// - the edge extraction alone: vtkPolyDataSilhouette against vtkToonCPUSilhouetteExtractor,
//   first update (per-surface work included) and per camera change (2 degrees), and the
//   extractor's smooth silhouettes against its mesh-edge ones;
// - frames: the painter on vtkToonSurfaceFilter's surface, without and with a
//   vtkToonSilhouetteActor, first frame (pipeline and upload included) and per camera change;
// - many small actors (2k triangles each), without and with silhouettes.
//
//   build/toon-run build/bin/BenchmarkToonSilhouette [--quick | --extraction]
//
// Not a test: timings on a shared machine vary; the ratios are what to read. Each number is
// the median of several runs; frames wait for the GPU (or llvmpipe) to finish.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataSilhouette.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkToonCPUSilhouetteExtractor.h"
#include "vtkToonRenderEnvironment.h"
#include "vtkToonSilhouetteActor.h"
#include "vtkToonSurfaceFilter.h"
#include "vtkToonTopologySurfaceFilter.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

double Milliseconds(const std::function<void()>& work)
{
  const auto start = Clock::now();
  work();
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

vtkSmartPointer<vtkPolyData> Sphere(int resolution)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->Update();
  return sphere->GetOutput();
}

void Row(const char* what, double reference, double ours, const char* referenceName,
  const char* oursName)
{
  std::printf("%-44s %-22s %10.2f ms  %-22s %10.2f ms  ratio %7.3f\n", what, referenceName,
    reference, oursName, ours, ours / reference);
}

// The extraction alone, on a topology surface without a table (each builds its own).
void Extraction(int resolution, int views)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(resolution);
  std::printf("\n%lld triangles (sphere resolution %d)\n",
    static_cast<long long>(sphere->GetNumberOfPolys()), resolution);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.3, 0.2, 3.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);

  std::vector<double> vtkFirst, oursFirst, vtkView, oursView, smoothFirst, smoothView;
  for (int run = 0; run < 3; ++run)
  {
    vtkNew<vtkPolyData> input;
    input->ShallowCopy(sphere);
    vtkNew<vtkPolyDataSilhouette> vtk;
    vtk->SetInputData(input);
    vtk->SetEnableFeatureAngle(0);
    vtk->BorderEdgesOff();
    vtk->SetDirectionToCameraOrigin();
    vtk->SetCamera(camera);
    vtkFirst.push_back(Milliseconds([&] { vtk->Update(); }));

    vtkNew<vtkPolyData> bare;
    bare->ShallowCopy(sphere);
    vtkNew<vtkToonCPUSilhouetteExtractor> ours;
    ours->SetInputData(bare);
    ours->SetCamera(camera);
    oursFirst.push_back(Milliseconds([&] { ours->Update(); }));

    vtkNew<vtkPolyData> bareSmooth;
    bareSmooth->ShallowCopy(sphere);
    vtkNew<vtkToonCPUSilhouetteExtractor> smooth;
    smooth->SetInputData(bareSmooth);
    smooth->SmoothSilhouettesOn();
    smooth->SetCamera(camera);
    smoothFirst.push_back(Milliseconds([&] { smooth->Update(); }));

    for (int view = 0; view < views; ++view)
    {
      camera->Azimuth(2.0);
      vtkView.push_back(Milliseconds([&] { vtk->Update(); }));
      oursView.push_back(Milliseconds([&] { ours->Update(); }));
      smoothView.push_back(Milliseconds([&] { smooth->Update(); }));
    }
    vtk->SetCamera(nullptr);
  }
  Row("extraction, first update", Median(vtkFirst), Median(oursFirst), "vtkPolyDataSilhouette",
    "CPU extractor");
  Row("extraction, per camera change", Median(vtkView), Median(oursView),
    "vtkPolyDataSilhouette", "CPU extractor");
  // The smooth kind beside the mesh-edge kind of the same extractor.
  Row("smooth extraction, first update", Median(oursFirst), Median(smoothFirst),
    "CPU extractor", "CPU smooth");
  Row("smooth extraction, per camera change", Median(oursView), Median(smoothView),
    "CPU extractor", "CPU smooth");
}

struct Scene
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkDistanceBinnedToonPainter> Painter;
  std::vector<vtkSmartPointer<vtkToonSurfaceFilter>> Filters;
  std::vector<vtkSmartPointer<vtkObject>> Keep;

  Scene()
  {
    this->Window->SetOffScreenRendering(1);
    this->Window->SetSize(800, 600);
    this->Window->AddRenderer(this->Renderer);
  }

  void Add(vtkPolyData* surface, bool silhouette, double x)
  {
    auto filter = vtkSmartPointer<vtkToonSurfaceFilter>::New();
    filter->SetInputData(surface);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputConnection(filter->GetOutputPort(vtkToonSurfaceFilter::ShadingSurfacePort));
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->SetPosition(x, 0.0, 0.0);
    this->Painter->Attach(actor);
    this->Renderer->AddActor(actor);
    if (silhouette)
    {
      auto outline = vtkSmartPointer<vtkToonSilhouetteActor>::New();
      outline->SetShadedActor(actor);
      outline->SetTopologyInputConnection(
        filter->GetOutputPort(vtkToonSurfaceFilter::TopologySurfacePort));
      outline->SetDistanceReference(this->Painter->GetDistanceReference());
      this->Renderer->AddActor(outline);
      this->Keep.push_back(outline);
    }
    this->Filters.push_back(filter);
    this->Keep.push_back(mapper);
    this->Keep.push_back(actor);
  }

  double Frame()
  {
    return Milliseconds(
      [&]
      {
        this->Window->Render();
        this->Window->WaitForCompletion();
      });
  }

  double Turn()
  {
    this->Renderer->GetActiveCamera()->Azimuth(2.0);
    this->Renderer->ResetCameraClippingRange();
    return this->Frame();
  }
};

// First frame and frames per camera change, plain (painter) and with silhouettes.
void Frames(int resolution, int frames)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(resolution);
  std::vector<double> first[2], turn[2];
  for (int run = 0; run < 3; ++run)
  {
    for (int silhouette = 0; silhouette < 2; ++silhouette)
    {
      Scene scene;
      vtkNew<vtkPolyData> input;
      input->ShallowCopy(sphere);
      scene.Add(input, silhouette != 0, 0.0);
      scene.Renderer->ResetCamera();
      first[silhouette].push_back(scene.Frame());
      for (int frame = 0; frame < frames; ++frame)
      {
        turn[silhouette].push_back(scene.Turn());
      }
    }
  }
  Row("frame, first (surface filter, upload)", Median(first[0]), Median(first[1]), "painter",
    "painter + silhouette");
  Row("frame, per camera change", Median(turn[0]), Median(turn[1]), "painter",
    "painter + silhouette");
}

void ManyActors(int count, int frames)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(32); // 1,984 triangles
  std::vector<double> turn[2];
  for (int silhouette = 0; silhouette < 2; ++silhouette)
  {
    Scene scene;
    for (int i = 0; i < count; ++i)
    {
      scene.Add(sphere, silhouette != 0, 2.5 * i);
    }
    scene.Renderer->ResetCamera();
    scene.Frame();
    for (int frame = 0; frame < frames; ++frame)
    {
      turn[silhouette].push_back(scene.Turn());
    }
  }
  const std::string what = std::to_string(count) + " actors of 2k triangles, per frame";
  Row(what.c_str(), Median(turn[0]), Median(turn[1]), "painter", "painter + silhouette");
}
}

int main(int argc, char* argv[])
{
  if (!vtkToonRenderEnvironment::CanRender())
  {
    std::cerr << "BenchmarkToonSilhouette: " << vtkToonRenderEnvironment::GetCannotRenderReason()
              << std::endl;
    return 1;
  }
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const bool extractionOnly = argc > 1 && std::strcmp(argv[1], "--extraction") == 0;
  // Resolutions 708 and 1000: 1.0M and 2.0M triangles.
  for (int resolution : quick ? std::vector<int>{ 300 } : std::vector<int>{ 708, 1000 })
  {
    Extraction(resolution, quick ? 3 : 6);
    std::fflush(stdout);
    if (!extractionOnly)
    {
      Frames(resolution, quick ? 3 : 6);
    }
  }
  if (extractionOnly)
  {
    return 0;
  }
  for (int count : quick ? std::vector<int>{ 100 } : std::vector<int>{ 100, 1000 })
  {
    ManyActors(count, quick ? 3 : 5);
  }
  return 0;
}
