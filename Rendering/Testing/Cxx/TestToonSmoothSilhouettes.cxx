// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkToonCPUSilhouetteExtractor's smooth silhouettes: on a finely tessellated sphere the
// segments' points lie on the true silhouette circle (perspective, parallel, moved prop) and
// form one closed chain (every point used by exactly two segments); borders and creases stay
// what the mesh-edge kind gives; the per-surface arrays are made once, not per view. And
// vtkToonStrokeFilter groups segments into strokes and drops those shorter on screen than its
// minimum length.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkToonCPUSilhouetteExtractor.h"
#include "vtkToonEdgeExtractor.h"
#include "vtkToonStrokeFilter.h"
#include "vtkToonSurfaceFilter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <string>

namespace
{
bool Check(bool condition, const std::string& what)
{
  std::cout << (condition ? "  ok: " : "  FAILED: ") << what << "\n";
  return condition;
}

// The silhouette lines of an extractor's output, by kind count, and how often each of their
// points is used.
struct Silhouette
{
  int Segments = 0;
  int Others = 0;
  std::map<vtkIdType, int> Uses;
};

Silhouette SilhouetteOf(vtkPolyData* lines)
{
  Silhouette result;
  vtkDataArray* kinds =
    lines->GetCellData()->GetArray(vtkToonEdgeExtractor::GetEdgeKindArrayName());
  auto cells = vtk::TakeSmartPointer(lines->GetLines()->NewIterator());
  vtkIdType cell = 0;
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell(), ++cell)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    cells->GetCurrentCell(npts, pts);
    if (kinds->GetComponent(cell, 0) != vtkToonEdgeExtractor::SilhouetteEdge)
    {
      ++result.Others;
      continue;
    }
    ++result.Segments;
    for (vtkIdType i = 0; i < npts; ++i)
    {
      ++result.Uses[pts[i]];
    }
  }
  return result;
}

// The largest distance of a silhouette point from the circle of radius `radius` in the plane
// z = `height` about the z axis, in world coordinates (the points moved by `offset`).
double DistanceFromCircle(vtkPolyData* lines,
  const Silhouette& silhouette,
  double height,
  double radius,
  const double offset[3])
{
  double worst = 0.0;
  for (const auto& use : silhouette.Uses)
  {
    double p[3];
    lines->GetPoint(use.first, p);
    const double x = p[0] + offset[0];
    const double y = p[1] + offset[1];
    const double z = p[2] + offset[2];
    const double across = std::hypot(x, y) - radius;
    worst = std::max(worst, std::hypot(across, z - height));
  }
  return worst;
}

bool ClosedChain(const Silhouette& silhouette)
{
  return !silhouette.Uses.empty() &&
    std::all_of(silhouette.Uses.begin(),
      silhouette.Uses.end(),
      [](const std::pair<const vtkIdType, int>& use) { return use.second == 2; });
}

// Two separate segments along x of the given lengths, far apart, in the plane z = 0.
vtkNew<vtkPolyData> TwoSegments(double first, double second)
{
  vtkNew<vtkPolyData> lines;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(-1.0, 0.5, 0.0);
  points->InsertNextPoint(-1.0 + first, 0.5, 0.0);
  points->InsertNextPoint(-1.0, -0.5, 0.0);
  points->InsertNextPoint(-1.0 + second, -0.5, 0.0);
  vtkNew<vtkCellArray> cells;
  const vtkIdType a[2] = { 0, 1 };
  const vtkIdType b[2] = { 2, 3 };
  cells->InsertNextCell(2, a);
  cells->InsertNextCell(2, b);
  lines->SetPoints(points);
  lines->SetLines(cells);
  return lines;
}
}

