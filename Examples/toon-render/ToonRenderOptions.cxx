// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ToonRenderOptions.h"
#include <vtksys/SystemTools.hxx>

#include "ToonRenderColorMaps.h"
#include "ToonRenderError.h"
#include "ToonRenderLoader.h"
#include "ToonRenderOptionValues.h"

#include "vtkDistanceBinnedToonPainter.h"
#include "vtkToonOutlineActor.h"

#include <CLI/CLI.hpp>

#include <cctype>
#include <sstream>

namespace toonrender
{
namespace
{
// --help: names in a 32-column field, the help text wrapped at 100 columns.
constexpr std::size_t NameWidth = 32;
constexpr std::size_t HelpWidth = 100;

/// Wraps text into lines of at most `width` characters.
std::string Wrap(const std::string& text, std::size_t width)
{
  std::istringstream words(text);
  std::string word, out;
  std::size_t column = 0;
  while (words >> word)
  {
    if (column > 0 && column + 1 + word.size() > width)
    {
      out += "\n";
      column = 0;
    }
    else if (column > 0)
    {
      out += " ";
      ++column;
    }
    out += word;
    column += word.size();
  }
  return out;
}

bool IsFlag(const CLI::Option* option)
{
  return option->get_expected_max() == 0;
}

/// toon-render's --help: "--size WxH   what it does (default: 800x480)", wrapped.
class HelpFormatter : public CLI::Formatter
{
public:
  HelpFormatter() { this->column_width(NameWidth); }

