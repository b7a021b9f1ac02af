// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Helpers shared by ToonVTK's rendering tests (header only, not installed).
 *
 * - SkipWithoutDisplay(): a test that needs OpenGL and cannot get it reports
 *   itself skipped (VTK_SKIP_RETURN_CODE, 125) with the reason, never passed.
 * - Capture(): the render window's pixels as RGB bytes.
 * - Levels(): the distinct colours (or grey levels) inside a region, counting
 *   only colours that cover enough pixels to be a band rather than an edge.
 * - CompareWithBaseline(): the explicit vtkTesting image comparison.
 */
#ifndef vtkToonTestUtilities_h
#define vtkToonTestUtilities_h

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTesting.h"
#include "vtkToonRenderEnvironment.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace toontest
{
constexpr int SkipReturnCode = 125; // VTK_SKIP_RETURN_CODE in vtkTesting.h

/// The environment variable that lets rendering tests skip where nothing can render.
constexpr const char* AllowSkipVariable = "TOONVTK_ALLOW_SKIP";

/**
 * False when this process can render. When it cannot: with TOONVTK_ALLOW_SKIP=1 set, prints
 * "Skipped: <why>" and returns true (the test then returns SkipReturnCode); without it, the
 * test fails here, saying how to get a display, so that a suite which tested nothing never
 * looks green. ctest runs every rendering test through build/toon-run, which starts Xvfb
 * where VTK needs X and no display is open.
 */
inline bool SkipWithoutDisplay()
{
  const std::string reason = vtkToonRenderEnvironment::GetCannotRenderReason();
  if (reason.empty())
  {
    return false;
  }
  const char* allow = std::getenv(AllowSkipVariable);
  if (allow && std::string(allow) == "1")
  {
    std::cout << "Skipped: " << reason << std::endl;
    return true;
  }
  std::cout << "FAILED: this rendering test cannot render: " << reason
            << "\nRun it through build/toon-run (ctest does), install Xvfb "
               "(scripts/setup.sh installs it), or set "
            << AllowSkipVariable << "=1 to skip the rendering tests." << std::endl;
  std::exit(EXIT_FAILURE);
}

using RGB = std::array<unsigned char, 3>;

/// The pixels of a rendered window, bottom row first, as VTK stores images.
struct Image
{
  int Width = 0;
  int Height = 0;
  std::vector<RGB> Pixels;

  const RGB& At(int x, int y) const { return this->Pixels[y * this->Width + x]; }
};

inline Image Capture(vtkRenderWindow* window)
{
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  vtkImageData* data = grab->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  Image image;
  image.Width = dims[0];
  image.Height = dims[1];
  image.Pixels.resize(static_cast<size_t>(dims[0]) * dims[1]);
  auto* scalars = vtkUnsignedCharArray::SafeDownCast(data->GetPointData()->GetScalars());
  const int comps = scalars->GetNumberOfComponents();
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(image.Pixels.size()); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      image.Pixels[i][c] = scalars->GetValue(i * comps + c);
    }
  }
  return image;
}

/// A pixel rectangle [x0, x1) x [y0, y1).
struct Region
{
  int X0, Y0, X1, Y1;
};

/**
 * Distinct colours among the pixels of `region` that `keep` accepts. Colours
 * within `tolerance` per channel of a more frequent one count as that colour
 * (float rounding in the shader varies the last bit), and only colours that
 * cover at least `minPixels` pixels count: band interiors do, the few pixels
 * along band edges and silhouettes do not. Maps each colour to its pixel count.
 */
inline std::map<RGB, int> Levels(const Image& image,
  const Region& region,
  const std::function<bool(const RGB&)>& keep,
  int minPixels = 12,
  int tolerance = 2)
{
  std::map<RGB, int> counts;
  for (int y = std::max(0, region.Y0); y < std::min(image.Height, region.Y1); ++y)
  {
    for (int x = std::max(0, region.X0); x < std::min(image.Width, region.X1); ++x)
    {
      const RGB& p = image.At(x, y);
      if (keep(p))
      {
        ++counts[p];
      }
    }
  }
  std::vector<std::pair<RGB, int>> byCount(counts.begin(), counts.end());
  std::sort(byCount.begin(),
    byCount.end(),
    [](const std::pair<RGB, int>& a, const std::pair<RGB, int>& b) { return a.second > b.second; });
  std::map<RGB, int> clusters;
  for (const auto& colour : byCount)
  {
    bool merged = false;
    for (auto& cluster : clusters)
    {
      bool close = true;
      for (int c = 0; c < 3; ++c)
      {
        close &= std::abs(int(cluster.first[c]) - int(colour.first[c])) <= tolerance;
      }
      if (close)
      {
        cluster.second += colour.second;
        merged = true;
        break;
      }
    }
    if (!merged)
    {
      clusters[colour.first] = colour.second;
    }
  }
  for (auto it = clusters.begin(); it != clusters.end();)
  {
    it = it->second < minPixels ? clusters.erase(it) : std::next(it);
  }
  return clusters;
}

/**
 * A copy of `image` in which every pixel within `reach` pixels (in x and y) of one that
 * `near` accepts is `fill`. The outline's lines cover partial pixels at their edges, blending
 * the ink with what lies under it; leaving out the pixels next to ink and background keeps
 * those blends out of a count of band levels.
 */
