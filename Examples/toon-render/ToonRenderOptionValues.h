// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The value parsers of toon-render's options: each reads one option's value or throws a
 * toonrender::Error (exit code Usage) of the form "<option> '<value>': <what is wrong>".
 */
#ifndef ToonRenderOptionValues_h
#define ToonRenderOptionValues_h

#include <array>
#include <string>
#include <vector>

namespace toonrender
{
using Vector3 = std::array<double, 3>;

std::string Show(double value);
std::string Show(const Vector3& v);
std::string Join(const std::vector<std::string>& items);

/// "<option> '<value>': <why>", the form of every bad-value message.
std::string Bad(const std::string& option, const std::string& value, const std::string& why);

/// A finite number; with a range, one inside [lo, hi], `range` saying which in words.
double ParseNumber(const std::string& option, const std::string& text);
double ParseNumber(const std::string& option,
  const std::string& text,
  double lo,
  double hi,
  const std::string& range);
/// A number larger than 0.
double ParsePositive(const std::string& option, const std::string& text);
/// A whole number in [lo, hi].
int ParseInteger(const std::string& option, const std::string& text, int lo, int hi);
/// Three numbers X,Y,Z.
Vector3 ParseVector(const std::string& option, const std::string& text);
/// WIDTHxHEIGHT, each side 1 to MaximumImageSide.
void ParseSize(const std::string& option, const std::string& text, int& width, int& height);
/// One of the choices, in any letter case; returned in lower case.
std::string OneOf(const std::string& option,
  const std::string& text,
  const std::vector<std::string>& choices);
/// A colour: a name known to vtkNamedColors, #rrggbb, or r,g,b in [0, 1].
Vector3 ParseColor(const std::string& option, const std::string& text);
}

#endif
