// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ToonRenderOptionValues.h"
#include <vtksys/SystemTools.hxx>

#include "ToonRenderError.h"
#include "ToonRenderOptions.h"

#include "vtkNamedColors.h"
#include "vtkNew.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace toonrender
{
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

std::string Bad(const std::string& option, const std::string& value, const std::string& why)
{
  return option + " " + Quote(value) + ": " + why;
}

double ParseNumber(const std::string& option, const std::string& text)
{
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value))
  {
    throw Error(Bad(option, text, "not a number"), Error::Usage);
  }
  return value;
}

double ParseNumber(const std::string& option,
  const std::string& text,
  double lo,
  double hi,
  const std::string& range)
{
  const double value = ParseNumber(option, text);
  if (value < lo || value > hi)
  {
    throw Error(Bad(option, text, "must be " + range), Error::Usage);
  }
  return value;
}

double ParsePositive(const std::string& option, const std::string& text)
{
  const double value = ParseNumber(option, text);
  if (value <= 0.0)
  {
    throw Error(Bad(option, text, "must be larger than 0"), Error::Usage);
  }
  return value;
}

int ParseInteger(const std::string& option, const std::string& text, int lo, int hi)
{
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size())
  {
    throw Error(Bad(option, text, "not a whole number"), Error::Usage);
  }
  if (value < lo || value > hi)
  {
    throw Error(Bad(option, text, "must be " + std::to_string(lo) + " to " + std::to_string(hi)),
      Error::Usage);
  }
  return static_cast<int>(value);
}

Vector3 ParseVector(const std::string& option, const std::string& text)
{
  Vector3 v;
  std::istringstream parts(text);
  std::string part;
  int n = 0;
  while (std::getline(parts, part, ','))
  {
    if (n == 3)
    {
      n = 4;
      break;
    }
    char* end = nullptr;
    v[n] = std::strtod(part.c_str(), &end);
    if (part.empty() || end != part.c_str() + part.size() || !std::isfinite(v[n]))
    {
      n = -1;
      break;
    }
    ++n;
  }
  if (n != 3)
  {
    throw Error(Bad(option, text, "not three numbers X,Y,Z"), Error::Usage);
  }
  return v;
}

void ParseSize(const std::string& option, const std::string& text, int& width, int& height)
{
  const std::string lower = vtksys::SystemTools::LowerCase(text);
  const auto x = lower.find('x');
  if (x == std::string::npos)
  {
    throw Error(Bad(option, text, "not WIDTHxHEIGHT, for example 800x600"), Error::Usage);
  }
  const std::string range = "each side must be 1 to " + std::to_string(MaximumImageSide) +
    " pixels, the most an offscreen framebuffer holds";
  long sides[2];
  const std::string parts[2] = { lower.substr(0, x), lower.substr(x + 1) };
  for (int i = 0; i < 2; ++i)
  {
    char* end = nullptr;
    sides[i] = std::strtol(parts[i].c_str(), &end, 10);
    if (parts[i].empty() || end != parts[i].c_str() + parts[i].size())
    {
      throw Error(Bad(option, text, "not WIDTHxHEIGHT, for example 800x600"), Error::Usage);
    }
    if (sides[i] < 1 || sides[i] > MaximumImageSide)
    {
      throw Error(Bad(option, text, range), Error::Usage);
    }
  }
  width = static_cast<int>(sides[0]);
  height = static_cast<int>(sides[1]);
}

std::string OneOf(const std::string& option,
  const std::string& text,
  const std::vector<std::string>& choices)
{
  const std::string lower = vtksys::SystemTools::LowerCase(text);
  if (std::find(choices.begin(), choices.end(), lower) != choices.end())
  {
    return lower;
  }
  std::string list;
  for (const auto& choice : choices)
  {
    list += (list.empty() ? "" : ", ") + choice;
  }
  throw Error(Bad(option, text, "must be one of " + list), Error::Usage);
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
Vector3 ParseColor(const std::string& option, const std::string& text)
{
  Vector3 rgb;
  if (!text.empty() && text[0] == '#')
  {
    const bool hex = text.size() == 7 &&
      std::all_of(text.begin() + 1, text.end(), [](unsigned char c) { return std::isxdigit(c); });
    if (!hex)
    {
      throw Error(Bad(option, text, "not a colour #rrggbb"), Error::Usage);
    }
    for (int i = 0; i < 3; ++i)
    {
      rgb[i] = std::strtol(text.substr(1 + 2 * i, 2).c_str(), nullptr, 16) / 255.0;
    }
    return rgb;
  }
  if (text.find(',') != std::string::npos)
  {
    rgb = ParseVector(option, text);
    for (double c : rgb)
    {
      if (c < 0.0 || c > 1.0)
      {
        throw Error(Bad(option, text, "each of r,g,b must be 0 to 1"), Error::Usage);
      }
    }
    return rgb;
  }
  vtkNew<vtkNamedColors> names;
  if (text.empty() || !names->ColorExists(vtksys::SystemTools::LowerCase(text)))
  {
    throw Error(Bad(option, text, "not a colour name, #rrggbb or r,g,b"), Error::Usage);
  }
  names->GetColor(vtksys::SystemTools::LowerCase(text), rgb[0], rgb[1], rgb[2]);
  return rgb;
}
}