  // The usage line comes first, in the description.
  std::string make_usage(const CLI::App*, std::string) const override { return ""; }
  std::string make_positionals(const CLI::App*) const override { return ""; }
  std::string make_group(std::string group, bool positional,
    std::vector<const CLI::Option*> options) const override
  {
    return CLI::Formatter::make_group(group, positional, options).substr(1); // no blank line
  }
  std::string make_option_opts(const CLI::Option* option) const override
  {
    return IsFlag(option) ? "" : " " + option->get_type_name();
  }
  std::string make_option_desc(const CLI::Option* option) const override
  {
    std::string help = option->get_description();
    if (IsFlag(option))
    {
      help += option->get_name() == "--help" ? "" : " (default: off)";
    }
    else if (!option->get_default_str().empty())
    {
      help += " (default: " + option->get_default_str() + ")";
    }
    return Wrap(help, HelpWidth - NameWidth);
  }
};

/// Declares every option of toon-render on `app`, in the order --help lists them, each
/// reading its value into `o` and showing o's value as its default.
void Declare(CLI::App& app, Options& o)
{
  const std::string bandLimits = std::to_string(vtkDistanceBinnedToonPainter::MinimumBandCount) +
    " to " + std::to_string(vtkDistanceBinnedToonPainter::MaximumBandCount);
  const auto bandCount = WholeNumber(
    vtkDistanceBinnedToonPainter::MinimumBandCount, vtkDistanceBinnedToonPainter::MaximumBandCount);
  const double lowestWidth = vtkToonOutlineActor::LowestWidth;
  const double highestWidth = vtkToonOutlineActor::HighestWidth;
  const std::string widthLimits = Show(lowestWidth) + " to " + Show(highestWidth);
  // A value option, typed by its target; --help shows the target's value as its default.
  const auto value = [&app](const std::string& name, auto& target, const std::string& type,
                       const std::string& help, const CLI::Validator& check)
  {
    return app.add_option(name, target, help)
      ->type_name(type)
      ->check(check)
      ->capture_default_str();
  };
  // An option whose text is read by `read` into o once checked.
  const auto text = [&app](const std::string& name, const std::string& type,
                      const std::string& help, const CLI::Validator& check,
                      std::function<void(const std::string&)> read)
  { return app.add_option_function<std::string>(name, read, help)->type_name(type)->check(check); };

  app.add_option("files", o.Inputs, "the files to render, near to far")
    ->type_name("FILE")
    ->run_callback_for_default(false) // no files="" in --write-config for no files
    ->group("");

  std::string group = "Output";
  app.add_option("-o,--output", o.Output,
    "the PNG file to write, through a temporary file in its folder (which must exist); with "
    "--interactive it is written only when given; with --frames, a name holding the frame "
    "number (frame-%04d.png) or an .ogv movie")
    ->type_name("PATH")
    ->capture_default_str()
    ->group(group);
  text("--size", "WxH",
    "image width and height in pixels, each 1 to " + std::to_string(MaximumImageSide),
    ImageSize(), [&o](const std::string& v) { ReadImageSize(v, o.Width, o.Height); })
    ->default_str(std::to_string(o.Width) + "x" + std::to_string(o.Height))
    ->group(group);
  text("--report", "FORMAT",
    "json: print every actor's file, distance, band count and line width on stdout "
    "(for every frame with --frames); none",
    Choice({ "json", "none" }), [&o](const std::string& v) { o.ReportJson = v == "json"; })
    ->default_str(o.ReportJson ? "json" : "none")
    ->group(group);
  app.add_flag("--interactive", o.Interactive,
       "open a window (needs a display); drag to turn the camera, bands and lines follow the "
       "distance; q closes it")
    ->group(group);
  app.add_flag("-v,--verbose", o.Verbose, "also print VTK's warnings on stderr")->group(group);
  app.set_help_flag("-h,--help", "print this help and exit")->group(group);

  group = "Option files";
  app.set_config("--config", "", "read options from FILE (TOML or INI, as --write-config "
                                 "writes it); the command line wins over the file")
    ->type_name("FILE")
    ->group(group);
  app.add_option("--write-config", o.WriteConfig,
       "write the options in effect to FILE (TOML), with the picture, to make it again with "
       "--config FILE")
    ->type_name("FILE")
    ->configurable(false)
    ->group(group);

  group = "Camera";
  value("--azimuth", o.Azimuth, "DEG", "turn the camera about the view-up axis", Number())
    ->group(group);
  value("--elevation", o.Elevation, "DEG", "raise the camera over the scene, between -89 and 89",
    Number(-89.0, 89.0, "-89 to 89"))
    ->group(group);
  value("--zoom", o.Zoom, "F", "magnify the view by F (less than 1: zoom out)", Positive())
    ->group(group);
  text("--position", "X,Y,Z",
    "camera position in world units; with --focal-point it replaces the automatic framing, "
    "and --azimuth and --elevation then turn the camera around the focal point "
    "(default: frame the scene)",
    Triple(),
    [&o](const std::string& v)
    {
      o.Position = ReadTriple(v);
      o.HasPosition = true;
    })
    ->group(group);
  text("--focal-point", "X,Y,Z", "the point the camera looks at (default: the centre of the scene)",
    Triple(),
    [&o](const std::string& v)
    {
      o.FocalPoint = ReadTriple(v);
      o.HasFocalPoint = true;
    })
    ->group(group);
  text("--view-up", "X,Y,Z", "the direction that is up in the picture", Triple(),
    [&o](const std::string& v) { o.ViewUp = ReadTriple(v); })
    ->default_str(Show(o.ViewUp))
    ->group(group);

  group = "Camera path";
  value("--frames", o.Frames, "N",
    "render N pictures, the camera moving along --orbit and --dolly from the first to the "
    "last, 1 to " + std::to_string(MaximumFrames),
    WholeNumber(1, MaximumFrames))
    ->group(group);
  value("--orbit", o.Orbit, "DEG",
    "turn the camera by DEG about the view-up axis through the focal point, over the frames",
    Number())
    ->group(group);
  text("--dolly", "FROM,TO",
    "move the camera along its view direction from FROM to TO scene sizes from the focal "
    "point, over the frames (default: stay where the framing puts it)",
    PositivePair(),
    [&o](const std::string& v)
    {
      o.Dolly = ReadPair(v);
      o.HasDolly = true;
    })
    ->group(group);
  app.add_flag("--dolly-zoom", o.DollyZoom,
       "with --dolly, widen and narrow the view so that the focal plane keeps the size the "
       "framing gives it: only the distance, and so the bands and lines, change")
    ->group(group);
  app.add_flag("--smooth-transitions", o.SmoothTransitions,
       "blend between neighbouring band counts as the distance changes, instead of changing "
       "the band count at once")
    ->group(group);

  group = "Several inputs";
  value("--depth-step", o.DepthStep, "F",
    "each input after the first is placed F scene sizes further along the view direction",
    Number(0.0, 1e6, "0 or more"))
    ->group(group);
  value("--side-step", o.SideStep, "F",
    "... and to the right of the one before: 1 puts them side by side, just touching; more "
    "leaves a gap, less overlaps them, 0 lines them up behind each other",
    Number())
    ->group(group);
  app.add_flag("--keep-sizes", o.KeepSizes,
       "keep each input at its own size, instead of scaling each to the size of the largest")
    ->group(group);

  group = "Look";
  value("--background", o.Background, "COLOR",
    "background colour: a name (white, black, lightgrey, ...), #rrggbb, or r,g,b in 0 to 1",
    Color())
    ->group(group);
  value("--color", o.Color, "COLOR", "the surface colour when not colouring by an array", Color())
    ->group(group);
  text("--color-by", "[point:|cell:]NAME",
    "colour by a data array through --colormap (vectors by their magnitude); NAME alone looks "
    "in the point arrays first, then in the cell arrays; 3- or 4-component unsigned char "
    "arrays are shown as colours (default: none, the solid --color)",
    CLI::Validator(
      [](std::string& v)
      {
        const auto colon = v.find(':');
        const std::string prefix =
          colon == std::string::npos ? "" : vtksys::SystemTools::LowerCase(v.substr(0, colon));
        const bool named = prefix == "point" || prefix == "cell" ? colon + 1 < v.size() : !v.empty();
        return named ? std::string() : Quote(v) + ": names no array";
      },
      ""),
    [&o](const std::string& v)
    {
      const auto colon = v.find(':');
      const std::string prefix =
        colon == std::string::npos ? "" : vtksys::SystemTools::LowerCase(v.substr(0, colon));
      const bool qualified = prefix == "point" || prefix == "cell";
      o.ColorByAssociation = qualified ? prefix : "";
      o.ColorBy = qualified ? v.substr(colon + 1) : v;
    })
    ->group(group);
  value("--colormap", o.ColorMap, "NAME", "the colour map of --color-by: " + Join(ColorMapNames()),
    Choice(ColorMapNames()))
    ->group(group);
  app.add_flag("--plain", o.Plain, "ordinary VTK shading, no bands and no outline, to compare against")
    ->group(group);

  group = "Bands";
  value("--band-mapping", o.BandMapping, "MODE",
    "how distance d sets the band count: kd (K / d), linear (--max-bands at --near to "
    "--min-bands at --far) or log (the same on a log scale)",
    Choice({ "kd", "linear", "log" }))
    ->group(group);
  value("--k", o.K, "K", "K of K / d: the band count at distance 1", Positive())->group(group);
  value("--near", o.Near, "D", "where linear and log give --max-bands", Positive())->group(group);
  value("--far", o.Far, "D", "where linear and log give --min-bands", Positive())->group(group);
  value("--min-bands", o.MinBands, "N", "the fewest bands, " + bandLimits, bandCount)->group(group);
  value("--max-bands", o.MaxBands, "N", "the most bands, " + bandLimits, bandCount)->group(group);
  app.add_option("--bands", o.Bands,
       "this band count for every actor, whatever its distance, " + bandLimits +
         " (default: from the distance)")
    ->type_name("N")
    ->check(bandCount)
    ->group(group);
  app.add_flag("--world-units", o.WorldUnits,
       "--k, --near, --far, --width-k and --dolly are in world units, not in scene sizes (the "
       "largest input's bounding-box diagonal)")
    ->group(group);

  group = "Outline";
  value("--outline", o.Outline, "KIND",
    "silhouette (edges where the surface turns away), hull (an inverted, grown copy behind the "
    "surface), screen (lines found in the rendered picture, where depth jumps or the surface "
    "folds, each pixel's line as wide as its own distance says) or none",
    OutlineKind())
    ->group(group);
  value("--width-k", o.WidthK, "K",
    "K of the line width's K / d, in pixels at distance 1 (linear and log use --near and "
    "--far, as the bands do)",
    Positive())
    ->group(group);
  value("--min-width", o.MinWidth, "PX", "the thinnest line, in pixels, " + widthLimits,
    Number(lowestWidth, highestWidth, widthLimits))
    ->group(group);
  value("--max-width", o.MaxWidth, "PX", "the thickest line, in pixels, " + widthLimits,
    Number(lowestWidth, highestWidth, widthLimits))
    ->group(group);
  value("--outline-color", o.OutlineColor, "COLOR", "the colour of the outline", Color())
    ->group(group);
  app.add_flag("--smooth-silhouettes", o.SmoothSilhouettes,
       "silhouettes of the smooth surface the mesh stands for, where its interpolated normal "
       "turns from the viewer, inside the triangles: smooth curves, not zig-zags along mesh "
       "edges (--outline silhouette)")
    ->group(group);
  const std::string strokeLimits = Show(vtkToonStrokeFilter::MinimumStrokeLength) + " to " +
    Show(vtkToonStrokeFilter::MaximumStrokeLength);
  value("--min-stroke", o.MinStroke, "PX",
    "silhouette, crease and border strokes (connected lines) shorter than this on the picture, "
    "in pixels, are not drawn: the dashes of small bumps on scanned meshes; 0 draws every line, " +
      strokeLimits,
    Number(vtkToonStrokeFilter::MinimumStrokeLength, vtkToonStrokeFilter::MaximumStrokeLength,
      strokeLimits))
    ->group(group);
  value("--silhouette-extractor", o.SilhouetteExtractor, "WHERE",
    "where --outline silhouette chooses its lines: cpu (on the host, for each camera) or gpu (in "
    "the vertex shader, every edge uploaded once: a camera move costs the host nothing; mesh "
    "edges only, every stroke drawn: no --smooth-silhouettes, --min-stroke does not apply)",
    Choice({ "cpu", "gpu" }))
    ->group(group);
}

/// One line naming the option for a CLI11 parse error.
std::string Describe(const CLI::ParseError& e, const CLI::App& app)
{
  const std::string what = e.what();
  const std::string name = what.substr(0, what.find(':'));
  if (dynamic_cast<const CLI::ValidationError*>(&e))
  {
    // "--bands: 'many': not a whole number", the checks' message after CLI11's name.
    return name + " " + what.substr(std::min(what.size(), name.size() + 2));
  }
  const CLI::Option* option = app.get_option_no_throw(name);
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) && option)
  {
    return option->get_type_size() == 0 ? name + " takes no value"
                                         : name + " needs a value (" + option->get_type_name() + ")";
  }
  if (dynamic_cast<const CLI::ConfigError*>(&e) || dynamic_cast<const CLI::ConversionError*>(&e))
  {
    const std::string file = app.get_config_ptr()->as<std::string>();
    const std::string unknown = "INI was not able to parse "; // CLI11's words for a stray key
    return "--config " + Quote(file) + ": " +
      (what.rfind(unknown, 0) == 0
          ? "unknown option " + Quote(what.substr(unknown.size())) + " (toon-render --help lists them)"
          : what);
  }
  return what;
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
  if (o.SmoothSilhouettes && o.Outline != "silhouette")
  {
    throw Error("--smooth-silhouettes draws silhouette lines: it needs --outline silhouette, not " +
        o.Outline,
      Error::Usage);
  }
  if (o.SmoothSilhouettes && o.SilhouetteExtractor == "gpu")
  {
    throw Error("--smooth-silhouettes are found on the host: it needs --silhouette-extractor cpu, "
                "not gpu",
      Error::Usage);
  }
  if (o.BandMapping != "kd" && o.Far <= o.Near)
  {
    throw Error("--far " + Show(o.Far) + " must be larger than --near " + Show(o.Near) +
        " for --band-mapping " + o.BandMapping,
      Error::Usage);
  }
  if (o.Frames == 1 && (o.Orbit != 0.0 || o.HasDolly))
  {
    throw Error(std::string(o.HasDolly ? "--dolly" : "--orbit") +
        " moves the camera over several frames: give --frames 2 or more",
      Error::Usage);
  }
  if (o.DollyZoom && !o.HasDolly)
  {
    throw Error("--dolly-zoom changes the view along a --dolly: give --dolly too", Error::Usage);
  }
  if (o.Interactive && o.Frames > 1)
  {
    throw Error("--interactive shows one picture: it takes no --frames", Error::Usage);
  }
  const std::string lower = vtksys::SystemTools::LowerCase(o.Output);
  const auto endsWith = [&lower](const std::string& end)
  { return lower.size() >= end.size() && lower.compare(lower.size() - end.size(), end.size(), end) == 0; };
  const std::string output = "--output " + Quote(o.Output);
  if (endsWith(".ogv"))
  {
    if (o.Interactive)
    {
      throw Error(output + ": --interactive writes a PNG, not a movie", Error::Usage);
    }
  }
  else if (!endsWith(".png"))
  {
    throw Error(output + ": toon-render writes PNG files or .ogv movies, the name must end in "
                         ".png or .ogv",
      Error::Usage);
  }
  else if (o.Frames > 1 && !IsFramePattern(o.Output))
  {
    throw Error(output + ": " + std::to_string(o.Frames) +
        " frames need a frame number in the name, as in frame-%04d.png, or an .ogv movie",
      Error::Usage);
  }
}
}

