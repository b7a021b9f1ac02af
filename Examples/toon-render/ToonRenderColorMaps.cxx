// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ToonRenderColorMaps.h"

#include "vtkColorTransferFunction.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"

#include <array>

namespace toonrender
{
namespace
{
constexpr int TableSize = 256;

using ControlPoint = std::array<double, 4>; // position in [0, 1], r, g, b

/// Samples a transfer function through the control points into the table.
void FillFromControlPoints(vtkLookupTable* table,
  const std::vector<ControlPoint>& points,
  bool diverging)
{
  vtkNew<vtkColorTransferFunction> function;
  if (diverging)
  {
    function->SetColorSpaceToDiverging();
  }
  for (const auto& p : points)
  {
    function->AddRGBPoint(p[0], p[1], p[2], p[3]);
  }
  table->SetNumberOfTableValues(TableSize);
  for (int i = 0; i < TableSize; ++i)
  {
    double rgb[3];
    function->GetColor(static_cast<double>(i) / (TableSize - 1), rgb);
    table->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
}
}

//------------------------------------------------------------------------------
const std::vector<std::string>& ColorMapNames()
{
  static const std::vector<std::string> names = {
    "viridis", "coolwarm", "rainbow", "grey", "heat"
  };
  return names;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkLookupTable> MakeColorMap(const std::string& name, double low, double high)
{
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  if (name == "viridis")
  {
    // Matplotlib's viridis at nine evenly spaced positions.
    FillFromControlPoints(table,
      { { 0.000, 0.267, 0.005, 0.329 },
        { 0.125, 0.283, 0.141, 0.458 },
        { 0.250, 0.254, 0.265, 0.530 },
        { 0.375, 0.207, 0.372, 0.553 },
        { 0.500, 0.164, 0.471, 0.558 },
        { 0.625, 0.128, 0.567, 0.551 },
        { 0.750, 0.135, 0.659, 0.518 },
        { 0.875, 0.478, 0.821, 0.318 },
        { 1.000, 0.993, 0.906, 0.144 } },
      false);
  }
  else if (name == "coolwarm")
  {
    // Moreland's diverging map, blue to red through a light grey.
    FillFromControlPoints(
      table, { { 0.0, 0.230, 0.299, 0.754 }, { 1.0, 0.706, 0.016, 0.150 } }, true);
  }
  else if (name == "heat")
  {
    FillFromControlPoints(table,
      { { 0.0, 0.35, 0.0, 0.0 },
        { 0.4, 0.9, 0.1, 0.0 },
        { 0.75, 1.0, 0.8, 0.0 },
        { 1.0, 1.0, 1.0, 0.85 } },
      false);
  }
  else if (name == "rainbow")
  {
    table->SetNumberOfTableValues(TableSize);
    table->SetHueRange(0.667, 0.0);
    table->SetSaturationRange(1.0, 1.0);
    table->SetValueRange(1.0, 1.0);
    table->ForceBuild();
  }
  else if (name == "grey")
  {
    table->SetNumberOfTableValues(TableSize);
    table->SetHueRange(0.0, 0.0);
    table->SetSaturationRange(0.0, 0.0);
    table->SetValueRange(0.3, 1.0);
    table->ForceBuild();
  }
  else
  {
    return nullptr;
  }
  table->SetTableRange(low, high);
  table->SetVectorModeToMagnitude();
  return table;
}
}
