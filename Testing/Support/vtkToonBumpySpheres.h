// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Stand-ins for scanned meshes, for the smooth-silhouette and stroke tests (header only, not
 * installed): MakeBumpySphere() is an icosahedron subdivided into near-equal triangles (as a
 * scanner's mesh has), its points put on the unit sphere, moved along the radius by smooth
 * lumps and by per-point noise. Noise() is a value in [-1, 1] that depends only on a point's
 * coordinates, so the same data comes out on every machine.
 */
#ifndef vtkToonBumpySpheres_h
#define vtkToonBumpySpheres_h

#include "vtkCellData.h"
#include "vtkLinearSubdivisionFilter.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPlatonicSolidSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <cstdint>

namespace toontest
{
/// A value in [-1, 1] that depends only on the point's coordinates (to 1e-6).
inline double Noise(const double p[3])
{
  std::uint64_t h = 1469598103934665603ull;
  for (int c = 0; c < 3; ++c)
  {
    h ^= static_cast<std::uint64_t>(std::llround(p[c] * 1.0e6));
    h *= 1099511628211ull;
    h ^= h >> 29;
  }
  return static_cast<double>(h % 2000001ull) / 1.0e6 - 1.0;
}

/**
 * A unit sphere of 20 * 4^subdivisions triangles; each point moved along the radius by
 * `lumps` times a smooth pattern of bumps (about 3 across the sphere, in [-1, 1]) and by
 * `noise` times Noise(). No normals, no data arrays.
 */
inline vtkSmartPointer<vtkPolyData> MakeBumpySphere(int subdivisions, double lumps, double noise)
{
  vtkNew<vtkPlatonicSolidSource> icosahedron;
  icosahedron->SetSolidTypeToIcosahedron();
  vtkNew<vtkLinearSubdivisionFilter> subdivide;
  subdivide->SetInputConnection(icosahedron->GetOutputPort());
  subdivide->SetNumberOfSubdivisions(subdivisions);
  subdivide->Update();
  auto sphere = vtkSmartPointer<vtkPolyData>::New();
  sphere->DeepCopy(subdivide->GetOutput());
  sphere->GetPointData()->Initialize();
  sphere->GetCellData()->Initialize();
  vtkPoints* points = sphere->GetPoints();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    vtkMath::Normalize(p);
    const double bumps = std::sin(3.0 * p[0] + 1.0) * std::sin(2.5 * p[1]) * std::cos(3.0 * p[2]);
    const double scale = 1.0 + lumps * bumps + noise * Noise(p);
    points->SetPoint(i, p[0] * scale, p[1] * scale, p[2] * scale);
  }
  return sphere;
}
}

#endif