//------------------------------------------------------------------------------
bool IsFramePattern(const std::string& path)
{
  // One %d or %0Nd, and no other %.
  const auto percent = path.find('%');
  if (percent == std::string::npos || path.find('%', percent + 1) != std::string::npos)
  {
    return false;
  }
  std::size_t i = percent + 1;
  if (i < path.size() && path[i] == '0')
  {
    ++i;
    while (i < path.size() && std::isdigit(static_cast<unsigned char>(path[i])))
    {
      ++i;
    }
  }
  return i < path.size() && path[i] == 'd';
}

namespace
{
/// The largest option file read: options, not data.
constexpr unsigned long MaximumConfigBytes = 1 << 20;

/**
 * Every --config FILE of the command line names a regular file of at most
 * MaximumConfigBytes, before CLI11 reads it: a device, a FIFO or a huge file would make the
 * read block or run out of memory.
 */
void CheckConfigFiles(int argc, char* argv[])
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    if (argument == "--")
    {
      return;
    }
    std::string file;
    if (argument == "--config" && i + 1 < argc)
    {
      file = argv[i + 1];
    }
    else if (argument.rfind("--config=", 0) == 0)
    {
      file = argument.substr(9);
    }
    else
    {
      continue;
    }
    vtksys::SystemTools::Stat_t status;
    if (vtksys::SystemTools::Stat(file, &status) != 0)
    {
      continue; // missing: CLI11's own error says so
    }
    if (!S_ISREG(status.st_mode))
    {
      throw Error("--config " + Quote(file) + ": not a regular file");
    }
    if (static_cast<unsigned long>(status.st_size) > MaximumConfigBytes)
    {
      throw Error("--config " + Quote(file) + ": larger than an option file can be (" +
        std::to_string(MaximumConfigBytes) + " bytes)");
    }
  }
}
}

