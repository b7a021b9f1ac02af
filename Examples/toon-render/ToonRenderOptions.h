// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * toonrender::Options: everything toon-render's command line can set, with its defaults, and
 * ParseOptions(), which fills it (through CLI11) or throws a toonrender::Error (exit code
 * Usage) naming the option and the value it could not use. HelpText() is made from the same
 * declarations as the parser, so --help lists every option, each with its default.
 */
#ifndef ToonRenderOptions_h
#define ToonRenderOptions_h

#include "vtkToonStrokeFilter.h" // For vtkToonStrokeFilter::CleanStrokeLength

#include <array>
#include <string>
#include <vector>

namespace toonrender
{
/// The most frames one run renders.
constexpr int MaximumFrames = 100000;

/// The largest image side toon-render renders: what an offscreen framebuffer holds on common
/// OpenGL implementations (GL_MAX_RENDERBUFFER_SIZE is 16384 on llvmpipe and most GPUs).
constexpr int MaximumImageSide = 16384;

struct Options
{
  using Vector = std::array<double, 3>;

  /// Files to render, in order from near to far. Empty: the built-in scene.
  std::vector<std::string> Inputs;

  // Output. With several frames, Output holds a frame number (frame-%04d.png) or ends in
  // .ogv (a Theora movie).
  std::string Output = "toon.png";
  bool OutputGiven = false;
  int Width = 800;
  int Height = 480;
  bool ReportJson = false;
  bool Interactive = false;
  bool Verbose = false;
  bool Help = false;

  // Option files: WriteConfig is the file --write-config names, Settings the options in
  // effect as CLI11 writes them (TOML), to be written there.
  std::string WriteConfig;
  std::string Settings;

  // Camera. Without Position and FocalPoint the camera frames the scene, looking down -z with
  // +y up, turned by Azimuth and Elevation (degrees).
  double Azimuth = 0.0;
  double Elevation = 15.0;
  double Zoom = 1.0;
  bool HasPosition = false;
  bool HasFocalPoint = false;
  Vector Position = { 0.0, 0.0, 1.0 };
  Vector FocalPoint = { 0.0, 0.0, 0.0 };
  Vector ViewUp = { 0.0, 1.0, 0.0 };

  // Camera path (ToonRenderCameraPath.h): Frames pictures, the camera turned by Orbit degrees
  // about the view-up axis and moved from Dolly[0] to Dolly[1] distance units from the focal
  // point, from the first frame to the last.
  int Frames = 1;
  double Orbit = 0.0;
  bool HasDolly = false;
  std::array<double, 2> Dolly = { 1.0, 5.0 };
  bool DollyZoom = false; // the view angle keeps the focal plane's size on the picture

  // Layout of several inputs: each one DepthStep scene sizes further along the view direction
  // than the one before, and to its right: SideStep 1 puts them side by side on the picture,
  // just touching.
  double DepthStep = 3.0;
  double SideStep = 1.0;
  bool KeepSizes = false; // else each input is scaled to the size of the largest

  // Look
  std::string Background = "white";
  std::string Color = "#f28c38";
  std::string ColorBy;
  std::string ColorByAssociation; // "", "point" or "cell"
  std::string ColorMap = "viridis";
  bool Plain = false;

  // Bands. Distances are in scene sizes (the largest input's bounding-box diagonal) unless
  // WorldUnits is on.
  std::string BandMapping = "kd"; // kd, linear or log
  double K = 10.5;
  double Near = 1.5;
  double Far = 4.5;
  int MinBands = 2;
  int MaxBands = 8;
  int Bands = 0; // > 0: this band count for every actor
  bool WorldUnits = false;
  bool SmoothTransitions = false; // blend band counts instead of rounding them

  // Outline
  std::string Outline = "silhouette"; // silhouette, hull or none
  double WidthK = 5.0;
  double MinWidth = 1.0;
  double MaxWidth = 4.0;
  std::string OutlineColor = "black";
  bool SmoothSilhouettes = false; // silhouettes of the smooth surface, not along mesh edges
  double MinStroke = vtkToonStrokeFilter::CleanStrokeLength; // pixels; shorter strokes dropped
  std::string SilhouetteExtractor = "cpu"; // cpu or gpu: where silhouette lines are chosen
};

/**
 * Reads argv[1..argc-1], and the option file --config names. Options may be written "--size
 * 640x480" or "--size=640x480"; "--" ends the options; given twice, the last one counts; the
 * command line wins over the file. Throws toonrender::Error(..., Error::Usage) for an unknown
 * option, a missing value, a value out of range or options that contradict each other, and
 * toonrender::Error(..., Error::Failure) for an option file that cannot be read.
 */
Options ParseOptions(int argc, char* argv[]);

/// Whether an output name holds one frame number, %d or %0Nd (frame-%04d.png).
bool IsFramePattern(const std::string& path);

/// The --help text: usage, every option with its value, meaning and default, the formats.
std::string HelpText();
}

#endif
