// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// toon-bench: the one benchmark of ToonVTK. Every comparison (a table group and a size) is
// a set of kinds measured in the same run: after one warm-up run of each, the repetitions go
// round the kinds in turn (the order rotated every repetition), so a load that comes and goes
// on a shared machine falls on all of them. For each kind it prints the median, min and max
// of the wall time and the CPU time (all threads of this process, or the child's), and the
// ratio to the comparison's baseline kind: the median of the per-repetition ratios, each
// from a pair measured one after the other.
//
//   build/toon-run build/bin/toon-bench [--quick] [--repetitions=N] [--csv=FILE]
//                                       [--only=GROUP[,GROUP]] [--toon-render=PATH]
//                                       [--data=DIR] [--kinds=KIND[,KIND]]
//                                       [--max-triangles=N] [--rows=ROWS[,ROWS]]
//                                       [--actor-triangles=N]
//
// Groups: frame (frame time, camera turning), first (time to the first picture), view (the
// host time of one camera change: vtkPolyDataSilhouette's update against the CPU extractor's
// and the GPU silhouette kind's render path without its draw call; then the first update of
// a new vtkPolyDataSilhouette against a new CPU extractor's, both on a topology surface
// without an edge table, and the CPU extractor's on one that carries it), filter
// (vtkToonSurfaceFilter against vtkDataSetSurfaceFilter + vtkPolyDataNormals), toon-render
// (the tool end to end on a generated file, with the child's peak memory; at 1M triangles
// plain VTK and the silhouette again with llvmpipe in one thread, on whose peaks issue 9's
// memory target is judged), screen (the screen outline's frame against the painter's alone
// at 100k, 2M and 8M triangles, and the pass's own stages timed on their own: from the end
// of the scene's draw, finished, to the end of the frame, finished, their change with the
// triangle count judged on their CPU time; not in --quick runs unless named). --kinds keeps
// only the named rendering kinds (plain, the baseline, is always kept): --kinds=painter for the
// painter's rows alone. --max-triangles leaves out the surface-filter, screen and toon-render
// rows of spheres above N triangles (the 8M ones), for a full run that must fit a time.
// --rows keeps only the frame and first rows by triangle count (--rows=triangles) or by actor
// count (--rows=actors); both by default. --actor-triangles sets the triangles of each actor
// in the rows by actor count (default 1,000; issue 9 states its many-actor target for 2,000).
//
// To add a row: a rendering kind is one entry of RenderKinds() (a name and what it adds to
// a scene of shaded actors); a surface kind is one entry of FilterKinds(); a toon-render
// kind is one entry of ToolKinds() (its command-line options). Sizes are in main().
#include "vtkToonFiniteElementGrids.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkDistanceBinnedToonPainter.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkPolyDataSilhouette.h"
#include "vtkRenderPass.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkSphereSource.h"
#include "vtkToonCPUSilhouetteExtractor.h"
#include "vtkToonGPUSilhouetteMapper.h"
#include "vtkToonOutline.h"
#include "vtkToonScreenOutlinePass.h"
#include "vtkToonOutlineActor.h"
#include "vtkToonRenderEnvironment.h"
#include "vtkToonSilhouetteActor.h"
#include "vtkToonSurfaceFilter.h"
#include "vtkVersion.h"
#include "vtkXMLPolyDataWriter.h"

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace
{
//------------------------------------------------------------------------------
// Measuring
//------------------------------------------------------------------------------

/// One timed run of one kind.
struct Sample
{
  double WallMs = 0.0;
  double CpuMs = 0.0;
  double PeakMiB = 0.0; // the child's peak resident memory (GNU time); 0 when none was measured
};

double CpuMsOfSelf()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return 1e3 * (usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
    1e-3 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

/**
 * One kind of one comparison: Prepare() once (not timed), then Run() once per repetition,
 * timed by the caller unless it fills the sample itself (a child process), then After(),
 * not timed.
 */
class Trial
{
public:
  virtual ~Trial() = default;
  virtual void Prepare() {}
  /// Runs once; returns true when it measured sample itself.
  virtual bool Run(Sample& sample) = 0;
  virtual void After() {}
};

struct Kind
{
  std::string Name;
  std::function<std::unique_ptr<Trial>()> Make;
};

struct Result
{
  std::string Group, Case, Kind, Baseline;
  double X = 0.0; // the size plotted: triangles, actors or cells
  std::vector<Sample> Samples;
  std::vector<double> WallRatios, CpuRatios; // per repetition, to the baseline's
};

double Median(std::vector<double> v)
{
  if (v.empty())
  {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<double> Field(const std::vector<Sample>& samples, double Sample::*field)
{
  std::vector<double> values;
  for (const auto& s : samples)
  {
    values.push_back(s.*field);
  }
  return values;
}

std::vector<Result> Results;

/// The rendering kinds asked for with --kinds (empty: all).
std::string RenderKindsWanted;

/// The triangles of each actor in the rows by actor count (--actor-triangles).
vtkIdType TrianglesPerActor = 1000;

/// The actors' triangles for which issue 9 states its many-actor target.
constexpr vtkIdType ManyActorTargetTriangles = 2000;

/**
 * Measures kinds against kinds[0] (the baseline): a warm-up run of each, then repetitions
 * rounds, each running every kind once, starting one further along every round.
 */
void Compare(const std::string& group, const std::string& name, double x,
  const std::vector<Kind>& kinds, int repetitions)
{
  std::cerr << "toon-bench: " << group << " " << name << " ..." << std::endl;
  std::vector<std::unique_ptr<Trial>> trials;
  for (const auto& kind : kinds)
  {
    trials.push_back(kind.Make());
    trials.back()->Prepare();
  }
  const auto runOnce = [&](size_t k)
  {
    Sample sample;
    const double cpu = CpuMsOfSelf();
    const auto start = std::chrono::steady_clock::now();
    const bool own = trials[k]->Run(sample);
    if (!own)
    {
      sample.WallMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
          .count();
      sample.CpuMs = CpuMsOfSelf() - cpu;
    }
    trials[k]->After();
    return sample;
  };
  for (size_t k = 0; k < trials.size(); ++k)
  {
    runOnce(k); // warm-up
  }
  std::vector<Result> results(kinds.size());
  for (size_t k = 0; k < kinds.size(); ++k)
  {
    results[k].Group = group;
    results[k].Case = name;
    results[k].Kind = kinds[k].Name;
    results[k].Baseline = kinds[0].Name;
    results[k].X = x;
  }
  for (int r = 0; r < repetitions; ++r)
  {
    std::vector<Sample> round(kinds.size());
    for (size_t i = 0; i < kinds.size(); ++i)
    {
      const size_t k = (i + r) % kinds.size();
      round[k] = runOnce(k);
    }
    for (size_t k = 0; k < kinds.size(); ++k)
    {
      results[k].Samples.push_back(round[k]);
      results[k].WallRatios.push_back(round[k].WallMs / std::max(round[0].WallMs, 1e-9));
      results[k].CpuRatios.push_back(round[k].CpuMs / std::max(round[0].CpuMs, 1e-9));
    }
  }
  trials.clear();
  Results.insert(Results.end(), results.begin(), results.end());
}

//------------------------------------------------------------------------------
// Rendering rows
//------------------------------------------------------------------------------

vtkSmartPointer<vtkPolyData> Sphere(vtkIdType triangles)
{
  // vtkSphereSource with resolution r in theta and phi gives 2 r (r - 2) + 2 r triangles.
  const int r = std::max(8, static_cast<int>(std::lround(std::sqrt(triangles / 2.0)) + 1));
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(r);
  sphere->SetPhiResolution(r);
  sphere->Update();
  return sphere->GetOutput();
}

/// What a scene is made of: count actors of one surface, on a grid.
struct SceneSpec
{
  vtkSmartPointer<vtkPolyData> Shading;
  vtkSmartPointer<vtkPolyData> Topology;
  int Actors = 1;
  // The window's multisampling: -1 leaves VTK's default (8 samples where the driver has them).
  int MultiSamples = -1;
};

/// A window with the actors of a spec, shaded as VTK shades them.
struct Scene
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  std::vector<vtkSmartPointer<vtkActor>> Actors;
  vtkNew<vtkDistanceBinnedToonPainter> Painter;

  explicit Scene(const SceneSpec& spec)
  {
    this->Window->SetOffScreenRendering(1);
    this->Window->SetSize(800, 600);
    if (spec.MultiSamples >= 0)
    {
      this->Window->SetMultiSamples(spec.MultiSamples);
    }
    this->Window->AddRenderer(this->Renderer);
    const int side = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(spec.Actors))));
    for (int i = 0; i < spec.Actors; ++i)
    {
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputData(spec.Shading);
      mapper->ScalarVisibilityOff();
      auto actor = vtkSmartPointer<vtkActor>::New();
      actor->SetMapper(mapper);
      actor->SetPosition(2.5 * (i % side), 2.5 * ((i / side) % side), 2.5 * (i / (side * side)));
      this->Renderer->AddActor(actor);
      this->Actors.push_back(actor);
    }
    this->Renderer->ResetCamera();
  }

  void AttachPainter()
  {
    for (auto& actor : this->Actors)
    {
      this->Painter->Attach(actor);
    }
  }

  /// Outlines of `kind`; `smooth`: silhouettes of the smooth surface (CPU extractor).
  void AddOutlines(const SceneSpec& spec, int kind, bool smooth = false)
  {
    for (auto& actor : this->Actors)
    {
      vtkToonOutlineActor* outline = vtkToonOutline::AddOutline(this->Renderer, actor, kind);
      outline->SetTopologyInputData(spec.Topology);
      outline->SetDistanceReference(this->Painter->GetDistanceReference());
      auto* silhouette = vtkToonSilhouetteActor::SafeDownCast(outline);
      if (smooth && silhouette)
      {
        vtkToonCPUSilhouetteExtractor::SafeDownCast(silhouette->GetEdgeExtractor())
          ->SmoothSilhouettesOn();
      }
      this->Outlines.push_back(outline);
    }
  }

  std::vector<vtkProp*> Outlines; // the renderer keeps them

  void Draw()
  {
    this->Window->Render();
    this->Window->WaitForCompletion();
  }
};