inline Image WithoutPixelsNear(const Image& image,
  const std::function<bool(const RGB&)>& near,
  const RGB& fill,
  int reach = 2)
{
  Image result = image;
  for (int y = 0; y < image.Height; ++y)
  {
    for (int x = 0; x < image.Width; ++x)
    {
      if (!near(image.At(x, y)))
      {
        continue;
      }
      for (int ny = std::max(0, y - reach); ny <= std::min(image.Height - 1, y + reach); ++ny)
      {
        for (int nx = std::max(0, x - reach); nx <= std::min(image.Width - 1, x + reach); ++nx)
        {
          result.Pixels[ny * image.Width + nx] = fill;
        }
      }
    }
  }
  return result;
}

/// Accepts every pixel that is not the background colour.
inline std::function<bool(const RGB&)> NotBackground(const RGB& background)
{
  return [background](const RGB& p) { return p != background; };
}

/// Number of pixels of `region` that `keep` accepts.
inline int CountPixels(const Image& image,
  const Region& region,
  const std::function<bool(const RGB&)>& keep)
{
  int n = 0;
  for (int y = std::max(0, region.Y0); y < std::min(image.Height, region.Y1); ++y)
  {
    for (int x = std::max(0, region.X0); x < std::min(image.Width, region.X1); ++x)
    {
      n += keep(image.At(x, y)) ? 1 : 0;
    }
  }
  return n;
}

/**
 * Compares the window with the baseline named by -V, writing the test image
 * and a difference image into -T. Returns true when the images match.
 */
inline bool CompareWithBaseline(int argc,
  char* argv[],
  vtkRenderWindow* window,
  double threshold = 0.05)
{
  vtkNew<vtkTesting> testing;
  for (int i = 0; i < argc; ++i)
  {
    testing->AddArgument(argv[i]);
  }
  if (!testing->IsValidImageSpecified())
  {
    std::cerr << "No baseline image given (-V)." << std::endl;
    return false;
  }
  // vtkTesting writes the picture as the baseline, and passes, when the file is missing.
  if (!vtksys::SystemTools::FileExists(testing->GetValidImageFileName(), true))
  {
    std::cerr << "No baseline image " << testing->GetValidImageFileName() << std::endl;
    return false;
  }
  testing->SetRenderWindow(window);
  return testing->RegressionTest(threshold) == vtkTesting::PASSED;
}

/**
 * The screen rectangle covering a prop's world bounds in a renderer, grown by
 * `margin` pixels.
 */
inline Region ScreenRegion(vtkRenderer* renderer, const double bounds[6], int margin = 2)
{
  double lo[2] = { 1e30, 1e30 };
  double hi[2] = { -1e30, -1e30 };
  for (int corner = 0; corner < 8; ++corner)
  {
    renderer->SetWorldPoint(
      bounds[corner & 1 ? 1 : 0], bounds[corner & 2 ? 3 : 2], bounds[corner & 4 ? 5 : 4], 1.0);
    renderer->WorldToDisplay();
    const double* d = renderer->GetDisplayPoint();
    for (int i = 0; i < 2; ++i)
    {
      lo[i] = std::min(lo[i], d[i]);
      hi[i] = std::max(hi[i], d[i]);
    }
  }
  return Region{ static_cast<int>(lo[0]) - margin,
    static_cast<int>(lo[1]) - margin,
    static_cast<int>(hi[0]) + margin + 1,
    static_cast<int>(hi[1]) + margin + 1 };
}

/**
 * A finely tessellated sphere actor with a matte colour (no ambient, no
 * specular), so that its pixels show the diffuse bands alone.
 */
inline vtkSmartPointer<vtkActor> MakeSphereActor(double x,
  double y,
  double z,
  double radius = 1.0,
  int resolution = 96)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(x, y, z);
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.95, 0.55, 0.2);
  actor->GetProperty()->SetAmbient(0.0);
  actor->GetProperty()->SetDiffuse(1.0);
  actor->GetProperty()->SetSpecular(0.0);
  return actor;
}

/// An offscreen window without multisampling, so band edges stay exact.
inline vtkSmartPointer<vtkRenderWindow> MakeWindow(int width, int height)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
  return window;
}

/// Camera at `eye` looking down -z with a 30 degree view angle.
inline void LookDownZ(vtkRenderer* renderer, double x, double y, double z)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(x, y, z);
  camera->SetFocalPoint(x, y, z - 1.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetViewAngle(30.0);
  renderer->ResetCameraClippingRange();
}

/**
 * Replaces the headlight with one white light (default: from the upper left) fixed to
 * the camera. Under a headlight a sphere's rim is never darker than r / d (its
 * silhouette normals still face the camera a little), so the darkest bands can
 * hide; a side light shows every band along the terminator.
 */
inline void UseSideLight(vtkRenderer* renderer, double x = -1.0, double y = 1.0, double z = 0.8)
{
  vtkNew<vtkLight> light;
  light->SetLightTypeToCameraLight();
  light->SetPosition(x, y, z);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  renderer->RemoveAllLights();
  renderer->AddLight(light);
  renderer->AutomaticLightCreationOff();
}

/// Prints a check's outcome in words and returns it.
inline bool Check(bool ok, const std::string& what)
{
  std::cout << (ok ? "  ok: " : "  FAILED: ") << what << std::endl;
  return ok;
}
}

#endif
