/**
 * Helpers for the outline tests (header only, not installed), on top of
 * vtkToonTestUtilities.h:
 *
 * - Mask / MaskOf(): which pixels of a captured image a predicate accepts.
 * - Boundary(): the pixels of a mask with a 4-neighbour outside it.
 * - Coverage(): the fraction of boundary pixels that have an outline pixel within a few
 *   pixels (the "outline covers the object's contour" check).
 * - CountGaps(): boundary pixels with a background-coloured pixel next to them on the
 *   outside (the "no gap between hull and object" check).
 * - RunLength(): consecutive accepted pixels from a start pixel in one direction (the
 *   line-width measurement).
 * - ObjectMask(): renders the shaded actors flat white on black with the outlines hidden
 *   and returns their mask, restoring everything afterwards.
 */
#ifndef vtkToonOutlineTestUtilities_h
#define vtkToonOutlineTestUtilities_h

#include "vtkActor.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include "vtkToonTestUtilities.h"

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <utility>
#include <vector>

namespace toonoutline
{
using toontest::Image;
using toontest::RGB;

/// Accepts pixels within `tolerance` of `colour` in every channel.
inline std::function<bool(const RGB&)> IsColour(const RGB& colour, int tolerance = 8)
{
  return [colour, tolerance](const RGB& p)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (std::abs(int(p[c]) - int(colour[c])) > tolerance)
      {
        return false;
      }
    }
    return true;
  };
}

/// A boolean image, bottom row first like Image.
struct Mask
{
  int Width = 0;
  int Height = 0;
  std::vector<char> Bits;

  bool At(int x, int y) const
  {
    return x >= 0 && y >= 0 && x < this->Width && y < this->Height &&
      this->Bits[y * this->Width + x] != 0;
  }
  int Count() const
  {
    return static_cast<int>(std::count(this->Bits.begin(), this->Bits.end(), 1));
  }
};

inline Mask MaskOf(const Image& image, const std::function<bool(const RGB&)>& keep)
{
  Mask mask;
  mask.Width = image.Width;
  mask.Height = image.Height;
  mask.Bits.resize(image.Pixels.size());
  for (size_t i = 0; i < image.Pixels.size(); ++i)
  {
    mask.Bits[i] = keep(image.Pixels[i]) ? 1 : 0;
  }
  return mask;
}

/// Pixels of the mask with a 4-neighbour outside it (or outside the image).
inline std::vector<std::pair<int, int>> Boundary(const Mask& mask)
{
  std::vector<std::pair<int, int>> boundary;
  for (int y = 0; y < mask.Height; ++y)
  {
    for (int x = 0; x < mask.Width; ++x)
    {
      if (mask.At(x, y) &&
        (!mask.At(x - 1, y) || !mask.At(x + 1, y) || !mask.At(x, y - 1) || !mask.At(x, y + 1)))
      {
        boundary.emplace_back(x, y);
      }
    }
  }
  return boundary;
}

/// Fraction of boundary pixels with an outline pixel at most `radius` pixels away.
inline double Coverage(const std::vector<std::pair<int, int>>& boundary,
  const Mask& outline,
  int radius)
{
  if (boundary.empty())
  {
    return 0.0;
  }
  int covered = 0;
  for (const auto& p : boundary)
  {
    bool found = false;
    for (int dy = -radius; dy <= radius && !found; ++dy)
    {
      for (int dx = -radius; dx <= radius && !found; ++dx)
      {
        found = outline.At(p.first + dx, p.second + dy);
      }
    }
    covered += found ? 1 : 0;
  }
  return static_cast<double>(covered) / boundary.size();
}

/**
 * Boundary pixels of `object` that have a pixel outside the object among their 8
 * neighbours which, in `image`, is background: a gap between object and outline.
 * Neighbours outside the image do not count.
 */
