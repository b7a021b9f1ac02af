// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Numeric checks of vtkToonDistanceMapping: the band counts K/d gives at chosen
// distances, the linear and logarithmic ramps, and every edge case (distance 0,
// NaN, infinity, crossed ranges, bad parameters) giving a defined value.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCubeSource.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkTestErrorObserver.h"
#include "vtkToonDistanceMapping.h"
#include "vtkToonDistanceReference.h"

#include <cmath>
#include <iostream>
#include <limits>

namespace
{
bool Near(double a, double b, double tol = 1e-9)
{
  return std::abs(a - b) <= tol;
}

bool Expect(bool ok, const char* what)
{
  std::cout << (ok ? "  ok: " : "  FAILED: ") << what << std::endl;
  return ok;
}
}

int TestToonDistanceMapping(int, char*[])
{
  bool ok = true;
  vtkNew<vtkToonDistanceMapping> m;
  vtkNew<vtkTest::ErrorObserver> warnings;
  m->AddObserver(vtkCommand::WarningEvent, warnings);

  // K / d, the original design: K = 24 gives 12 bands at 2, 6 at 4, 3 at 8.
  m->SetModeToInverseDistance();
  m->SetK(24.0);
  m->SetRange(1.0, 16.0);
  ok &= Expect(m->Quantize(2.0) == 12, "K/d: K=24 at d=2 gives 12 bands");
  ok &= Expect(m->Quantize(4.0) == 6, "K/d: K=24 at d=4 gives 6 bands");
  ok &= Expect(m->Quantize(8.0) == 3, "K/d: K=24 at d=8 gives 3 bands");
  ok &= Expect(m->Quantize(1.0) == 16, "K/d: d=1 gives 24, clamped to Maximum 16");
  ok &= Expect(m->Quantize(100.0) == 1, "K/d: d=100 gives 0.24, clamped to Minimum 1");
  ok &= Expect(Near(m->Evaluate(5.0), 4.8), "K/d: continuous value 24/5 = 4.8");
  ok &= Expect(m->Quantize(5.0) == 5, "K/d: 4.8 rounds to 5");

  // Degenerate distances give defined values, never NaN.
  ok &= Expect(m->Evaluate(0.0) == 16.0, "distance 0 counts as nearest: Maximum");
  ok &= Expect(m->Evaluate(-3.0) == 16.0, "negative distance counts as nearest: Maximum");
  ok &= Expect(m->Evaluate(std::nan("")) == 1.0, "NaN distance counts as farthest: Minimum");
  ok &= Expect(m->Evaluate(std::numeric_limits<double>::infinity()) == 1.0,
    "infinite distance counts as farthest: Minimum");
  ok &= Expect(m->Quantize(std::nan("")) == 1, "NaN distance quantizes to Minimum");

  // Linear ramp between near 10 and far 30, range [2, 8].
  m->SetModeToLinear();
  m->SetNearDistance(10.0);
  m->SetFarDistance(30.0);
  m->SetRange(2.0, 8.0);
  ok &= Expect(Near(m->Evaluate(10.0), 8.0), "linear: Maximum at the near distance");
  ok &= Expect(Near(m->Evaluate(30.0), 2.0), "linear: Minimum at the far distance");
  ok &= Expect(Near(m->Evaluate(20.0), 5.0), "linear: halfway gives the mean");
  ok &= Expect(Near(m->Evaluate(1.0), 8.0) && Near(m->Evaluate(1000.0), 2.0),
    "linear: clamped outside [near, far]");

  // X-Toon's logarithmic ramp: D = 1 - log(d/near)/log(far/near).
  m->SetModeToLogarithmic();
  m->SetNearDistance(1.0);
  m->SetFarDistance(100.0);
  ok &= Expect(Near(m->Evaluate(1.0), 8.0), "log: Maximum at the near distance");
  ok &= Expect(Near(m->Evaluate(100.0), 2.0), "log: Minimum at the far distance");
  ok &= Expect(Near(m->Evaluate(10.0), 5.0), "log: d=10 is halfway on a log scale (D=0.5)");
  ok &= Expect(Near(m->Evaluate(0.5), 8.0), "log: nearer than near stays at Maximum");

  // Far <= near: a step at the near distance.
  m->SetFarDistance(1.0);
  m->SetNearDistance(5.0);
  ok &= Expect(m->Evaluate(4.0) == 8.0 && m->Evaluate(6.0) == 2.0,
    "far <= near makes the ramp a step at the near distance");

  // Bad parameters are refused or clamped, each with a warning.
  warnings->Clear();
  m->SetK(-1.0);
  ok &= Expect(m->GetK() == 24.0 && warnings->GetWarning(), "negative K refused with a warning");
  warnings->Clear();
  m->SetK(std::nan(""));
  ok &= Expect(m->GetK() == 24.0 && warnings->GetWarning(), "NaN K refused with a warning");
  warnings->Clear();
  m->SetNearDistance(0.0);
  ok &= Expect(m->GetNearDistance() == 5.0 && warnings->GetWarning(),
    "near distance 0 refused with a warning");
  warnings->Clear();
  m->SetMinimum(-4.0);
  ok &= Expect(m->GetMinimum() == 0.0 && warnings->GetWarning(),
    "negative Minimum clamped to 0 with a warning");
  warnings->Clear();
  m->SetMaximum(20.0);
  m->SetMinimum(30.0);
  ok &= Expect(m->GetMinimum() == 30.0 && m->GetMaximum() == 30.0 && warnings->GetWarning(),
    "Minimum above Maximum raises Maximum, with a warning");
  warnings->Clear();
  m->SetRange(9.0, 3.0);
  ok &= Expect(m->GetMinimum() == 3.0 && m->GetMaximum() == 9.0 && warnings->GetWarning(),
    "SetRange with crossed bounds swaps them, with a warning");

  // Distances of a prop from a camera, as vtkToonDistanceReference measures them.
  vtkNew<vtkCubeSource> cube;
  cube->SetCenter(0.0, 0.0, 0.0);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(cube->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->SetPosition(3.0, 0.0, 4.0);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.0, 0.0, 0.0);
  vtkNew<vtkToonDistanceReference> reference;
  reference->AddObserver(vtkCommand::WarningEvent, warnings);
  ok &= Expect(Near(reference->ComputeDistance(actor, camera), 5.0, 1e-9),
    "bounds-centre distance of a cube at (3,0,4) from the origin is 5");
  actor->SetScale(2.0);
  cube->SetCenter(1.0, 0.0, 0.0); // bounds centre now at (5,0,4), origin still (3,0,4)
  reference->SetReferencePointToOrigin();
  ok &= Expect(Near(reference->ComputeDistance(actor, camera), 5.0, 1e-9),
    "origin distance ignores where the geometry sits in model space");
  reference->SetReferencePointToBoundsCenter();
  ok &= Expect(Near(reference->ComputeDistance(actor, camera), std::sqrt(41.0), 1e-9),
    "bounds-centre distance follows the scaled geometry: sqrt(41)");
  double model[3];
  reference->GetModelPoint(actor, model);
  ok &= Expect(Near(model[0], 1.0, 1e-12) && Near(model[1], 0.0, 1e-12) &&
      Near(model[2], 0.0, 1e-12),
    "the model-space reference point is the centre of the mapper's bounds");
  ok &= Expect(std::isnan(reference->ComputeDistance(actor, nullptr)),
    "no camera gives NaN, which the mapping turns into Minimum");

  // Scene-size units: the cube's diagonal is 2 * sqrt(3) in world units after the scale.
  reference->SetUnitToSceneSize();
  ok &= Expect(Near(reference->GetUnitLength(actor), 2.0 * std::sqrt(3.0), 1e-9),
    "without a scene size the unit is the prop's own diagonal");
  actor->SetOrientation(0.0, 45.0, 0.0);
  ok &= Expect(Near(reference->GetUnitLength(actor), 2.0 * std::sqrt(3.0), 1e-9),
    "a turned prop keeps its unit length");
  actor->SetOrientation(0.0, 0.0, 0.0);
  reference->SetSceneSize(0.5);
  ok &= Expect(Near(reference->ComputeDistance(actor, camera), 2.0 * std::sqrt(41.0), 1e-9),
    "distances in scene sizes are world distances divided by the scene size");

  // Bounds set from outside: their centre is every prop's point, their diagonal the scene.
  reference->SetSceneSize(0.0);
  reference->SetBounds(-4.0, 4.0, 0.0, 0.0, 6.0, 12.0); // centre (0,0,9), diagonal 10
  ok &= Expect(reference->HasBounds() &&
      Near(reference->ComputeDistance(actor, camera), 9.0 / 10.0, 1e-9),
    "outside bounds: distance to their centre, in units of their diagonal");
  reference->GetModelPoint(actor, model); // (0,0,9) through the inverse of scale 2 at (3,0,4)
  ok &= Expect(Near(model[0], -1.5, 1e-12) && Near(model[2], 2.5, 1e-12),
    "outside bounds: the model-space point goes through the prop's inverse matrix");
  warnings->Clear();
  reference->SetBounds(1.0, -1.0, 0.0, 0.0, 0.0, 0.0);
  ok &= Expect(warnings->GetWarning() && reference->HasBounds(),
    "crossed bounds are refused with a warning, and the old ones stay");
  warnings->Clear();
  reference->SetSceneSize(-1.0);
  ok &= Expect(warnings->GetWarning() && reference->GetSceneSize() == 0.0,
    "a negative scene size is refused with a warning");
  reference->ClearBounds();
  reference->SetUnitToWorld();
  ok &= Expect(!reference->HasBounds() &&
      Near(reference->ComputeDistance(actor, camera), std::sqrt(41.0), 1e-9),
    "ClearBounds goes back to the prop's own point");

  vtkNew<vtkActor> empty; // no mapper: empty bounds fall back to the origin
  empty->SetPosition(0.0, 6.0, 8.0);
  ok &= Expect(Near(reference->ComputeDistance(empty, camera), 10.0, 1e-9),
    "an actor without bounds falls back to its origin");

  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
