// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ToonRenderOptionValues.h"
#include <vtksys/SystemTools.hxx>

#include "ToonRenderError.h"
#include "ToonRenderOptions.h"

#include "vtkNamedColors.h"
#include "vtkNew.h"
#include "vtkToonOutline.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <sstream>

namespace toonrender
{
namespace
{
/// Says why a text is no good value ("" when it is one); may rewrite the text.
using Why = std::function<std::string(std::string&)>;

/// A validator with no description of its own (the help text says what the value is), whose
/// message is "'<value>': <why>".
CLI::Validator Make(Why why)
{
  return CLI::Validator(
    [why](std::string& text)
    {
      const std::string original = text;
      const std::string reason = why(text);
      return reason.empty() ? reason : Quote(original) + ": " + reason;
    },
    "");
}

/// Reads a whole text as a finite number.
bool ReadNumber(const std::string& text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size() && std::isfinite(value);
}

/// Reads text "A,B,..." as exactly `n` finite numbers.
bool ReadNumbers(const std::string& text, std::size_t n, std::vector<double>& values)
{
  values.clear();
  std::istringstream parts(text);
  std::string part;
  while (std::getline(parts, part, ','))
  {
    double value;
    if (!ReadNumber(part, value))
    {
      return false;
    }
    values.push_back(value);
  }
  return values.size() == n && (text.empty() || text.back() != ',');
}

std::string WhyNotColor(const std::string& text)
{
  if (!text.empty() && text[0] == '#')
  {
    const bool hex = text.size() == 7 &&
      std::all_of(text.begin() + 1, text.end(), [](unsigned char c) { return std::isxdigit(c); });
    return hex ? "" : "not a colour #rrggbb";
  }
  if (text.find(',') != std::string::npos)
  {
    std::vector<double> rgb;
    if (!ReadNumbers(text, 3, rgb))
    {
      return "not three numbers X,Y,Z";
    }
    const bool inside = std::all_of(rgb.begin(), rgb.end(), [](double c) { return c >= 0.0 && c <= 1.0; });
    return inside ? "" : "each of r,g,b must be 0 to 1";
  }
  vtkNew<vtkNamedColors> names;
  return !text.empty() && names->ColorExists(vtksys::SystemTools::LowerCase(text))
    ? ""
    : "not a colour name, #rrggbb or r,g,b";
}
}

//------------------------------------------------------------------------------
std::string Show(double value)
{
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string Show(const Vector3& v)
{
  return Show(v[0]) + "," + Show(v[1]) + "," + Show(v[2]);
}

std::string Join(const std::vector<std::string>& items)
{
  std::string list;
  for (const auto& item : items)
  {
    list += (list.empty() ? "" : ", ") + item;
  }
  return list;
}

//------------------------------------------------------------------------------
CLI::Validator Number()
{
  return Make(
    [](std::string& text)
    {
      double value;
      return ReadNumber(text, value) ? "" : "not a number";
    });
}

CLI::Validator Number(double lo, double hi, const std::string& range)
{
  return Make(
    [=](std::string& text) -> std::string
    {
      double value;
      if (!ReadNumber(text, value))
      {
        return "not a number";
      }
      return value < lo || value > hi ? "must be " + range : "";
    });
}

CLI::Validator Positive()
{
  return Make(
    [](std::string& text)
    {
      double value;
      return !ReadNumber(text, value) ? "not a number" : value <= 0.0 ? "must be larger than 0" : "";
    });
}

CLI::Validator WholeNumber(int lo, int hi)
{
  return Make(
    [=](std::string& text) -> std::string
    {
      char* end = nullptr;
      const long value = std::strtol(text.c_str(), &end, 10);
      if (text.empty() || end != text.c_str() + text.size())
      {
        return "not a whole number";
      }
      if (value < lo || value > hi)
      {
        return "must be " + std::to_string(lo) + " to " + std::to_string(hi);
      }
      text = std::to_string(value); // CLI11 would read "08" as octal
      return "";
    });
}

CLI::Validator Triple()
{
  return Make(
    [](std::string& text)
    {
      std::vector<double> values;
      return ReadNumbers(text, 3, values) ? "" : "not three numbers X,Y,Z";
    });
}

CLI::Validator PositivePair()
{
  return Make(
    [](std::string& text)
    {
      std::vector<double> values;
      if (!ReadNumbers(text, 2, values))
      {
        return "not two numbers FROM,TO";
      }
      return values[0] > 0.0 && values[1] > 0.0 ? "" : "each must be larger than 0";
    });
}

CLI::Validator ImageSize()
{
  return Make(
    [](std::string& text) -> std::string
    {
      const std::string lower = vtksys::SystemTools::LowerCase(text);
      const auto x = lower.find('x');
      const std::string malformed = "not WIDTHxHEIGHT, for example 800x600";
      if (x == std::string::npos)
      {
        return malformed;
      }
      const std::string parts[2] = { lower.substr(0, x), lower.substr(x + 1) };
      for (const auto& part : parts)
      {
        char* end = nullptr;
        const long side = std::strtol(part.c_str(), &end, 10);
        if (part.empty() || end != part.c_str() + part.size())
        {
          return malformed;
        }
        if (side < 1 || side > MaximumImageSide)
        {
          return "each side must be 1 to " + std::to_string(MaximumImageSide) +
            " pixels, the most an offscreen framebuffer holds";
        }
      }
      return "";
    });
}

CLI::Validator Choice(const std::vector<std::string>& choices)
{
  return Make(
    [choices](std::string& text) -> std::string
    {
      const std::string lower = vtksys::SystemTools::LowerCase(text);
      if (std::find(choices.begin(), choices.end(), lower) == choices.end())
      {
        return "must be one of " + Join(choices);
      }
      text = lower;
      return "";
    });
}

CLI::Validator OutlineKind()
{
  return Make(
    [](std::string& text) -> std::string
    {
      const int kind = vtkToonOutline::GetKindFromString(text.c_str());
      if (kind < 0)
      {
        std::vector<std::string> kinds;
        for (int k = 0; vtkToonOutline::GetKindAsString(k); ++k)
        {
          kinds.emplace_back(vtkToonOutline::GetKindAsString(k));
        }
        return "must be one of " + Join(kinds);
      }
      text = vtkToonOutline::GetKindAsString(kind);
      return "";
    });
}

CLI::Validator Color()
{
  return Make([](std::string& text) { return WhyNotColor(text); });
}

//------------------------------------------------------------------------------
Vector3 ReadTriple(const std::string& text)
{
  std::vector<double> values;
  ReadNumbers(text, 3, values);
  values.resize(3, 0.0);
  return { values[0], values[1], values[2] };
}

std::array<double, 2> ReadPair(const std::string& text)
{
  std::vector<double> values;
  ReadNumbers(text, 2, values);
  values.resize(2, 0.0);
  return { values[0], values[1] };
}

void ReadImageSize(const std::string& text, int& width, int& height)
{
  const std::string lower = vtksys::SystemTools::LowerCase(text);
  const auto x = lower.find('x');
  width = std::atoi(lower.substr(0, x).c_str());
  height = std::atoi(lower.substr(x + 1).c_str());
}

Vector3 ParseColor(const std::string& option, const std::string& text)
{
  const std::string why = WhyNotColor(text);
  if (!why.empty())
  {
    throw Error(option + " " + Quote(text) + ": " + why, Error::Usage);
  }
  if (text[0] == '#')
  {
    Vector3 rgb;
    for (int i = 0; i < 3; ++i)
    {
      rgb[i] = std::strtol(text.substr(1 + 2 * i, 2).c_str(), nullptr, 16) / 255.0;
    }
    return rgb;
  }
  if (text.find(',') != std::string::npos)
  {
    return ReadTriple(text);
  }
  Vector3 rgb;
  vtkNew<vtkNamedColors> names;
  names->GetColor(vtksys::SystemTools::LowerCase(text), rgb[0], rgb[1], rgb[2]);
  return rgb;
}
}