int TestToonSmoothSilhouettes(int, char*[])
{
  bool ok = true;
  const double radius = 1.0;
  const double distance = 5.0;
  const double tolerance = 2.0e-3;

  // A fine sphere, through the surface filter: its topology port has averaged normals.
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(160);
  sphere->SetPhiResolution(80);
  vtkNew<vtkToonSurfaceFilter> surface;
  surface->SetInputConnection(sphere->GetOutputPort());

  vtkNew<vtkToonCPUSilhouetteExtractor> extractor;
  extractor->SetInputConnection(surface->GetOutputPort(vtkToonSurfaceFilter::TopologySurfacePort));
  extractor->SmoothSilhouettesOn();
  // The points on the surface, to compare with the true rim; the lift is checked below.
  extractor->SetSmoothSilhouetteLift(0.0);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.0, 0.0, distance);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  extractor->SetCamera(camera);
  extractor->Update();

  // Perspective: the eye at distance d sees the sphere's rim where the view ray touches it,
  // the circle z = R^2 / d of radius R sqrt(1 - R^2 / d^2).
  const double noOffset[3] = { 0.0, 0.0, 0.0 };
  const double rimHeight = radius * radius / distance;
  const double rimRadius = radius * std::sqrt(1.0 - rimHeight * rimHeight);
  {
    vtkPolyData* lines = extractor->GetOutput();
    const Silhouette s = SilhouetteOf(lines);
    const double off = DistanceFromCircle(lines, s, rimHeight, rimRadius, noOffset);
    std::cout << "  perspective: " << s.Segments << " segments on " << s.Uses.size()
              << " points, at most " << off << " from the true rim\n";
    ok &= Check(s.Segments > 100, "the smooth silhouette has segments");
    ok &= Check(off < tolerance, "every smooth silhouette point lies on the true rim circle");
    ok &= Check(ClosedChain(s), "every point is used by exactly two segments (a closed chain)");
    ok &= Check(s.Others == 0, "a closed smooth sphere has no crease or border lines");
    ok &=
      Check(lines->GetCellData()->GetArray(vtkToonEdgeExtractor::GetOutwardArrayName()) != nullptr,
        "the smooth lines carry their outward vectors");
    vtkNew<vtkToonStrokeFilter> strokes;
    strokes->SetInputData(lines);
    strokes->Update();
    ok &= Check(strokes->GetNumberOfStrokes() == 1, "the rim is one stroke");

    // Lifted (the default, one edge length): each point on the same view ray, nearer the eye.
    extractor->SetSmoothSilhouetteLift(1.0);
    extractor->Update();
    vtkPolyData* lifted = extractor->GetOutput();
    const Silhouette l = SilhouetteOf(lifted);
    const double cone = std::asin(radius / distance);
    const double rimDistance = std::sqrt(distance * distance - radius * radius);
    double worstAngle = 0.0;
    bool nearer = true;
    for (const auto& use : l.Uses)
    {
      double p[3];
      lifted->GetPoint(use.first, p);
      const double toPoint[3] = { p[0], p[1], p[2] - distance };
      const double length = vtkMath::Norm(toPoint);
      worstAngle = std::max(worstAngle, std::abs(std::acos(-toPoint[2] / length) - cone));
      nearer = nearer && length < rimDistance;
    }
    std::cout << "  lifted: at most " << worstAngle << " rad off the rim's view cone\n";
    ok &= Check(worstAngle < tolerance / distance && nearer && ClosedChain(l),
      "lifted, the points stay on the rim's view rays (the same place on screen), nearer the eye");
    extractor->SetSmoothSilhouetteLift(0.0);

    // The mesh-edge kind on the same sphere, for comparison: a chain of mesh edges.
    extractor->SmoothSilhouettesOff();
    extractor->Update();
    const Silhouette edges = SilhouetteOf(extractor->GetOutput());
    std::cout << "  mesh edges: " << edges.Segments << " segments\n";
    ok &= Check(edges.Segments > 0, "the mesh-edge kind finds silhouette edges too");
    extractor->SmoothSilhouettesOn();
  }

  // Parallel projection along -z: the rim is the equator.
  camera->ParallelProjectionOn();
  extractor->Update();
  {
    vtkPolyData* lines = extractor->GetOutput();
    const Silhouette s = SilhouetteOf(lines);
    const double off = DistanceFromCircle(lines, s, 0.0, radius, noOffset);
    std::cout << "  parallel: " << s.Segments << " segments, at most " << off
              << " from the equator\n";
    ok &= Check(off < tolerance && ClosedChain(s),
      "under a parallel projection the smooth silhouette is the equator, closed");
  }
  camera->ParallelProjectionOff();

  // A moved prop: the camera is taken into the sphere's coordinates.
  vtkNew<vtkActor> prop;
  prop->SetPosition(0.3, -0.2, 1.0);
  extractor->SetProp3D(prop);
  extractor->Update();
  {
    vtkPolyData* lines = extractor->GetOutput();
    const Silhouette s = SilhouetteOf(lines);
    // Seen from the sphere's centre (0.3, -0.2, 1) the eye is at (-0.3, 0.2, 4): check in the
    // sphere's frame with the axis through the eye.
    const double eye[3] = { -0.3, 0.2, distance - 1.0 };
    const double d = std::sqrt(eye[0] * eye[0] + eye[1] * eye[1] + eye[2] * eye[2]);
    double worst = 0.0;
    for (const auto& use : s.Uses)
    {
      double p[3];
      lines->GetPoint(use.first, p);
      const double along = (p[0] * eye[0] + p[1] * eye[1] + p[2] * eye[2]) / d;
      const double across =
        std::sqrt(std::max(0.0, p[0] * p[0] + p[1] * p[1] + p[2] * p[2] - along * along));
      const double h = radius * radius / d;
      worst = std::max(worst, std::hypot(along - h, across - radius * std::sqrt(1.0 - h * h)));
    }
    std::cout << "  moved prop: at most " << worst << " from the true rim\n";
    ok &= Check(worst < tolerance && ClosedChain(s),
      "with a moved prop the smooth silhouette is the rim seen from the moved eye, closed");
  }
  extractor->SetProp3D(nullptr);

  // Camera moves make no per-surface arrays again.
  const int builds = extractor->GetEdgeTableBuildCount();
  for (int i = 0; i < 5; ++i)
  {
    camera->Azimuth(7.0);
    extractor->Update();
  }
  ok &= Check(extractor->GetEdgeTableBuildCount() == builds,
    "five camera moves build no per-surface arrays again");

  // A cut sphere: its border lines are the mesh-edge kind's, and its rim is an open chain
  // ending on the border.
  {
    vtkNew<vtkSphereSource> cut;
    cut->SetThetaResolution(64);
    cut->SetPhiResolution(32);
    cut->SetStartTheta(40.0);
    cut->SetEndTheta(320.0);
    vtkNew<vtkToonSurfaceFilter> cutSurface;
    cutSurface->SetInputConnection(cut->GetOutputPort());
    vtkNew<vtkToonCPUSilhouetteExtractor> smooth;
    vtkNew<vtkToonCPUSilhouetteExtractor> edges;
    for (vtkToonCPUSilhouetteExtractor* e : { smooth.Get(), edges.Get() })
    {
      e->SetInputConnection(cutSurface->GetOutputPort(vtkToonSurfaceFilter::TopologySurfacePort));
      e->SetCamera(camera);
    }
    smooth->SmoothSilhouettesOn();
    camera->SetPosition(0.0, 4.0, 3.0);
    smooth->Update();
    edges->Update();
    const Silhouette a = SilhouetteOf(smooth->GetOutput());
    const Silhouette b = SilhouetteOf(edges->GetOutput());
    int ends = 0;
    for (const auto& use : a.Uses)
    {
      ends += use.second == 1 ? 1 : 0;
    }
    std::cout << "  cut sphere: smooth " << a.Segments << " silhouette + " << a.Others
              << " other lines, " << ends << " chain ends; mesh edges " << b.Segments << " + "
              << b.Others << "\n";
    ok &= Check(a.Others == b.Others && a.Others > 0,
      "the cut sphere's border lines are the same in both kinds");
    ok &= Check(ends > 0 && ends % 2 == 0, "the cut sphere's smooth rim ends on the cut, in pairs");
  }

  // Empty, line-only and degenerate input: no silhouette, no error, no crash.
  {
    vtkNew<vtkPolyData> empty;
    vtkNew<vtkPolyData> degenerate;
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0.0, 0.0, 0.0);
    points->InsertNextPoint(0.0, 0.0, 0.0);
    points->InsertNextPoint(1.0, 0.0, 0.0);
    vtkNew<vtkCellArray> polys;
    const vtkIdType same[3] = { 0, 0, 0 };
    const vtkIdType flat[3] = { 0, 1, 2 };
    polys->InsertNextCell(3, same);
    polys->InsertNextCell(3, flat);
    degenerate->SetPoints(points);
    degenerate->SetPolys(polys);
    vtkNew<vtkPolyData> lineOnly;
    lineOnly->SetPoints(points);
    vtkNew<vtkCellArray> lines;
    lines->InsertNextCell(3, flat);
    lineOnly->SetLines(lines);
    bool none = true;
    for (vtkPolyData* input : { empty.Get(), degenerate.Get(), lineOnly.Get() })
    {
      vtkNew<vtkToonCPUSilhouetteExtractor> e;
      e->SmoothSilhouettesOn();
      e->SetCamera(camera);
      e->SetInputData(input);
      e->Update();
      none = none && SilhouetteOf(e->GetOutput()).Segments == 0;
      vtkNew<vtkToonStrokeFilter> strokes;
      strokes->SetInputData(input);
      strokes->SetCamera(camera);
      strokes->SetViewportSize(100, 100);
      strokes->SetMinimumLength(5.0);
      strokes->Update();
    }
    ok &= Check(none, "empty, line-only and degenerate input give no smooth silhouette");
  }

  // Strokes: two separate segments, 5 and 50 pixels long on screen.
  {
    // A parallel camera of scale 1 over a 200 x 200 viewport: 100 pixels per unit.
    vtkNew<vtkCamera> flat;
    flat->SetPosition(0.0, 0.0, 10.0);
    flat->SetFocalPoint(0.0, 0.0, 0.0);
    flat->ParallelProjectionOn();
    flat->SetParallelScale(1.0);
    vtkNew<vtkToonStrokeFilter> strokes;
    vtkNew<vtkPolyData> lines = TwoSegments(0.05, 0.5);
    strokes->SetInputData(lines);
    strokes->SetCamera(flat);
    strokes->SetViewportSize(200, 200);
    strokes->SetMinimumLength(10.0);
    strokes->Update();
    std::cout << "  strokes of 5 and 50 px, minimum 10: " << strokes->GetNumberOfStrokes()
              << " strokes, " << strokes->GetNumberOfDroppedStrokes() << " dropped, "
              << strokes->GetOutput()->GetNumberOfLines() << " lines kept\n";
    ok &= Check(strokes->GetNumberOfStrokes() == 2 && strokes->GetNumberOfDroppedStrokes() == 1 &&
        strokes->GetOutput()->GetNumberOfLines() == 1,
      "of a 5 and a 50 pixel stroke, a 10 pixel minimum keeps the 50 pixel one");
    strokes->SetMinimumLength(4.0);
    strokes->Update();
    ok &= Check(strokes->GetOutput()->GetNumberOfLines() == 2, "a 4 pixel minimum keeps both");
    strokes->SetViewportSize(20, 20);
    strokes->Modified();
    strokes->Update();
    ok &= Check(strokes->GetOutput()->GetNumberOfLines() == 1,
      "in a viewport ten times smaller (0.5 and 5 pixels) a 4 pixel minimum keeps one");
    strokes->SetCamera(nullptr);
    strokes->Update();
    ok &= Check(strokes->GetOutput()->GetNumberOfLines() == 2, "without a camera all are kept");

    // A long stroke made of short segments is one stroke, kept whole.
    vtkNew<vtkToonCPUSilhouetteExtractor> smooth;
    smooth->SetInputConnection(surface->GetOutputPort(vtkToonSurfaceFilter::TopologySurfacePort));
    smooth->SmoothSilhouettesOn();
    camera->SetPosition(0.0, 0.0, distance);
    smooth->SetCamera(camera);
    smooth->Update();
    strokes->SetInputConnection(smooth->GetOutputPort());
    strokes->SetCamera(camera);
    strokes->SetViewportSize(400, 400);
    strokes->SetMinimumLength(vtkToonStrokeFilter::CleanStrokeLength);
    strokes->Modified();
    strokes->Update();
    ok &= Check(strokes->GetOutput()->GetNumberOfLines() == smooth->GetOutput()->GetNumberOfLines(),
      "the sphere's rim, of segments of a few pixels each, is kept whole");
  }

  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