/// A rendering kind: its name and what it adds to a scene of VTK-shaded actors.
struct RenderKind
{
  std::string Name;
  std::function<void(Scene&, const SceneSpec&)> Dress;
};

/// The rendering kinds compared in every frame and first-picture row, the baseline first.
std::vector<RenderKind> RenderKinds()
{
  return {
    { "plain", [](Scene&, const SceneSpec&) {} },
    { "painter", [](Scene& s, const SceneSpec&) { s.AttachPainter(); } },
    { "painter+hull",
      [](Scene& s, const SceneSpec& spec)
      {
        s.AttachPainter();
        s.AddOutlines(spec, vtkToonOutline::Hull);
      } },
    { "painter+silhouette",
      [](Scene& s, const SceneSpec& spec)
      {
        s.AttachPainter();
        s.AddOutlines(spec, vtkToonOutline::Silhouette);
      } },
    { "painter+smooth",
      [](Scene& s, const SceneSpec& spec)
      {
        s.AttachPainter();
        s.AddOutlines(spec, vtkToonOutline::Silhouette, true);
      } },
    { "painter+gpu-silhouette",
      [](Scene& s, const SceneSpec& spec)
      {
        s.AttachPainter();
        s.AddOutlines(spec, vtkToonOutline::Silhouette);
        for (vtkProp* prop : s.Outlines)
        {
          vtkToonSilhouetteActor::SafeDownCast(prop)->SetSilhouetteExtractorToGPU();
        }
      } },
    { "painter+screen",
      [](Scene& s, const SceneSpec&)
      {
        s.AttachPainter();
        vtkToonOutline::AddScreenOutline(s.Renderer)
          ->SetDistanceReference(s.Painter->GetDistanceReference());
      } },
  };
}

/// Frame time: Frames frames, the camera turning a degree before each; per frame.
class FrameTrial : public Trial
{
public:
  FrameTrial(std::shared_ptr<SceneSpec> spec, RenderKind kind, int frames)
    : Spec(std::move(spec))
    , Dress(std::move(kind))
    , Frames(frames)
  {
  }
  void Prepare() override
  {
    this->View = std::make_unique<Scene>(*this->Spec);
    this->Dress.Dress(*this->View, *this->Spec);
    this->View->Draw(); // shaders, buffers and edge tables are made here, not timed
  }
  bool Run(Sample& sample) override
  {
    const double cpu = CpuMsOfSelf();
    const auto start = std::chrono::steady_clock::now();
    for (int f = 0; f < this->Frames; ++f)
    {
      this->View->Renderer->GetActiveCamera()->Azimuth(1.0);
      this->View->Draw();
    }
    sample.WallMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() /
      this->Frames;
    sample.CpuMs = (CpuMsOfSelf() - cpu) / this->Frames;
    return true;
  }

private:
  std::shared_ptr<SceneSpec> Spec;
  RenderKind Dress;
  int Frames;
  std::unique_ptr<Scene> View;
};