inline int CountGaps(const std::vector<std::pair<int, int>>& boundary,
  const Mask& object,
  const Image& image,
  const std::function<bool(const RGB&)>& isBackground)
{
  int gaps = 0;
  for (const auto& p : boundary)
  {
    bool gap = false;
    for (int dy = -1; dy <= 1; ++dy)
    {
      for (int dx = -1; dx <= 1; ++dx)
      {
        const int x = p.first + dx;
        const int y = p.second + dy;
        if (x < 0 || y < 0 || x >= image.Width || y >= image.Height || object.At(x, y))
        {
          continue;
        }
        gap = gap || isBackground(image.At(x, y));
      }
    }
    gaps += gap ? 1 : 0;
  }
  return gaps;
}

/// Number of consecutive pixels from (x, y) in steps of (dx, dy) that `keep` accepts.
inline int RunLength(const Image& image,
  int x,
  int y,
  int dx,
  int dy,
  const std::function<bool(const RGB&)>& keep)
{
  int n = 0;
  while (x >= 0 && y >= 0 && x < image.Width && y < image.Height && keep(image.At(x, y)))
  {
    ++n;
    x += dx;
    y += dy;
  }
  return n;
}

/// First pixel from (x, y) in steps of (dx, dy) that `keep` accepts; false if none.
inline bool FindFirst(const Image& image,
  int& x,
  int& y,
  int dx,
  int dy,
  const std::function<bool(const RGB&)>& keep)
{
  while (x >= 0 && y >= 0 && x < image.Width && y < image.Height)
  {
    if (keep(image.At(x, y)))
    {
      return true;
    }
    x += dx;
    y += dy;
  }
  return false;
}

/**
 * The mask of the shaded actors alone: rendered unlit white on black with every other
 * visible prop of the renderer hidden. Restores properties, visibility and background.
 */
inline Mask ObjectMask(vtkRenderWindow* window,
  vtkRenderer* renderer,
  const std::vector<vtkActor*>& shaded)
{
  struct Saved
  {
    vtkSmartPointer<vtkProperty> Property;
  };
  std::vector<Saved> saved;
  for (vtkActor* actor : shaded)
  {
    Saved s;
    s.Property = vtkSmartPointer<vtkProperty>::New();
    s.Property->DeepCopy(actor->GetProperty());
    saved.push_back(s);
    vtkProperty* p = actor->GetProperty();
    p->LightingOff();
    p->SetAmbient(1.0);
    p->SetDiffuse(0.0);
    p->SetSpecular(0.0);
    p->SetColor(1.0, 1.0, 1.0);
  }
  std::vector<vtkProp*> hidden;
  vtkPropCollection* props = renderer->GetViewProps();
  props->InitTraversal();
  while (vtkProp* prop = props->GetNextProp())
  {
    const bool isShaded =
      std::find(shaded.begin(), shaded.end(), vtkActor::SafeDownCast(prop)) != shaded.end();
    if (!isShaded && prop->GetVisibility())
    {
      prop->VisibilityOff();
      hidden.push_back(prop);
    }
  }
  double background[3];
  renderer->GetBackground(background);
  renderer->SetBackground(0.0, 0.0, 0.0);

  const Image image = toontest::Capture(window);

  renderer->SetBackground(background);
  for (vtkProp* prop : hidden)
  {
    prop->VisibilityOn();
  }
  for (size_t i = 0; i < shaded.size(); ++i)
  {
    shaded[i]->GetProperty()->DeepCopy(saved[i].Property);
  }
  return MaskOf(image, [](const RGB& p) { return p[0] > 127 || p[1] > 127 || p[2] > 127; });
}

/// The mask of pixels that differ between two masks, counted.
inline int CountDifferent(const Mask& a, const Mask& b)
{
  int n = 0;
  for (size_t i = 0; i < a.Bits.size() && i < b.Bits.size(); ++i)
  {
    n += a.Bits[i] != b.Bits[i] ? 1 : 0;
  }
  return n;
}
}

#endif
