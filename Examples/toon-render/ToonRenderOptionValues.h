// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The values of toon-render's options: what makes a value good, as CLI11 validators, and
 * readers that turn a checked value into numbers.
 *
 * Each check runs on the text before CLI11 converts it. A bad value is reported as
 * "'<value>': <what is wrong>" (the command line puts the option's name in front: "--bands
 * 'many': not a whole number"). A check may rewrite the text: Choice() gives the choice in
 * lower case (OutlineKind() too), WholeNumber() the number in decimal.
 */
#ifndef ToonRenderOptionValues_h
#define ToonRenderOptionValues_h

#include <CLI/Error.hpp> // Validators.hpp needs it first
#include <CLI/Validators.hpp>

#include <array>
#include <string>
#include <vector>

namespace toonrender
{
using Vector3 = std::array<double, 3>;

std::string Show(double value);
std::string Show(const Vector3& v);
std::string Join(const std::vector<std::string>& items);

/// A finite number; with a range, one inside [lo, hi], `range` saying which in words.
CLI::Validator Number();
CLI::Validator Number(double lo, double hi, const std::string& range);
/// A number larger than 0.
CLI::Validator Positive();
/// A whole number in [lo, hi].
CLI::Validator WholeNumber(int lo, int hi);
/// Three numbers X,Y,Z.
CLI::Validator Triple();
/// Two numbers A,B, each larger than 0.
CLI::Validator PositivePair();
/// WIDTHxHEIGHT, each side 1 to MaximumImageSide.
CLI::Validator ImageSize();
/// One of the choices, in any letter case.
CLI::Validator Choice(const std::vector<std::string>& choices);
/// An outline kind vtkToonOutline::GetKindFromString() knows, in any letter case.
CLI::Validator OutlineKind();
/// A colour: a name known to vtkNamedColors, #rrggbb, or r,g,b in [0, 1].
CLI::Validator Color();

/// The numbers of a value the check above accepted.
Vector3 ReadTriple(const std::string& text);
std::array<double, 2> ReadPair(const std::string& text);
void ReadImageSize(const std::string& text, int& width, int& height);
/// A colour; throws toonrender::Error (exit code Usage) naming `option` for a bad one.
Vector3 ParseColor(const std::string& option, const std::string& text);
}

#endif