/// Time to the first picture: a new window, its actors and their first frame.
class FirstFrameTrial : public Trial
{
public:
  FirstFrameTrial(std::shared_ptr<SceneSpec> spec, RenderKind kind)
    : Spec(std::move(spec))
    , Dress(std::move(kind))
  {
  }
  bool Run(Sample&) override
  {
    this->View = std::make_unique<Scene>(*this->Spec);
    this->Dress.Dress(*this->View, *this->Spec);
    this->View->Draw();
    return false;
  }
  void After() override { this->View.reset(); }

private:
  std::shared_ptr<SceneSpec> Spec;
  RenderKind Dress;
  std::unique_ptr<Scene> View;
};

/**
 * A pass with a stopwatch: it renders its delegate, waits for the GL work to finish and
 * notes the time. As the screen outline pass's delegate (a vtkRenderStepsPass inside) it
 * marks the scene's end; as the renderer's pass, around the screen outline pass, the
 * outline's end; the stages are timed between the two, without the window's end of frame.
 */
class StopwatchPass : public vtkRenderPass
{
public:
  static StopwatchPass* New();
  vtkTypeMacro(StopwatchPass, vtkRenderPass);
  void Render(const vtkRenderState* s) override
  {
    this->Delegate->Render(s);
    this->NumberOfRenderedProps = this->Delegate->GetNumberOfRenderedProps();
    s->GetRenderer()->GetRenderWindow()->WaitForCompletion();
    this->End = std::chrono::steady_clock::now();
    this->EndCpuMs = CpuMsOfSelf();
  }
  void ReleaseGraphicsResources(vtkWindow* w) override
  {
    this->Delegate->ReleaseGraphicsResources(w);
  }
  vtkSmartPointer<vtkRenderPass> Delegate = vtkSmartPointer<vtkRenderStepsPass>::New();
  std::chrono::steady_clock::time_point End;
  double EndCpuMs = 0.0;

protected:
  StopwatchPass() = default;
  ~StopwatchPass() override = default;
};
vtkStandardNewMacro(StopwatchPass);

std::string Fixed(double value, int digits);

/// The screen outline's own stages per frame: the painted scene with the pass, the camera
/// turning; the time from the scene's draw finished to the pass's work finished, per frame
/// (wall; the CPU field is the process's CPU time over the same span, llvmpipe's threads
/// included).
class ScreenStagesTrial : public Trial
{
public:
  /// `kind`: the painter+screen kind, whose scene this times.
  ScreenStagesTrial(std::shared_ptr<SceneSpec> spec, RenderKind kind, int frames)
    : Spec(std::move(spec))
    , Dress(std::move(kind))
    , Frames(frames)
  {
  }
  void Prepare() override
  {
    this->View = std::make_unique<Scene>(*this->Spec);
    this->Dress.Dress(*this->View, *this->Spec);
    auto* pass = vtkToonScreenOutlinePass::SafeDownCast(this->View->Renderer->GetPass());
    pass->SetDelegatePass(this->SceneEnd);
    this->PassEnd->Delegate = pass;
    this->View->Renderer->SetPass(this->PassEnd);
    this->Pass = pass;
    this->View->Draw();
  }
  bool Run(Sample& sample) override
  {
    std::vector<double> wall, cpu;
    for (int f = 0; f < this->Frames; ++f)
    {
      this->View->Renderer->GetActiveCamera()->Azimuth(1.0);
      this->View->Draw();
      wall.push_back(
        std::chrono::duration<double, std::milli>(this->PassEnd->End - this->SceneEnd->End)
          .count());
      cpu.push_back(this->PassEnd->EndCpuMs - this->SceneEnd->EndCpuMs);
    }
    sample.WallMs = Median(wall);
    sample.CpuMs = Median(cpu);
    return true;
  }
  void After() override
  {
    if (!this->Reported)
    {
      std::cerr << "toon-bench: the screen outline searched "
                << Fixed(100.0 * this->Pass->GetLastStageArea(), 1)
                << "% of the picture (RestrictToPropBounds)" << std::endl;
      this->Reported = true;
    }
  }

private:
  std::shared_ptr<SceneSpec> Spec;
  RenderKind Dress;
  int Frames;
  vtkToonScreenOutlinePass* Pass = nullptr; // the renderer keeps it
  bool Reported = false;
  std::unique_ptr<Scene> View;
  vtkNew<StopwatchPass> SceneEnd;
  vtkNew<StopwatchPass> PassEnd;
};

std::shared_ptr<SceneSpec> MakeSpec(vtkIdType triangles, int actors)
{
  auto spec = std::make_shared<SceneSpec>();
  vtkNew<vtkToonSurfaceFilter> surface;
  surface->SetInputData(Sphere(triangles));
  surface->Update();
  spec->Shading = surface->GetShadingSurface();
  spec->Topology = surface->GetTopologySurface();
  spec->Actors = actors;
  return spec;
}

/// The screen rows: the painter alone (the baseline), with the screen outline, and the
/// outline's own stages.
void CompareScreen(const std::string& name, vtkIdType triangles, int repetitions, int frames)
{
  std::shared_ptr<SceneSpec> spec = MakeSpec(triangles, 1);
  // The pass draws the scene into a framebuffer of its own, without multisampling; the
  // painter alone draws without it too, so that the ratio is the pass's cost and not the
  // multisampling's.
  spec->MultiSamples = 0;
  std::vector<Kind> kinds;
  for (const RenderKind& kind : RenderKinds())
  {
    if (kind.Name == "painter" || kind.Name == "painter+screen")
    {
      kinds.push_back({ kind.Name,
        [=]() { return std::unique_ptr<Trial>(new FrameTrial(spec, kind, frames)); } });
    }
    if (kind.Name == "painter+screen")
    {
      kinds.push_back({ "screen stages",
        [=]() { return std::unique_ptr<Trial>(new ScreenStagesTrial(spec, kind, frames)); } });
    }
  }
  Compare("screen", name, static_cast<double>(triangles), kinds, repetitions);
}

void CompareRendering(
  const std::string& group, const std::string& name, double x, vtkIdType triangles, int actors,
  int repetitions, int frames)
{
  std::shared_ptr<SceneSpec> spec = MakeSpec(triangles, actors);
  std::vector<Kind> kinds;
  for (const RenderKind& kind : RenderKinds())
  {
    if (!RenderKindsWanted.empty() && kind.Name != "plain" &&
      ("," + RenderKindsWanted + ",").find("," + kind.Name + ",") == std::string::npos)
    {
      continue;
    }
    if (group == "frame")
    {
      kinds.push_back({ kind.Name,
        [=]() { return std::unique_ptr<Trial>(new FrameTrial(spec, kind, frames)); } });
    }
    else
    {
      kinds.push_back(
        { kind.Name, [=]() { return std::unique_ptr<Trial>(new FirstFrameTrial(spec, kind)); } });
    }
  }
  Compare(group, name, x, kinds, repetitions);
}