//------------------------------------------------------------------------------
Options ParseOptions(int argc, char* argv[])
{
  CheckConfigFiles(argc, argv);
  Options options;
  CLI::App app("toon-render's options: toon-render --config FILE reads them");
  Declare(app, options);
  // CLI11 2.1 cuts a value at its comment character even inside quotes (color="#f28c38"), so
  // the files are read with ';' as that character; lines starting with '#' are still
  // comments. They are written with '#', on lines of their own.
  auto reading = std::make_shared<CLI::ConfigTOML>();
  reading->comment(';');
  app.config_formatter(reading);
  app.allow_extras();
  app.allow_config_extras(CLI::config_extras_mode::error);
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::CallForHelp&)
  {
    options.Help = true;
    return options;
  }
  catch (const CLI::FileError&)
  {
    const std::string file = app.get_config_ptr()->as<std::string>();
    throw Error("--config " + Quote(file) + ": cannot read the file (missing or unreadable)");
  }
  catch (const CLI::ParseError& e)
  {
    throw Error(Describe(e, app), Error::Usage);
  }
  for (const auto& extra : app.remaining())
  {
    throw Error("unknown option " + Quote(extra.substr(0, extra.find('='))) +
        " (toon-render --help lists them)",
      Error::Usage);
  }
  options.OutputGiven = app.get_option("--output")->count() > 0;
  CheckTogether(options);
  if (!options.WriteConfig.empty())
  {
    app.config_formatter(std::make_shared<CLI::ConfigTOML>());
    options.Settings = app.config_to_str(true, true);
  }
  return options;
}

