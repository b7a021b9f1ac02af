#include "ToonRenderOptions.h"

#include "ToonRenderColorMaps.h"
#include "ToonRenderError.h"
#include "ToonRenderLoader.h"

#include "vtkDistanceBinnedToonPainter.h"
#include "vtkNamedColors.h"
#include "vtkNew.h"
#include "vtkToonDistanceMapping.h"
#include "vtkToonOutlineActor.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iomanip>
#include <sstream>

namespace toonrender
{
namespace
{
/// One command-line option: how it is written, what it does, how it is read, its default.
struct Spec
{
  const char* Long;
  const char* Short; // nullptr: none
  const char* Value; // nullptr: a flag without a value
  const char* Group;
  std::string Help;
  std::function<void(Options&, const std::string&)> Apply;
  std::function<std::string(const Options&)> Default; // nullptr: none shown
};

std::string Lower(std::string text)
{
  std::transform(text.begin(),
    text.end(),
    text.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string Show(double value)
{
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string Show(const Options::Vector& v)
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

Options::Vector ParseVector(const std::string& option, const std::string& text)
{
  Options::Vector v;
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

void ParseSize(const std::string& option, const std::string& text, Options& options)
{
  const std::string lower = Lower(text);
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
  options.Width = static_cast<int>(sides[0]);
  options.Height = static_cast<int>(sides[1]);
}

std::string OneOf(const std::string& option,
  const std::string& text,
  const std::vector<std::string>& choices)
{
  const std::string lower = Lower(text);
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

const std::vector<Spec>& Specs()
{
  using O = Options;
  using S = const std::string&;
  static const std::string bandLimits =
    std::to_string(vtkDistanceBinnedToonPainter::MinimumBandCount) + " to " +
    std::to_string(vtkDistanceBinnedToonPainter::MaximumBandCount);
  static const double lowestWidth = vtkToonOutlineActor::LowestWidth;
  static const double highestWidth = vtkToonOutlineActor::HighestWidth;
  static const std::string widthLimits = Show(lowestWidth) + " to " + Show(highestWidth);
  static const std::vector<Spec> specs = {
    // Output
    { "--output",
      "-o",
      "PATH",
      "Output",
      "the PNG file to write, through a temporary file in its folder (which must exist); "
      "with --interactive it is written only when given",
      [](O& o, S v)
      {
        o.Output = v;
        o.OutputGiven = true;
      },
      [](const O& o) { return o.Output; } },
    { "--size",
      nullptr,
      "WxH",
      "Output",
      "image width and height in pixels, each 1 to " + std::to_string(MaximumImageSide),
      [](O& o, S v) { ParseSize("--size", v, o); },
      [](const O& o) { return std::to_string(o.Width) + "x" + std::to_string(o.Height); } },
    { "--report",
      nullptr,
      "FORMAT",
      "Output",
      "json: print every actor's file, distance, band count and line width on stdout; none",
      [](O& o, S v) {
        o.ReportJson = OneOf("--report", v, { "json", "none" }) == "json";
      },
      [](const O& o) { return o.ReportJson ? "json" : "none"; } },
    { "--interactive",
      nullptr,
      nullptr,
      "Output",
      "open a window (needs a display); drag to turn the camera, bands and lines follow the "
      "distance; q closes it",
      [](O& o, S) { o.Interactive = true; },
      [](const O& o) { return o.Interactive ? "on" : "off"; } },
    { "--verbose",
      "-v",
      nullptr,
      "Output",
      "also print VTK's warnings on stderr",
      [](O& o, S) { o.Verbose = true; },
      [](const O& o) { return o.Verbose ? "on" : "off"; } },
    { "--help",
      "-h",
      nullptr,
      "Output",
      "print this help and exit",
      [](O& o, S) { o.Help = true; },
      nullptr },
    // Camera
    { "--azimuth",
      nullptr,
      "DEG",
      "Camera",
      "turn the camera about the view-up axis",
      [](O& o, S v) { o.Azimuth = ParseNumber("--azimuth", v); },
      [](const O& o) { return Show(o.Azimuth); } },
    { "--elevation",
      nullptr,
      "DEG",
      "Camera",
      "raise the camera over the scene, between -89 and 89",
      [](O& o, S v) { o.Elevation = ParseNumber("--elevation", v, -89.0, 89.0, "-89 to 89"); },
      [](const O& o) { return Show(o.Elevation); } },
    { "--zoom",
      nullptr,
      "F",
      "Camera",
      "magnify the view by F (less than 1: zoom out)",
      [](O& o, S v) { o.Zoom = ParsePositive("--zoom", v); },
      [](const O& o) { return Show(o.Zoom); } },
    { "--position",
      nullptr,
      "X,Y,Z",
      "Camera",
      "camera position in world units; with --focal-point it replaces the automatic framing, "
      "and --azimuth and --elevation then turn the camera around the focal point",
      [](O& o, S v)
      {
        o.Position = ParseVector("--position", v);
        o.HasPosition = true;
      },
      [](const O&) { return "frame the scene"; } },
    { "--focal-point",
      nullptr,
      "X,Y,Z",
      "Camera",
      "the point the camera looks at",
      [](O& o, S v)
      {
        o.FocalPoint = ParseVector("--focal-point", v);
        o.HasFocalPoint = true;
      },
      [](const O&) { return "the centre of the scene"; } },
    { "--view-up",
      nullptr,
      "X,Y,Z",
      "Camera",
      "the direction that is up in the picture",
      [](O& o, S v) { o.ViewUp = ParseVector("--view-up", v); },
      [](const O& o) { return Show(o.ViewUp); } },
    // Layout
    { "--depth-step",
      nullptr,
      "F",
      "Several inputs",
      "each input after the first is placed F scene sizes further along the view direction",
      [](O& o, S v) { o.DepthStep = ParseNumber("--depth-step", v, 0.0, 1e6, "0 or more"); },
      [](const O& o) { return Show(o.DepthStep); } },
    { "--side-step",
      nullptr,
      "F",
      "Several inputs",
      "... and F scene sizes further right",
      [](O& o, S v) { o.SideStep = ParseNumber("--side-step", v); },
      [](const O& o) { return Show(o.SideStep); } },
    { "--keep-sizes",
      nullptr,
      nullptr,
      "Several inputs",
      "keep each input at its own size, instead of scaling each to the size of the largest",
      [](O& o, S) { o.KeepSizes = true; },
      [](const O& o) { return o.KeepSizes ? "on" : "off"; } },
    // Look
    { "--background",
      nullptr,
      "COLOR",
      "Look",
      "background colour: a name (white, black, lightgrey, ...), #rrggbb, or r,g,b in 0 to 1",
      [](O& o, S v)
      {
        ParseColor("--background", v);
        o.Background = v;
      },
      [](const O& o) { return o.Background; } },
    { "--color",
      nullptr,
      "COLOR",
      "Look",
      "the surface colour when not colouring by an array",
      [](O& o, S v)
      {
        ParseColor("--color", v);
        o.Color = v;
      },
      [](const O& o) { return o.Color; } },
    { "--color-by",
      nullptr,
      "[point:|cell:]NAME",
      "Look",
      "colour by a data array through --colormap (vectors by their magnitude); NAME alone "
      "looks in the point arrays first, then in the cell arrays; 3- or 4-component unsigned "
      "char arrays are shown as colours",
      [](O& o, S v)
      {
        const auto colon = v.find(':');
        const std::string prefix = colon == std::string::npos ? "" : Lower(v.substr(0, colon));
        if (prefix == "point" || prefix == "cell")
        {
          o.ColorByAssociation = prefix;
          o.ColorBy = v.substr(colon + 1);
        }
        else
        {
          o.ColorByAssociation.clear();
          o.ColorBy = v;
        }
        if (o.ColorBy.empty())
        {
          throw Error(Bad("--color-by", v, "names no array"), Error::Usage);
        }
      },
      [](const O&) { return "none (the solid --color)"; } },
    { "--colormap",
      nullptr,
      "NAME",
      "Look",
      "the colour map of --color-by: " + Join(ColorMapNames()),
      [](O& o, S v) { o.ColorMap = OneOf("--colormap", v, ColorMapNames()); },
      [](const O& o) { return o.ColorMap; } },
    { "--plain",
      nullptr,
      nullptr,
      "Look",
      "ordinary VTK shading, no bands and no outline, to compare against",
      [](O& o, S) { o.Plain = true; },
      [](const O& o) { return o.Plain ? "on" : "off"; } },
    // Bands
    { "--band-mapping",
      nullptr,
      "MODE",
      "Bands",
      "how distance d sets the band count: kd (K / d), linear (--max-bands at --near to "
      "--min-bands at --far) or log (the same on a log scale)",
      [](O& o, S v) {
        o.BandMapping = OneOf("--band-mapping", v, { "kd", "linear", "log" });
      },
      [](const O& o) { return o.BandMapping; } },
    { "--k",
      nullptr,
      "K",
      "Bands",
      "K of K / d: the band count at distance 1",
      [](O& o, S v) { o.K = ParsePositive("--k", v); },
      [](const O& o) { return Show(o.K); } },
    { "--near",
      nullptr,
      "D",
      "Bands",
      "where linear and log give --max-bands",
      [](O& o, S v) { o.Near = ParsePositive("--near", v); },
      [](const O& o) { return Show(o.Near); } },
    { "--far",
      nullptr,
      "D",
      "Bands",
      "where linear and log give --min-bands",
      [](O& o, S v) { o.Far = ParsePositive("--far", v); },
      [](const O& o) { return Show(o.Far); } },
    { "--min-bands",
      nullptr,
      "N",
      "Bands",
      "the fewest bands, " + bandLimits,
      [](O& o, S v)
      {
        o.MinBands = ParseInteger("--min-bands",
          v,
          vtkDistanceBinnedToonPainter::MinimumBandCount,
          vtkDistanceBinnedToonPainter::MaximumBandCount);
      },
      [](const O& o) { return std::to_string(o.MinBands); } },
    { "--max-bands",
      nullptr,
      "N",
      "Bands",
      "the most bands, " + bandLimits,
      [](O& o, S v)
      {
        o.MaxBands = ParseInteger("--max-bands",
          v,
          vtkDistanceBinnedToonPainter::MinimumBandCount,
          vtkDistanceBinnedToonPainter::MaximumBandCount);
      },
      [](const O& o) { return std::to_string(o.MaxBands); } },
    { "--bands",
      nullptr,
      "N",
      "Bands",
      "this band count for every actor, whatever its distance, " + bandLimits,
      [](O& o, S v)
      {
        o.Bands = ParseInteger("--bands",
          v,
          vtkDistanceBinnedToonPainter::MinimumBandCount,
          vtkDistanceBinnedToonPainter::MaximumBandCount);
      },
      [](const O&) { return "from the distance"; } },
    { "--world-units",
      nullptr,
      nullptr,
      "Bands",
      "--k, --near, --far and --width-k are in world units, not in scene sizes (the largest "
      "input's bounding-box diagonal)",
      [](O& o, S) { o.WorldUnits = true; },
      [](const O& o) { return o.WorldUnits ? "on" : "off"; } },
    // Outline
    { "--outline",
      nullptr,
      "KIND",
      "Outline",
      "silhouette (edges where the surface turns away), hull (an inverted, grown copy behind "
      "the surface) or none",
      [](O& o, S v) {
        o.Outline = OneOf("--outline", v, { "silhouette", "hull", "none" });
      },
      [](const O& o) { return o.Outline; } },
    { "--width-k",
      nullptr,
      "K",
      "Outline",
      "K of the line width's K / d, in pixels at distance 1 (linear and log use --near and "
      "--far, as the bands do)",
      [](O& o, S v) { o.WidthK = ParsePositive("--width-k", v); },
      [](const O& o) { return Show(o.WidthK); } },
    { "--min-width",
      nullptr,
      "PX",
      "Outline",
      "the thinnest line, in pixels, " + widthLimits,
      [](O& o, S v)
      { o.MinWidth = ParseNumber("--min-width", v, lowestWidth, highestWidth, widthLimits); },
      [](const O& o) { return Show(o.MinWidth); } },
    { "--max-width",
      nullptr,
      "PX",
      "Outline",
      "the thickest line, in pixels, " + widthLimits,
      [](O& o, S v)
      { o.MaxWidth = ParseNumber("--max-width", v, lowestWidth, highestWidth, widthLimits); },
      [](const O& o) { return Show(o.MaxWidth); } },
    { "--outline-color",
      nullptr,
      "COLOR",
      "Outline",
      "the colour of the outline",
      [](O& o, S v)
      {
        ParseColor("--outline-color", v);
        o.OutlineColor = v;
      },
      [](const O& o) { return o.OutlineColor; } },
  };
  return specs;
}

const Spec* Find(const std::string& name)
{
  for (const auto& spec : Specs())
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
  const std::string extension =
    Lower(o.Output.size() >= 4 ? o.Output.substr(o.Output.size() - 4) : "");
  if (extension != ".png")
  {
    throw Error(
      "--output " + Quote(o.Output) + ": toon-render writes PNG files, the name must end in .png",
      Error::Usage);
  }
}
}

//------------------------------------------------------------------------------
Options::Vector ParseColor(const std::string& option, const std::string& text)
{
  Options::Vector rgb;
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
  if (text.empty() || !names->ColorExists(Lower(text)))
  {
    throw Error(Bad(option, text, "not a colour name, #rrggbb or r,g,b"), Error::Usage);
  }
  names->GetColor(Lower(text), rgb[0], rgb[1], rgb[2]);
  return rgb;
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
    const Spec* spec = Find(arg);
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
  for (const auto& spec : Specs())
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