//------------------------------------------------------------------------------
// Surface filter rows
//------------------------------------------------------------------------------

//------------------------------------------------------------------------------
// Per camera change: the host's share
//------------------------------------------------------------------------------

/**
 * The GPU silhouette kind with a stopwatch: the time of its render path (bounds for the
 * renderer's culler, the distance and width, the mapper's state and uniforms) without the
 * mapper's draw call, which on a GPU only queues the work and on llvmpipe runs the shaders.
 */
class TimedSilhouetteActor : public vtkToonSilhouetteActor
{
public:
  static TimedSilhouetteActor* New();
  vtkTypeMacro(TimedSilhouetteActor, vtkToonSilhouetteActor);

  int RenderOpaqueGeometry(vtkViewport* viewport) override
  {
    // The GL work queued before (the shaded actors' draws) finished first, so that a GL call
    // of this path that waits for it does not count as this path's time.
    if (auto* renderer = vtkRenderer::SafeDownCast(viewport))
    {
      renderer->GetRenderWindow()->WaitForCompletion();
    }
    const Stopwatch start;
    const int drawn = this->Superclass::RenderOpaqueGeometry(viewport);
    // The draw call's CPU time is taken as its wall time: it runs on this thread.
    const double draw = drawn ? this->GetGPUSilhouetteMapper()->GetLastDrawSeconds() : 0.0;
    start.AddTo(this->HostWallSeconds, this->HostCpuSeconds, draw);
    return drawn;
  }
  double* GetBounds() override
  {
    const Stopwatch start;
    double* bounds = this->Superclass::GetBounds();
    start.AddTo(this->HostWallSeconds, this->HostCpuSeconds, 0.0);
    return bounds;
  }

  double HostWallSeconds = 0.0;
  double HostCpuSeconds = 0.0; // this thread's

private:
  struct Stopwatch
  {
    std::chrono::steady_clock::time_point Wall = std::chrono::steady_clock::now();
    double Cpu = ThreadSeconds();

    static double ThreadSeconds()
    {
      timespec t{};
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
      return t.tv_sec + 1e-9 * t.tv_nsec;
    }
    void AddTo(double& wall, double& cpu, double minus) const
    {
      wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Wall).count() -
        minus;
      cpu += std::max(0.0, ThreadSeconds() - this->Cpu - minus);
    }
  };

protected:
  TimedSilhouetteActor() = default;
  ~TimedSilhouetteActor() override = default;
};
vtkStandardNewMacro(TimedSilhouetteActor);

