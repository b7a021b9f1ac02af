// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * toonrender::Layout: where the actors and the camera go.
 *
 * The camera: with --position and --focal-point, there; otherwise at +z looking at the
 * origin with +y up. Either way --view-up, then --azimuth and --elevation turn it.
 *
 * Several inputs are scaled, each about its centre, to the size of the largest (unless
 * --keep-sizes), and laid out along the view direction: the first stays where its data is,
 * each later one is moved (by its actor's position, the data is not touched) so that the
 * centre of its bounds lies DepthStep scene sizes further from the eye than the one before,
 * at the same height on the picture, and to its right: SideStep 1 puts them side by side,
 * just touching (by their extents across the view, seen at their nearest depth). With an
 * explicit camera, the eye is the camera. Otherwise the row is laid out for the nearest eye
 * from which it fits the view, centred.
 *
 * Without an explicit camera, the camera then moves (keeping its direction) to the nearest
 * place from which every point of every actor is in view with a margin (Frame()); a sample
 * of at most 20000 points per actor is looked at. Last, --zoom narrows the view angle.
 */
#ifndef ToonRenderLayout_h
#define ToonRenderLayout_h

#include <vector>

class vtkActor;
class vtkPolyData;
class vtkRenderer;

namespace toonrender
{
struct Options;

class Layout
{
public:
  /// sceneSize: the largest input's bounding-box diagonal, the unit of the steps.
  Layout(const Options& options, vtkRenderer* renderer, double sceneSize);

  /// An actor to place, near to far, and the surface its mapper draws.
  void Add(vtkActor* actor, vtkPolyData* surface);

  /**
   * Sets up the camera and places (and scales) the actors. Throws toonrender::Error (exit
   * code Usage) when --position and --focal-point are the same point or --view-up is zero
   * or along the view direction.
   */
  void Apply();

private:
  struct Piece
  {
    vtkActor* Actor;
    vtkPolyData* Surface;
    double HalfExtent[3]; // half the extent across the view, up it and along it
  };

  void LayOut();
  void MeasureExtents(const double right[3], const double up[3], const double forward[3]);
  std::vector<double> Angles(double firstDepth, double& left, double& right) const;
  void Frame();

  const Options& Opts;
  vtkRenderer* Renderer;
  double SceneSize;
  std::vector<Piece> Pieces;
};
}

#endif
