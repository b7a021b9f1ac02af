// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ToonRenderOptions.h"
#include <vtksys/SystemTools.hxx>

#include "ToonRenderError.h"
#include "ToonRenderLoader.h"
#include "ToonRenderOptionTable.h"
#include "ToonRenderOptionValues.h"

#include <sstream>

namespace toonrender
{
namespace
{
const OptionSpec* Find(const std::string& name)
{
  for (const auto& spec : OptionTable())
  {
    if (name == spec.Long || (spec.Short && name == spec.Short))
    {
      return &spec;
    }
  }
  return nullptr;
}

/// Checks between options, once all are read.
void CheckTogether(const Options& o)
{
  if (o.HasPosition != o.HasFocalPoint)
  {
    throw Error("--position and --focal-point go together: give both or neither", Error::Usage);
  }
  if (o.MinBands > o.MaxBands)
  {
    throw Error("--min-bands " + std::to_string(o.MinBands) + " is more than --max-bands " +
        std::to_string(o.MaxBands),
      Error::Usage);
  }
  if (o.MinWidth > o.MaxWidth)
  {
    throw Error("--min-width " + Show(o.MinWidth) + " is more than --max-width " + Show(o.MaxWidth),
      Error::Usage);
  }
  if (o.BandMapping != "kd" && o.Far <= o.Near)
  {
    throw Error("--far " + Show(o.Far) + " must be larger than --near " + Show(o.Near) +
        " for --band-mapping " + o.BandMapping,
      Error::Usage);
  }
  const std::string extension = vtksys::SystemTools::LowerCase(
    o.Output.size() >= 4 ? o.Output.substr(o.Output.size() - 4) : "");
  if (extension != ".png")
  {
    throw Error(
      "--output " + Quote(o.Output) + ": toon-render writes PNG files, the name must end in .png",
      Error::Usage);
  }
}
}

//------------------------------------------------------------------------------
Options ParseOptions(int argc, char* argv[])
{
  Options options;
  bool onlyInputs = false;
  for (int i = 1; i < argc; ++i)
  {
    std::string arg = argv[i];
    if (onlyInputs || arg.size() < 2 || arg[0] != '-')
    {
      options.Inputs.push_back(arg);
      continue;
    }
    if (arg == "--")
    {
      onlyInputs = true;
      continue;
    }
    std::string value;
    bool hasValue = false;
    const auto equals = arg.find('=');
    if (arg.compare(0, 2, "--") == 0 && equals != std::string::npos)
    {
      value = arg.substr(equals + 1);
      arg = arg.substr(0, equals);
      hasValue = true;
    }
    const OptionSpec* spec = Find(arg);
    if (!spec)
    {
      throw Error(
        "unknown option " + Quote(arg) + " (toon-render --help lists them)", Error::Usage);
    }
    if (spec->Value && !hasValue)
    {
      if (i + 1 >= argc)
      {
        throw Error(arg + " needs a value (" + spec->Value + ")", Error::Usage);
      }
      value = argv[++i];
    }
    else if (!spec->Value && hasValue)
    {
      throw Error(arg + " takes no value", Error::Usage);
    }
    spec->Apply(options, value);
  }
  if (!options.Help)
  {
    CheckTogether(options);
  }
  return options;
}

//------------------------------------------------------------------------------
std::string HelpText()
{
  const Options defaults;
  std::ostringstream out;
  out << "Usage: toon-render [options] [FILE ...]\n"
         "\n"
         "Renders each FILE cel shaded, with outlines, into a PNG picture. The band count and\n"
         "the line width of each object come from its distance to the camera: several FILEs\n"
         "are placed at increasing depth, so the near ones get more bands and thicker lines.\n"
         "With no FILE, renders the built-in scene: the Utah teapot near and far.\n"
         "\n"
         "Files:";
  for (const auto& format : FileFormats())
  {
    out << " " << format.Extension;
  }
  out << "\n";
  std::string group;
  for (const auto& spec : OptionTable())
  {
    if (group != spec.Group)
    {
      group = spec.Group;
      out << "\n" << group << ":\n";
    }
    std::string name = "  ";
    name += spec.Short ? std::string(spec.Short) + ", " : "    ";
    name += spec.Long;
    if (spec.Value)
    {
      name += std::string(" ") + spec.Value;
    }
    std::string help = spec.Help;
    if (spec.Default)
    {
      help += " (default: " + spec.Default(defaults) + ")";
    }
    // Wrap the help text at 100 columns, after a 32-column name field.
    constexpr std::size_t nameWidth = 32;
    constexpr std::size_t width = 100;
    out << name;
    std::size_t column = name.size();
    if (column >= nameWidth)
    {
      out << "\n";
      column = 0;
    }
    std::istringstream words(help);
    std::string word;
    bool lineStart = true;
    while (words >> word)
    {
      if (!lineStart && column + 1 + word.size() > width)
      {
        out << "\n";
        column = 0;
        lineStart = true;
      }
      if (lineStart)
      {
        out << std::string(nameWidth - column, ' ');
        column = nameWidth;
      }
      else
      {
        out << ' ';
        ++column;
      }
      out << word;
      column += word.size();
      lineStart = false;
    }
    out << "\n";
  }
  out << "\nCOLOR is a name (white, black, steelblue, ...), #rrggbb, or r,g,b in 0 to 1.\n"
         "Distances are in scene sizes, the largest input's bounding-box diagonal, unless\n"
         "--world-units is given. Errors print one line, \"toon-render: error: ...\", and exit\n"
         "with 1 (2 for a bad command line); no partial picture is left behind.\n";
  return out.str();
}
}
