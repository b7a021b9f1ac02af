#include "ToonRenderOutline.h"

namespace toonrender
{
struct Outline::Internals
{
};

Outline::Outline()
  : Internal(new Internals)
{
}

Outline::~Outline() = default;

std::unique_ptr<Outline> Outline::Make(const std::string&,
  vtkRenderer*,
  vtkActor*,
  vtkToonSurfaceFilter*,
  vtkToonDistanceMapping*)
{
  return nullptr; // the outline classes are not in Rendering/ yet
}

double Outline::GetLastWidth() const
{
  return -1.0;
}
}
