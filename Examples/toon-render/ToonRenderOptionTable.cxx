// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ToonRenderOptionTable.h"
#include <vtksys/SystemTools.hxx>

#include "ToonRenderColorMaps.h"
#include "ToonRenderError.h"
#include "ToonRenderOptionValues.h"
#include "ToonRenderOptions.h"

#include "vtkDistanceBinnedToonPainter.h"
#include "vtkToonOutlineActor.h"

namespace toonrender
{
//------------------------------------------------------------------------------
const std::vector<OptionSpec>& OptionTable()
{
  using O = Options;
  using S = const std::string&;
  static const std::string bandLimits =
    std::to_string(vtkDistanceBinnedToonPainter::MinimumBandCount) + " to " +
    std::to_string(vtkDistanceBinnedToonPainter::MaximumBandCount);
  static const double lowestWidth = vtkToonOutlineActor::LowestWidth;
  static const double highestWidth = vtkToonOutlineActor::HighestWidth;
  static const std::string widthLimits = Show(lowestWidth) + " to " + Show(highestWidth);
  static const std::vector<OptionSpec> specs = {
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
      [](O& o, S v) { ParseSize("--size", v, o.Width, o.Height); },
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
      "... and to the right of the one before: 1 puts them side by side, just touching; "
      "more leaves a gap, less overlaps them, 0 lines them up behind each other",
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
        const std::string prefix =
          colon == std::string::npos ? "" : vtksys::SystemTools::LowerCase(v.substr(0, colon));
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
}
