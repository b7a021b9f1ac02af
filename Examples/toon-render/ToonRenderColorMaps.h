// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The colour maps of toon-render's --colormap. Each is a 256-colour vtkLookupTable, built
 * either from a vtkColorTransferFunction through a few control points (viridis, coolwarm,
 * heat) or from vtkLookupTable's own hue and value ramps (rainbow, grey). None starts at
 * black, so that the darkest band of a cel-shaded surface stays visible.
 */
#ifndef ToonRenderColorMaps_h
#define ToonRenderColorMaps_h

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkLookupTable;

namespace toonrender
{
/// The names --colormap takes, in the order --help lists them; the first is the default.
const std::vector<std::string>& ColorMapNames();

/**
 * The named map over the scalar range [low, high], mapping vectors by their magnitude.
 * Returns nullptr for a name not in ColorMapNames().
 */
vtkSmartPointer<vtkLookupTable> MakeColorMap(const std::string& name, double low, double high);
}

#endif