//------------------------------------------------------------------------------
std::string HelpText()
{
  Options defaults;
  CLI::App app;
  Declare(app, defaults);
  app.formatter(std::make_shared<HelpFormatter>());
  std::string files;
  for (const auto& format : FileFormats())
  {
    files += std::string(" ") + format.Extension;
  }
  app.description(
    "Usage: toon-render [options] [FILE ...]\n"
    "\n"
    "Renders each FILE cel shaded, with outlines, into a PNG picture. The band count and\n"
    "the line width of each object come from its distance to the camera: several FILEs\n"
    "are placed at increasing depth, so the near ones get more bands and thicker lines.\n"
    "With no FILE, renders the built-in scene: the Utah teapot near and far. With --frames,\n"
    "renders the camera moving (--orbit, --dolly) into numbered PNGs or an .ogv movie.\n"
    "\n"
    "Files:" +
    files + "\n");
  app.footer(
    "COLOR is a name (white, black, steelblue, ...), #rrggbb, or r,g,b in 0 to 1.\n"
    "Distances are in scene sizes, the largest input's bounding-box diagonal, unless\n"
    "--world-units is given. Errors print one line, \"toon-render: error: ...\", and exit\n"
    "with 1 (2 for a bad command line); no partial picture is left behind.");
  return app.help();
}
}
