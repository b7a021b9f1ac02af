/**
 * toonrender::Outline: the outline drawn next to one actor (--outline silhouette or hull),
 * with its line width from the scene's width mapping, and the width it used in the last
 * render. Make() returns nullptr for --outline none.
 */
#ifndef ToonRenderOutline_h
#define ToonRenderOutline_h

#include <memory>
#include <string>

class vtkActor;
class vtkRenderer;
class vtkToonDistanceMapping;
class vtkToonSurfaceFilter;

namespace toonrender
{
class Outline
{
public:
  /**
   * Adds an outline of the given kind ("silhouette", "hull" or "none") for the actor to the
   * renderer, made from the surface filter's topology surface, following the actor's
   * position. Returns nullptr for "none".
   */
  static std::unique_ptr<Outline> Make(const std::string& kind,
    vtkRenderer* renderer,
    vtkActor* actor,
    vtkToonSurfaceFilter* surface,
    vtkToonDistanceMapping* width);

  ~Outline();
  Outline(const Outline&) = delete;
  Outline& operator=(const Outline&) = delete;

  /// The line width in pixels of the last render, -1 before the first.
  double GetLastWidth() const;

private:
  Outline();
  struct Internals;
  std::unique_ptr<Internals> Internal;
};
}

#endif