/// The camera of the extraction rows, looking at the sphere from outside.
void PlaceExtractionCamera(vtkCamera* camera)
{
  camera->SetPosition(0.3, 0.2, 3.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
}

/// vtkPolyDataSilhouette (reference) or the CPU extractor, looking through camera.
vtkSmartPointer<vtkPolyDataAlgorithm> NewSilhouetteFilter(bool reference, vtkCamera* camera)
{
  if (reference)
  {
    // Silhouettes only, as the CPU extractor's per-view pass finds them.
    auto vtk = vtkSmartPointer<vtkPolyDataSilhouette>::New();
    vtk->SetEnableFeatureAngle(0);
    vtk->BorderEdgesOff();
    vtk->SetDirectionToCameraOrigin();
    vtk->SetCamera(camera);
    return vtk;
  }
  auto ours = vtkSmartPointer<vtkToonCPUSilhouetteExtractor>::New();
  ours->SetCamera(camera);
  return ours;
}

/// Per camera change (1 degree), Views times: an extraction's update, on its own.
class ExtractionTrial : public Trial
{
public:
  ExtractionTrial(std::shared_ptr<SceneSpec> spec, bool reference, int views)
    : Spec(std::move(spec))
    , Reference(reference)
    , Views(views)
  {
  }
  void Prepare() override
  {
    PlaceExtractionCamera(this->Camera);
    this->Filter = NewSilhouetteFilter(this->Reference, this->Camera);
    this->Filter->SetInputDataObject(this->Spec->Topology);
    this->Filter->Update(); // the per-surface work, not timed
  }
  bool Run(Sample& sample) override
  {
    const double cpu = CpuMsOfSelf();
    const auto start = std::chrono::steady_clock::now();
    for (int v = 0; v < this->Views; ++v)
    {
      this->Camera->Azimuth(1.0);
      this->Filter->Update();
    }
    sample.WallMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() /
      this->Views;
    sample.CpuMs = (CpuMsOfSelf() - cpu) / this->Views;
    return true;
  }

private:
  std::shared_ptr<SceneSpec> Spec;
  bool Reference;
  int Views;
  vtkNew<vtkCamera> Camera;
  vtkSmartPointer<vtkPolyDataAlgorithm> Filter;
};

/// What a first update runs on: vtkPolyDataSilhouette, or the CPU extractor on a topology
/// surface without or with vtkToonTopologySurfaceFilter's edge table.
enum class FirstUpdateKind
{
  Reference,
  Extractor,
  ExtractorOnTable
};

/**
 * The first update of a new silhouette filter (its per-surface work included) over a new
 * data set that shares the topology surface's points and polygons, the camera as in
 * ExtractionTrial. Without the edge table each filter builds its own edge adjacency; with it
 * (what toon-render and the silhouette actor get from vtkToonSurfaceFilter) the extractor
 * reads it.
 */
class FirstUpdateTrial : public Trial
{
public:
  FirstUpdateTrial(std::shared_ptr<SceneSpec> spec, FirstUpdateKind kind)
    : Spec(std::move(spec))
    , Which(kind)
  {
  }
  void Prepare() override
  {
    PlaceExtractionCamera(this->Camera);
    this->After();
  }
  bool Run(Sample&) override
  {
    vtkSmartPointer<vtkPolyDataAlgorithm> filter =
      NewSilhouetteFilter(this->Which == FirstUpdateKind::Reference, this->Camera);
    filter->SetInputData(this->Input);
    filter->Update();
    return false;
  }
  void After() override
  {
    // A new data set for every run, so that nothing one run builds on it serves the next.
    this->Input = vtkSmartPointer<vtkPolyData>::New();
    this->Input->SetPoints(this->Spec->Topology->GetPoints());
    this->Input->SetPolys(this->Spec->Topology->GetPolys());
    if (this->Which == FirstUpdateKind::ExtractorOnTable)
    {
      this->Input->SetFieldData(this->Spec->Topology->GetFieldData());
    }
  }

private:
  std::shared_ptr<SceneSpec> Spec;
  FirstUpdateKind Which;
  vtkNew<vtkCamera> Camera;
  vtkSmartPointer<vtkPolyData> Input;
};

/// Per camera change (1 degree), Views frames: the GPU kind's host time in its render path.
class GPUHostTrial : public Trial
{
public:
  GPUHostTrial(std::shared_ptr<SceneSpec> spec, int views)
    : Spec(std::move(spec))
    , Views(views)
  {
  }
  void Prepare() override
  {
    this->View = std::make_unique<Scene>(*this->Spec);
    this->View->AttachPainter();
    this->Outline->SetSilhouetteExtractorToGPU();
    this->Outline->SetShadedActor(this->View->Actors[0]);
    this->Outline->SetTopologyInputData(this->Spec->Topology);
    this->Outline->SetDistanceReference(this->View->Painter->GetDistanceReference());
    this->View->Renderer->AddActor(this->Outline);
    this->View->Draw(); // the upload and the shader build, not timed
  }
  bool Run(Sample& sample) override
  {
    this->Outline->HostWallSeconds = 0.0;
    this->Outline->HostCpuSeconds = 0.0;
    for (int v = 0; v < this->Views; ++v)
    {
      this->View->Renderer->GetActiveCamera()->Azimuth(1.0);
      this->View->Draw();
    }
    sample.WallMs = 1e3 * this->Outline->HostWallSeconds / this->Views;
    sample.CpuMs = 1e3 * this->Outline->HostCpuSeconds / this->Views;
    return true;
  }

private:
  std::shared_ptr<SceneSpec> Spec;
  int Views;
  std::unique_ptr<Scene> View;
  vtkNew<TimedSilhouetteActor> Outline;
};

void CompareViewChange(const std::string& name, double x, vtkIdType triangles, int repetitions,
  int views)
{
  std::shared_ptr<SceneSpec> spec = MakeSpec(triangles, 1);
  Compare("view", name, x,
    { { "vtkPolyDataSilhouette",
        [=]() { return std::unique_ptr<Trial>(new ExtractionTrial(spec, true, views)); } },
      { "cpu extractor",
        [=]() { return std::unique_ptr<Trial>(new ExtractionTrial(spec, false, views)); } },
      { "gpu kind, host",
        [=]() { return std::unique_ptr<Trial>(new GPUHostTrial(spec, views)); } } },
    repetitions);
  const auto first = [spec](FirstUpdateKind kind)
  { return [=]() { return std::unique_ptr<Trial>(new FirstUpdateTrial(spec, kind)); }; };
  Compare("view", name + ", first", x,
    { { "vtkPolyDataSilhouette", first(FirstUpdateKind::Reference) },
      { "cpu extractor", first(FirstUpdateKind::Extractor) },
      { "cpu, on edge table", first(FirstUpdateKind::ExtractorOnTable) } },
    repetitions);
}

/// A surface kind: what it runs on a data set; the baseline first.
struct FilterKind
{
  std::string Name;
  std::function<void(vtkDataSet*)> Run;
};

std::vector<FilterKind> FilterKinds()
{
  return {
    { "vtk",
      [](vtkDataSet* input)
      {
        vtkNew<vtkDataSetSurfaceFilter> surface;
        surface->SetInputData(input);
        vtkNew<vtkPolyDataNormals> normals;
        normals->SetInputConnection(surface->GetOutputPort());
        normals->Update();
      } },
    { "toon",
      [](vtkDataSet* input)
      {
        vtkNew<vtkToonSurfaceFilter> filter;
        filter->SetInputData(input);
        filter->Update();
      } },
  };
}

class FilterTrial : public Trial
{
public:
  FilterTrial(vtkSmartPointer<vtkDataSet> input, FilterKind kind)
    : Input(std::move(input))
    , Filter(std::move(kind))
  {
  }
  bool Run(Sample&) override
  {
    this->Filter.Run(this->Input);
    return false;
  }

private:
  vtkSmartPointer<vtkDataSet> Input;
  FilterKind Filter;
};

void CompareFilters(const std::string& name, vtkSmartPointer<vtkDataSet> input, int repetitions)
{
  std::vector<Kind> kinds;
  for (const FilterKind& kind : FilterKinds())
  {
    kinds.push_back(
      { kind.Name, [=]() { return std::unique_ptr<Trial>(new FilterTrial(input, kind)); } });
  }
  Compare("filter", name, static_cast<double>(input->GetNumberOfCells()), kinds, repetitions);
}

//------------------------------------------------------------------------------
// toon-render rows
//------------------------------------------------------------------------------

/// A toon-render kind: its options; the baseline first.
std::vector<std::pair<std::string, std::vector<std::string>>> ToolKinds()
{
  return {
    { "--plain", { "--plain" } },
    { "--outline none", { "--outline", "none" } },
    { "--outline hull", { "--outline", "hull" } },
    { "--outline silhouette", { "--outline", "silhouette" } },
    { "--outline screen", { "--outline", "screen" } },
    { "--smooth-silhouettes", { "--smooth-silhouettes" } },
  };
}

/// GNU time (Debian's `time` package), which measures each toon-render run's peak memory.
constexpr const char* TimeCommand = "/usr/bin/time";

class ToolTrial : public Trial
{
public:
  ToolTrial(std::vector<std::string> command)
    : Command(std::move(command))
  {
  }
  bool Run(Sample& sample) override
  {
    // The peak comes from GNU time's %M (the tool's own ru_maxrss as its small parent reaps
    // it): the ru_maxrss of a child forked from this process counts what this process held
    // when it forked (Linux keeps the larger of the peaks before and after exec), which in a
    // full run is gigabytes of earlier rows.
    std::vector<std::string> command = this->Command;
    const std::string peakFile = "/tmp/toon-bench-peak-" + std::to_string(getpid()) + ".txt";
    const bool timed = access(TimeCommand, X_OK) == 0;
    if (timed)
    {
      command.insert(command.begin(), { TimeCommand, "-f", "%M", "-o", peakFile });
    }
    std::vector<char*> argv;
    for (auto& arg : command)
    {
      argv.push_back(&arg[0]);
    }
    argv.push_back(nullptr);
    const auto start = std::chrono::steady_clock::now();
    const pid_t child = fork();
    if (child == 0)
    {
      execv(argv[0], argv.data());
      _exit(127);
    }
    int status = 0;
    rusage usage{};
    wait4(child, &status, 0, &usage);
    sample.WallMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    sample.CpuMs = 1e3 * (usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
      1e-3 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
    sample.PeakMiB = 0.0;
    if (timed)
    {
      std::ifstream peak(peakFile);
      double kib = 0.0;
      if (peak >> kib)
      {
        sample.PeakMiB = kib / 1024.0;
      }
      std::remove(peakFile.c_str());
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    {
      std::cerr << "toon-bench: " << this->Command[0] << " failed (status " << status << ")"
                << std::endl;
    }
    return true;
  }

private:
  std::vector<std::string> Command;
};

std::string MakeSphereFile(const std::string& folder, vtkIdType triangles)
{
  const std::string path = folder + "/sphere-" + std::to_string(triangles) + ".vtp";
  struct stat info;
  if (stat(path.c_str(), &info) == 0)
  {
    return path;
  }
  std::cerr << "toon-bench: writing " << path << std::endl;
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(Sphere(triangles));
  writer->SetFileName(path.c_str());
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToNone();
  writer->Write();
  return path;
}

/// The kind of the toon-render rows that is plain VTK alone (toon-vtk-render): the memory
/// baseline of issue 9's target.
constexpr const char* PlainVTKKind = "VTK alone";
/// The toon-render kind whose peak issue 9's memory target names.
constexpr const char* SilhouetteToolKind = "--outline silhouette";
/// The triangles of the toon-render rows that issue 9's memory target names.
constexpr double MemoryTargetTriangles = 1e6;

void CompareTool(const std::string& tool, const std::string& file, double triangles,
  const std::string& name, const std::string& folder, int repetitions)
{
  // Each kind's command line.
  std::vector<std::pair<std::string, std::vector<std::string>>> commands;
  for (const auto& kind : ToolKinds())
  {
    std::vector<std::string> command = { tool, file, "-o", folder + "/toon-bench.png" };
    command.insert(command.end(), kind.second.begin(), kind.second.end());
    commands.emplace_back(kind.first, command);
  }
  // Plain VTK drawing the same file (reader, vtkPolyDataNormals, mapper, one render), built
  // with toon-bench (its path from CMake).
  commands.push_back(
    { PlainVTKKind, { TOON_VTK_RENDER, file, folder + "/toon-bench-vtk.png" } });
  const auto kindOf = [](const std::string& kind, const std::vector<std::string>& command)
  { return Kind{ kind, [=]() { return std::unique_ptr<Trial>(new ToolTrial(command)); } }; };
  std::vector<Kind> kinds;
  for (const auto& command : commands)
  {
    kinds.push_back(kindOf(command.first, command.second));
  }
  Compare("toon-render", name, triangles, kinds, repetitions);
  if (triangles == MemoryTargetTriangles)
  {
    // The memory target's two kinds again with llvmpipe in one thread (LP_NUM_THREADS=0):
    // with its threads the peaks move in steps of about 36 MiB from run to run whatever the
    // kind (each thread's malloc arena), so the target is judged on these, which repeat to
    // 0.1 MiB. On another OpenGL the variable does nothing.
    std::vector<Kind> oneThread;
    for (const std::string kind : { PlainVTKKind, SilhouetteToolKind }) // the baseline first
    {
      const auto command = std::find_if(commands.begin(), commands.end(),
        [&](const auto& c) { return c.first == kind; });
      std::vector<std::string> line = { "/usr/bin/env", "LP_NUM_THREADS=0" };
      line.insert(line.end(), command->second.begin(), command->second.end());
      oneThread.push_back(kindOf(kind, line));
    }
    Compare("toon-render", name + ", one GL thread", triangles, oneThread, repetitions);
  }
}

//------------------------------------------------------------------------------
// Report
//------------------------------------------------------------------------------

std::string Fixed(double value, int digits)
{
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", digits, value);
  return text;
}

void PrintTable(std::ostream& os)
{
  char line[512];
  std::snprintf(line, sizeof(line), "%-12s %-22s %-22s %5s %10s %10s %10s %10s %8s %8s %8s\n",
    "group", "case", "kind", "reps", "median ms", "min ms", "max ms", "CPU ms", "ratio",
    "CPU rat.", "peak MiB");
  os << line;
  for (const Result& r : Results)
  {
    const auto wall = Field(r.Samples, &Sample::WallMs);
    const auto cpu = Field(r.Samples, &Sample::CpuMs);
    const double peak = Median(Field(r.Samples, &Sample::PeakMiB));
    std::snprintf(line, sizeof(line),
      "%-12s %-22s %-22s %5zu %10.2f %10.2f %10.2f %10.2f %8s %8s %8s\n", r.Group.c_str(),
      r.Case.c_str(), r.Kind.c_str(), r.Samples.size(), Median(wall),
      *std::min_element(wall.begin(), wall.end()), *std::max_element(wall.begin(), wall.end()),
      Median(cpu), r.Kind == r.Baseline ? "1" : Fixed(Median(r.WallRatios), 3).c_str(),
      r.Kind == r.Baseline ? "1" : Fixed(Median(r.CpuRatios), 3).c_str(),
      peak > 0 ? Fixed(peak, 0).c_str() : "");
    os << line;
  }
}

/// The ratio lines: each kind against its baseline, with the target where there is one.
void PrintRatios(std::ostream& os)
{
  os << "\nratios (median of per-repetition ratios to the row's baseline; wall, then CPU):\n";
  for (const Result& r : Results)
  {
    if (r.Kind == r.Baseline)
    {
      continue;
    }
    double target = 0.0;
    if (r.Group == "frame" && r.Kind == "painter")
    {
      target = 1.05;
    }
    else if (r.Group == "frame" && r.Kind == "painter+silhouette" &&
      r.Case.find("triangles") != std::string::npos && r.X == 1e6)
    {
      // The frame with a silhouette at 1M triangles (issue 9).
      target = 1.15;
    }
    else if (r.Group == "frame" && r.Kind == "painter+silhouette" &&
      r.Case.find("actors") != std::string::npos && (r.X == 100 || r.X == 1000) &&
      TrianglesPerActor == ManyActorTargetTriangles)
    {
      // 100 and 1,000 small actors of 2,000 triangles each (issue 9; --actor-triangles=2000).
      target = 1.3;
    }
    else if (r.Group == "view" && r.Kind == "gpu kind, host")
    {
      target = 0.01;
    }
    else if (r.Group == "first" && r.Kind == "painter+silhouette" && r.X >= 1e6)
    {
      // The first frame with a silhouette at 1M and 2M triangles (issue 9).
      target = 1.5;
    }
    else if (r.Group == "view" && r.Kind == "cpu extractor")
    {
      // Per camera change >= 10x faster than vtkPolyDataSilhouette; first update >= 5x.
      target = r.Case.find(", first") != std::string::npos ? 0.2 : 0.1;
    }
    else if (r.Group == "view" && r.Kind == "cpu, on edge table")
    {
      target = 0.2;
    }
    else if (r.Group == "filter" && r.Kind == "toon")
    {
      target = 1.2;
    }
    else if (r.Group == "toon-render" && r.Kind == "--outline none")
    {
      target = 1.3;
    }
    else if (r.Group == "screen" && r.Kind == "painter+screen" && r.X >= 2e6)
    {
      target = 1.1;
    }
    if (r.Group == "screen" && r.Kind == "screen stages")
    {
      // Not a ratio: the stages' own time, and how it changes with the triangle count. The
      // target is judged on the CPU time, the pass's work (llvmpipe's threads included); the
      // wall time's change is printed beside it. On a software GL the wall time after a large
      // scene also holds the scheduler's placement of llvmpipe's threads: measured with
      // per-stage glFinish, getrusage and the threads' run-queue waits (README, Benchmarks),
      // the stages after an 8M scene did the same CPU work as after a 100k one, while for
      // milliseconds both rasterizer threads waited on one core and the other stood idle.
      const double own = Median(Field(r.Samples, &Sample::WallMs));
      const double ownCpu = Median(Field(r.Samples, &Sample::CpuMs));
      os << "  screen " << r.Case << ": the outline's own stages " << Fixed(own, 2)
         << " ms a frame (CPU " << Fixed(ownCpu, 2) << " ms)";
      const auto first = std::find_if(Results.begin(), Results.end(),
        [](const Result& o) { return o.Group == "screen" && o.Kind == "screen stages"; });
      if (&*first != &r)
      {
        const auto percent = [](double value, double base)
        {
          const double change = base > 0.0 ? value / base - 1.0 : 0.0;
          return std::make_pair(change, (change >= 0 ? "+" : "") + Fixed(100.0 * change, 1) + "%");
        };
        const auto cpu = percent(ownCpu, Median(Field(first->Samples, &Sample::CpuMs)));
        const auto wall = percent(own, Median(Field(first->Samples, &Sample::WallMs)));
        os << ", CPU " << cpu.second << " against " << first->Case
           << "  target change < 20%: " << (std::abs(cpu.first) < 0.2 ? "met" : "MISSED")
           << " (wall " << wall.second << ")";
      }
      os << "\n";
      continue;
    }
    const double wall = Median(r.WallRatios);
    const double cpu = Median(r.CpuRatios);
    os << "  " << r.Group << " " << r.Case << ": " << r.Kind << " / " << r.Baseline << " = "
       << Fixed(wall, 3) << " (CPU " << Fixed(cpu, 3) << ")";
    if (target > 0)
    {
      os << "  target <= " << Fixed(target, 2) << ": "
         << (std::min(wall, cpu) <= target ? "met" : "MISSED");
    }
    if (r.Group == "toon-render")
    {
      // Peak memory against the baseline's (--plain: toon-render's own pipeline, VTK's
      // shading) and against plain VTK alone's (toon-vtk-render: reader, vtkPolyDataNormals,
      // mapper, one render), which issue 9's memory target names.
      // The median peak of this row's kind `kind` (0 if it has none).
      const auto peakOf = [&](const std::string& kind)
      {
        const auto found = std::find_if(Results.begin(), Results.end(), [&](const Result& b)
          { return b.Group == r.Group && b.Case == r.Case && b.Kind == kind; });
        return found == Results.end() ? 0.0 : Median(Field(found->Samples, &Sample::PeakMiB));
      };
      const double peak = Median(Field(r.Samples, &Sample::PeakMiB));
      const double base = peakOf(r.Baseline);
      const double vtkPeak = peakOf(PlainVTKKind);
      os << "; peak " << Fixed(peak, 0) << " MiB / " << Fixed(base, 0)
         << " MiB = " << Fixed(base > 0.0 ? peak / base : 0.0, 3);
      if (r.Kind != PlainVTKKind)
      {
        os << ", / VTK alone's " << Fixed(vtkPeak, 0)
           << " MiB = " << Fixed(vtkPeak > 0.0 ? peak / vtkPeak : 0.0, 3);
      }
      if (r.Kind == SilhouetteToolKind && r.X == MemoryTargetTriangles &&
        r.Case.find("one GL thread") != std::string::npos)
      {
        os << "  target <= 1.00 (of VTK alone): " << (peak <= vtkPeak ? "met" : "MISSED");
      }
    }
    os << "\n";
  }
}

void WriteCsv(const std::string& path)
{
  std::ofstream csv(path);
  csv << "group,case,x,kind,baseline,reps,wall_median_ms,wall_min_ms,wall_max_ms,cpu_median_ms,"
         "cpu_min_ms,cpu_max_ms,ratio_wall,ratio_cpu,peak_mib\n";
  for (const Result& r : Results)
  {
    const auto wall = Field(r.Samples, &Sample::WallMs);
    const auto cpu = Field(r.Samples, &Sample::CpuMs);
    csv << r.Group << "," << r.Case << "," << r.X << "," << r.Kind << "," << r.Baseline << ","
        << r.Samples.size() << "," << Median(wall) << ","
        << *std::min_element(wall.begin(), wall.end()) << ","
        << *std::max_element(wall.begin(), wall.end()) << "," << Median(cpu) << ","
        << *std::min_element(cpu.begin(), cpu.end()) << ","
        << *std::max_element(cpu.begin(), cpu.end()) << "," << Median(r.WallRatios) << ","
        << Median(r.CpuRatios) << "," << Median(Field(r.Samples, &Sample::PeakMiB)) << "\n";
  }
}

std::string GLRenderer()
{
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(16, 16);
  window->Render();
  std::string info = window->ReportCapabilities();
  const auto at = info.find("OpenGL renderer string: ");
  if (at == std::string::npos)
  {
    return "unknown";
  }
  const auto end = info.find('\n', at);
  std::string name = info.substr(at + 24, end - at - 24);
  name.erase(0, name.find_first_not_of(' '));
  return name;
}

bool Wanted(const std::string& only, const std::string& group)
{
  return only.empty() || ("," + only + ",").find("," + group + ",") != std::string::npos;
}

std::string Value(const char* arg, const char* option)
{
  const size_t n = std::strlen(option);
  return std::strncmp(arg, option, n) == 0 ? std::string(arg + n) : std::string();
}
}

int main(int argc, char* argv[])
{
  bool quick = false;
  int repetitions = 5;
  vtkIdType maxTriangles = 0;
  std::string csv, only, rows, data = ".", tool;
  for (int i = 1; i < argc; ++i)
  {
    const char* a = argv[i];
    if (std::strcmp(a, "--quick") == 0)
    {
      quick = true;
    }
    else if (!Value(a, "--repetitions=").empty())
    {
      repetitions = std::max(1, std::atoi(a + 14));
    }
    else if (!Value(a, "--csv=").empty())
    {
      csv = Value(a, "--csv=");
    }
    else if (!Value(a, "--only=").empty())
    {
      only = Value(a, "--only=");
    }
    else if (!Value(a, "--data=").empty())
    {
      data = Value(a, "--data=");
    }
    else if (!Value(a, "--max-triangles=").empty())
    {
      maxTriangles = std::atoll(a + 16);
    }
    else if (!Value(a, "--actor-triangles=").empty())
    {
      TrianglesPerActor = std::max<vtkIdType>(100, std::atoll(a + 18));
    }
    else if (!Value(a, "--rows=").empty())
    {
      rows = Value(a, "--rows=");
    }
    else if (!Value(a, "--kinds=").empty())
    {
      RenderKindsWanted = Value(a, "--kinds=");
    }
    else if (!Value(a, "--toon-render=").empty())
    {
      tool = Value(a, "--toon-render=");
    }
    else
    {
      std::cerr << "toon-bench: unknown argument " << a << " (see the top of ToonBenchmark.cxx)"
                << std::endl;
      return EXIT_FAILURE;
    }
  }

  const bool canRender = vtkToonRenderEnvironment::CanRender();
  std::ostringstream machine;
  machine << "machine: " << std::thread::hardware_concurrency() << " hardware threads; VTK "
          << vtkVersion::GetVTKVersion() << "; vtkSMPTools " << vtkSMPTools::GetBackend()
          << " with " << vtkSMPTools::GetEstimatedNumberOfThreads() << " threads; OpenGL "
          << (canRender ? GLRenderer() : "none (" +
                  std::string(vtkToonRenderEnvironment::GetCannotRenderReason()) + ")")
          << "; " << (quick ? "--quick" : "full") << " run, " << repetitions
          << " repetitions after a warm-up\n";
  std::cerr << machine.str();

  const std::vector<vtkIdType> triangles =
    quick ? std::vector<vtkIdType>{ 10000, 100000 }
          : std::vector<vtkIdType>{ 10000, 100000, 1000000, 2000000 };
  const std::vector<int> actors = quick ? std::vector<int>{ 1, 10, 100 }
                                        : std::vector<int>{ 1, 10, 100, 1000 };

  for (const std::string group : { "frame", "first" })
  {
    if (!Wanted(only, group))
    {
      continue;
    }
    if (!canRender)
    {
      std::cerr << "toon-bench: no " << group << " rows: cannot render ("
                << vtkToonRenderEnvironment::GetCannotRenderReason()
                << "); run through build/toon-run" << std::endl;
      continue;
    }
    for (const vtkIdType t : Wanted(rows, "triangles") ? triangles : std::vector<vtkIdType>{})
    {
      const int frames = quick ? 3 : (t >= 1000000 ? 5 : 20);
      CompareRendering(group, std::to_string(t / 1000) + "k triangles", static_cast<double>(t), t,
        1, repetitions, frames);
    }
    for (const int n : Wanted(rows, "actors") ? actors : std::vector<int>{})
    {
      CompareRendering(group, std::to_string(n) + (n == 1 ? " actor" : " actors"), n,
        TrianglesPerActor, n, repetitions, quick ? 3 : 10);
    }
  }

  if (Wanted(only, "view") && canRender)
  {
    for (const vtkIdType t : quick ? std::vector<vtkIdType>{ 100000 }
                                   : std::vector<vtkIdType>{ 1000000, 2000000 })
    {
      CompareViewChange(std::to_string(t / 1000) + "k triangles", static_cast<double>(t), t,
        repetitions, quick ? 5 : 10);
    }
  }

  if (Wanted(only, "screen") && (!quick || !only.empty()))
  {
    if (!canRender)
    {
      std::cerr << "toon-bench: no screen rows: cannot render ("
                << vtkToonRenderEnvironment::GetCannotRenderReason()
                << "); run through build/toon-run" << std::endl;
    }
    else
    {
      for (const vtkIdType t : { 100000, 2000000, 8000000 })
      {
        if (maxTriangles > 0 && t > maxTriangles)
        {
          continue;
        }
        CompareScreen(std::to_string(t / 1000) + "k triangles", t, repetitions,
          quick ? 3 : (t >= 1000000 ? 5 : 20));
      }
    }
  }

  if (Wanted(only, "filter"))
  {
    const std::vector<vtkIdType> spheres =
      quick ? std::vector<vtkIdType>{ 200000 } : std::vector<vtkIdType>{ 2000000, 8000000 };
    for (const vtkIdType t : spheres)
    {
      if (maxTriangles > 0 && t > maxTriangles)
      {
        continue;
      }
      CompareFilters("poly data " + std::to_string(t / 1000) + "k tri", Sphere(t), repetitions);
    }
    toonfem::Block block;
    block.Nx = block.Ny = block.Nz = quick ? 25 : 55; // 6 tetrahedra per cube: 94k or 1M
    CompareFilters("tetrahedra " +
        std::to_string(6 * block.Nx * block.Ny * block.Nz / 1000) + "k",
      toonfem::MakeBlock(toonfem::Cells::Tetrahedra, block), repetitions);
    const int side = quick ? 64 : 200;
    vtkNew<vtkImageData> image;
    image->SetDimensions(side, side, side);
    CompareFilters("image " + std::to_string(side) + "^3", image.Get(), repetitions);
  }

  if (Wanted(only, "toon-render"))
  {
    if (tool.empty() || !canRender)
    {
      std::cerr << "toon-bench: no toon-render rows (give --toon-render=PATH, and a display)"
                << std::endl;
    }
    else
    {
      // 1M: the silhouette's memory against plain VTK's (issue 9); 8M: the large file.
      for (const vtkIdType t : quick ? std::vector<vtkIdType>{ 200000 }
                                     : std::vector<vtkIdType>{ 1000000, 8000000 })
      {
        if (maxTriangles > 0 && t > maxTriangles)
        {
          continue;
        }
        const std::string file = MakeSphereFile(data, t);
        CompareTool(tool, file, static_cast<double>(t), std::to_string(t / 1000) + "k tri .vtp",
          data, quick ? std::min(repetitions, 5) : repetitions);
      }
    }
  }

  std::cout << machine.str() << "\n";
  PrintTable(std::cout);
  PrintRatios(std::cout);
  if (!csv.empty())
  {
    std::ofstream(csv + ".machine") << machine.str();
    WriteCsv(csv);
  }
  return EXIT_SUCCESS;
}
