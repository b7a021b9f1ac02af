// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkTeapotSource: Newell's 32 patches, the teapot's bounds computed from its control points,
// outward normals and winding, seams merged so that only the real openings are borders.

#include "ToonFiltersTestSupport.h"
#include "vtkTeapotSource.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFeatureEdges.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <string>

namespace
{
// From Newell's control points (Z up there; Y up in the output): the spout tip's outermost
// control column (points 177, 189, 193, 197) has x = 3.3, 3.525, 3.45, 3.2; the handle's
// outermost point (136) has x = -3.0; the knob's top (204) is at height 3.15 and the bottom's
// centre (270) at 0; the body's widest ring has radius 2.0 (points 57-60).
constexpr double SpoutTipX[4] = { 3.3, 3.525, 3.45, 3.2 };
constexpr double HandleX = -3.0;
constexpr double KnobHeight = 3.15;
constexpr double BodyRadius = 2.0;

double Bezier(const double c[4], double t)
{
  const double s = 1.0 - t;
  return s * s * s * c[0] + 3.0 * t * s * s * c[1] + 3.0 * t * t * s * c[2] + t * t * t * c[3];
}

double SpoutTipMaximumX()
{
  double maximum = SpoutTipX[0];
  constexpr int samples = 100000;
  for (int i = 0; i <= samples; ++i)
  {
    maximum = std::max(maximum, Bezier(SpoutTipX, static_cast<double>(i) / samples));
  }
  return maximum;
}

vtkIdType CountBoundaryEdges(vtkPolyData* surface, bool nonManifold)
{
  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputData(surface);
  edges->SetBoundaryEdges(!nonManifold);
  edges->SetNonManifoldEdges(nonManifold);
  edges->FeatureEdgesOff();
  edges->ManifoldEdgesOff();
  edges->Update();
  return edges->GetOutput()->GetNumberOfLines();
}

vtkSmartPointer<vtkPolyData> MakeTeapot(int resolution, bool merge, bool centered)
{
  vtkNew<vtkTeapotSource> source;
  source->SetResolution(resolution);
  source->SetMergePoints(merge);
  source->SetCentered(centered);
  source->Update();
  return source->GetOutput();
}

void TestDefaults(toon_test::Status& status)
{
  vtkNew<vtkTeapotSource> source;
  status.Equal(source->GetResolution(), 8, "default Resolution");
  status.Equal(source->GetMergePoints(), 1, "default MergePoints");
  status.Equal(source->GetCentered(), 1, "default Centered");
  source->SetResolution(0);
  status.Equal(source->GetResolution(), vtkTeapotSource::MinimumResolution, "Resolution clamp low");
  source->SetResolution(1000);
  status.Equal(
    source->GetResolution(), vtkTeapotSource::MaximumResolution, "Resolution clamp high");
  std::ostringstream printed;
  source->Print(printed);
  status.Check(printed.str().find("Resolution: 64") != std::string::npos, "PrintSelf Resolution");
}

void TestPatchesAndCounts(toon_test::Status& status)
{
  // Unmerged: (R + 1)^2 points per patch; 2 R^2 triangles per patch but R fewer on each of
  // the 8 patches (lid top, bottom) that have a pole.
  const int r = 8;
  auto separate = MakeTeapot(r, false, true);
  status.Equal(separate->GetNumberOfPoints(), 32 * (r + 1) * (r + 1), "unmerged points");
  status.Equal(separate->GetNumberOfPolys(), 32 * 2 * r * r - 8 * r, "unmerged triangles");

  auto teapot = MakeTeapot(r, true, true);
  status.Equal(teapot->GetNumberOfPolys(), 32 * 2 * r * r - 8 * r, "merged triangles");
  status.Check(
    teapot->GetNumberOfPoints() < separate->GetNumberOfPoints(), "merging removes points");
  vtkDataArray* patchIds = teapot->GetCellData()->GetArray("PatchId");
  if (status.Check(patchIds != nullptr, "cell array PatchId"))
  {
    std::set<int> ids;
    for (vtkIdType i = 0; i < patchIds->GetNumberOfTuples(); ++i)
    {
      ids.insert(static_cast<int>(patchIds->GetComponent(i, 0)));
    }
    status.Equal(ids.size(), 32u, "distinct PatchId values");
    status.Equal(*ids.begin(), 0, "smallest PatchId");
    status.Equal(*ids.rbegin(), 31, "largest PatchId");
  }

  // Merged seams: the only borders are the real openings, each R segments per patch side:
  // the rim's inner edge (4 sides), the lid's outer edge (4), both ends of the handle (2 x 2)
  // and of the spout (2 x 2).
  status.Equal(CountBoundaryEdges(teapot, false), 16 * r, "merged teapot boundary edges");
  status.Equal(CountBoundaryEdges(teapot, true), 0, "merged teapot non-manifold edges");
  // Unmerged, every patch side is a border, and at a pole the R + 1 samples are separate
  // points, so the fan of R triangles there has 2 R - 1 borders of its own while the collapsed
  // side and one edge next to it go: 4 R per patch, 5 R - 2 per patch with a pole.
  status.Equal(CountBoundaryEdges(separate, false),
    24 * 4 * r + 8 * (5 * r - 2),
    "unmerged teapot boundary edges");

  // Point count grows with Resolution.
  vtkIdType previous = 0;
  for (int resolution : { 1, 4, 8, 16, 64 })
  {
    const vtkIdType count = MakeTeapot(resolution, true, true)->GetNumberOfPoints();
    status.Check(count > previous, "points grow at Resolution " + std::to_string(resolution));
    previous = count;
  }
  status.Equal(MakeTeapot(1, true, true)->GetNumberOfPolys(), 32 * 2 - 8, "Resolution 1 triangles");
}

void TestBounds(toon_test::Status& status)
{
  const double spoutTip = SpoutTipMaximumX();
  status.Near(spoutTip, 3.434, 1e-3, "spout tip from the control points");
  const double width = spoutTip - HandleX;
  for (int resolution : { 8, 32 })
  {
    const std::string at = " at Resolution " + std::to_string(resolution);
    double bounds[6];
    MakeTeapot(resolution, true, false)->GetBounds(bounds);
    status.Near(bounds[0], HandleX, 1e-2, "handle x" + at);
    status.Near(bounds[1], spoutTip, 1e-2, "spout tip x" + at);
    status.Near(bounds[2], 0.0, 1e-2, "bottom y (Y is up)" + at);
    status.Near(bounds[3], KnobHeight, 1e-2, "knob y" + at);
    status.Near(bounds[4], -BodyRadius, 1e-2, "body z minimum" + at);
    status.Near(bounds[5], BodyRadius, 1e-2, "body z maximum" + at);

    MakeTeapot(resolution, true, true)->GetBounds(bounds);
    status.Near(bounds[0], -0.5 * width, 1e-2, "centred x minimum" + at);
    status.Near(bounds[1], 0.5 * width, 1e-2, "centred x maximum" + at);
    status.Near(bounds[0] + bounds[1], 0.0, 1e-6, "centred x" + at);
    status.Near(bounds[2] + bounds[3], 0.0, 1e-6, "centred y" + at);
    status.Near(bounds[4] + bounds[5], 0.0, 1e-6, "centred z" + at);
    status.Near(bounds[3] - bounds[2], KnobHeight, 1e-2, "height" + at);
  }
}

void TestOrientation(toon_test::Status& status)
{
  auto teapot = MakeTeapot(16, true, false);
  vtkDataArray* normals = teapot->GetPointData()->GetNormals();
  vtkDataArray* patchIds = teapot->GetCellData()->GetArray("PatchId");
  if (!status.Check(normals != nullptr && patchIds != nullptr, "normals and PatchId"))
  {
    return;
  }

  // Unit normals; on the body (patches 4-11) they point away from the y axis.
  vtkIdType unit = 0;
  for (vtkIdType id = 0; id < normals->GetNumberOfTuples(); ++id)
  {
    double n[3];
    normals->GetTuple(id, n);
    unit += std::abs(vtkMath::Norm(n) - 1.0) < 1e-5 ? 1 : 0;
  }
  status.Equal(unit, teapot->GetNumberOfPoints(), "unit normals");

  std::set<vtkIdType> bodyPoints;
  vtkNew<vtkIdList> ids;
  vtkIdType agreeing = 0;
  double volume = 0.0;
  for (vtkIdType cell = 0; cell < teapot->GetNumberOfCells(); ++cell)
  {
    teapot->GetCellPoints(cell, ids);
    const int patch = static_cast<int>(patchIds->GetComponent(cell, 0));
    double p[3][3], mean[3] = { 0.0, 0.0, 0.0 };
    for (int i = 0; i < 3; ++i)
    {
      teapot->GetPoint(ids->GetId(i), p[i]);
      double n[3];
      normals->GetTuple(ids->GetId(i), n);
      for (int k = 0; k < 3; ++k)
      {
        mean[k] += n[k];
      }
      if (patch >= 4 && patch <= 11)
      {
        bodyPoints.insert(ids->GetId(i));
      }
    }
    double e1[3], e2[3], area[3];
    for (int k = 0; k < 3; ++k)
    {
      e1[k] = p[1][k] - p[0][k];
      e2[k] = p[2][k] - p[0][k];
    }
    vtkMath::Cross(e1, e2, area);
    agreeing += vtkMath::Dot(area, mean) > 0.0 ? 1 : 0;
    // Divergence theorem with F = (x, 0, z) / 2: the volume inside. F is horizontal, so the
    // opening between lid and rim, a horizontal ring, adds nothing.
    const double cx = (p[0][0] + p[1][0] + p[2][0]) / 3.0;
    const double cz = (p[0][2] + p[1][2] + p[2][2]) / 3.0;
    volume += 0.25 * (cx * area[0] + cz * area[2]);
  }
  const vtkIdType cells = teapot->GetNumberOfCells();
  status.Check(agreeing >= 0.99 * cells,
    "triangle winding agrees with the point normals: " + std::to_string(agreeing) + " of " +
      std::to_string(cells));
  status.Check(volume > 0.0, "positive enclosed volume: " + std::to_string(volume));

  vtkIdType outward = 0;
  for (vtkIdType id : bodyPoints)
  {
    double p[3], n[3];
    teapot->GetPoint(id, p);
    normals->GetTuple(id, n);
    outward += p[0] * n[0] + p[2] * n[2] > 0.0 ? 1 : 0;
  }
  status.Check(outward >= 0.99 * bodyPoints.size(),
    "body normals point away from the axis: " + std::to_string(outward) + " of " +
      std::to_string(bodyPoints.size()));

  // The poles: straight up on the knob, straight down under the bottom.
  double bounds[6];
  teapot->GetBounds(bounds);
  for (vtkIdType id = 0; id < teapot->GetNumberOfPoints(); ++id)
  {
    double p[3], n[3];
    teapot->GetPoint(id, p);
    normals->GetTuple(id, n);
    if (p[1] == bounds[3])
    {
      status.Near(n[1], 1.0, 1e-3, "normal on top of the knob");
    }
    if (std::abs(p[0]) < 1e-6 && std::abs(p[2]) < 1e-6 && p[1] == bounds[2])
    {
      status.Near(n[1], -1.0, 1e-3, "normal under the bottom");
    }
  }
}
}

int TestTeapotSource(int, char*[])
{
  toon_test::Status status;
  TestDefaults(status);
  TestPatchesAndCounts(status);
  TestBounds(status);
  TestOrientation(status);
  return status.Result();
}
