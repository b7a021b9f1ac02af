// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// Runs toon-render once and checks what it did, each check printed in words.
//
//   ToonRenderTestDriver --toon-render EXE [checks] -- [toon-render arguments]
//
//   --render             the run renders: report the test skipped (exit code 125, "Skipped:
//                        <reason>") when this process cannot open an OpenGL context
//   --output PNG         the picture the run writes; removed before the run, checked after it
//   --baseline PNG       compare the picture with this baseline (vtkTesting::RegressionTest);
//                        a missing baseline fails and leaves the picture in --temp; to
//                        update a baseline, delete it, run the test, look at the picture
//                        left in --temp and copy it to Testing/Data/Baseline
//   --threshold T        vtkTesting's threshold (default 0.15)
//   --max-differing F    and the share of pixels allowed to differ (default 0.005): a pixel
//                        differs when each channel of it is more than 16 levels away from
//                        every baseline pixel within one pixel of it. vtkTesting's own metric
//                        (VTK 9.1, 9.2) ignores per-pixel differences below 105, which is
//                        more than the step between two bands, so this one is what sees a
//                        wrong band count; the neighbourhood forgives edges moved by a pixel.
//   --temp FOLDER        where vtkTesting writes the test and difference images
//   --expect-error TEXT  the run must fail: an exit code other than 0, no crash, exactly one
//                        line on stderr, starting "toon-render: error:" and containing TEXT,
//                        and no picture (nor a temporary file) left in the output folder
//   --expect-exit N      the exit code must be N
//   --check "A OP B" WORDS  a check on the --report json output: A and B are paths into it
//                        (actors.0.bands; # is an array's size: actors.#), numbers, 'strings',
//                        null, or a path plus or times a number (actors.1.bands+2,
//                        distanceUnit*1.5); OP one of == != < <= > >=
//   --stdout-has TEXT, --stderr-has TEXT   the run's output must contain TEXT
//   --frames N           the run writes N frames: --output is a name holding the frame number
//                        (frame-%04d.png, checked for frames 0 to N - 1) or an .ogv movie
//   --ffprobe EXE        probe the movie with ffprobe: movie.codec, movie.width, movie.height,
//                        movie.duration (seconds) and movie.frames (the frames it decodes)
//                        join the report, and from the file's own Ogg pages movie.packets
//                        (the Theora frames stored, see CountTheoraFrames()), movie.repeats
//                        (those stored as a repeat of the frame before) and movie.pictures
//                        (the others: what ffprobe can decode)
//   --save-report FILE   write the report, with the measurements, to FILE
//   --load-report NAME FILE  put the report another test saved under NAME, for checks that
//                        compare two runs (NAME.sequence.maxChange)
//
// Before the checks run, measurements of the picture join the report: image.coverage (the
// share of pixels that are not the background), image.width and image.height, image.corner
// (the bottom-left pixel, which the framing leaves to the background), and for each actor, inside
// its screenBox, actors.N.levels (distinct colours covering at least 12 pixels: its bands, its
// specular spot, any colour-map shades; outline and background pixels, and those within 2 pixels
// of them, where the lines blend into what lies under them, left out) and
// actors.N.outlinePixels (near-black pixels: the outline) and actors.N.outlineWidth (their
// lines' width in pixels, see MeasureLineWidth()). With --frames and numbered PNGs,
// these are measured on frame 0, and sequence.changes holds, for each frame after the first,
// the mean change from the frame before (over every pixel and channel, 0 to 255), and
// sequence.maxChange the largest of them: a band count that changes at once shows as a peak;
// sequence.maxJump is the most any change rises above the mean of its neighbours, the peak
// without the steady change that motion and a thinning line bring.
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkTesting.h"
#include "vtkToonRenderEnvironment.h"
#include "vtkUnsignedCharArray.h"
#include "vtk_jsoncpp.h"

#include "vtkToonTestUtilities.h"

#include <vtksys/Directory.hxx>
#include <vtksys/Process.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace
{
constexpr double TimeoutSeconds = 300.0;
constexpr int OutlineDarkness = 40; // r + g + b at most this: an outline pixel

struct Settings
{
  std::string ToonRender;
  bool Render = false;
  std::string Output;
  std::string Baseline;
  std::string Temp = ".";
  double Threshold = 0.15;
  double MaxDiffering = 0.005;
  bool ExpectError = false;
  std::string ErrorText;
  bool HasExpectedExit = false;
  int ExpectedExit = 0;
  std::vector<std::pair<std::string, std::string>> Checks;
  std::vector<std::string> StdoutHas, StderrHas;
  std::vector<std::string> Arguments;
  int Frames = 0; // 0: one picture
  std::string FFprobe;
  std::string SaveReport;
  std::vector<std::pair<std::string, std::string>> LoadReports;
};

struct Run
{
  bool Exited = false;
  int ExitCode = -1;
  std::string How; // why it did not exit normally
  std::string Out, Err;
};

bool Check(bool ok, const std::string& what)
{
  return toontest::Check(ok, what);
}

Run Execute(const Settings& s)
{
  std::vector<const char*> command = { s.ToonRender.c_str() };
  for (const auto& argument : s.Arguments)
  {
    command.push_back(argument.c_str());
  }
  command.push_back(nullptr);
  vtksysProcess* process = vtksysProcess_New();
  vtksysProcess_SetCommand(process, command.data());
  vtksysProcess_SetTimeout(process, TimeoutSeconds);
  vtksysProcess_Execute(process);
  Run run;
  char* data = nullptr;
  int length = 0;
  int pipe;
  while ((pipe = vtksysProcess_WaitForData(process, &data, &length, nullptr)) != 0)
  {
    (pipe == vtksysProcess_Pipe_STDOUT ? run.Out : run.Err).append(data, length);
  }
  vtksysProcess_WaitForExit(process, nullptr);
  const int state = vtksysProcess_GetState(process);
  run.Exited = state == vtksysProcess_State_Exited;
  if (run.Exited)
  {
    run.ExitCode = vtksysProcess_GetExitValue(process);
  }
  else if (state == vtksysProcess_State_Exception)
  {
    run.How = std::string("crashed: ") + vtksysProcess_GetExceptionString(process);
  }
  else if (state == vtksysProcess_State_Expired)
  {
    run.How = "ran out of time";
  }
  else
  {
    run.How = "could not be run";
  }
  vtksysProcess_Delete(process);
  return run;
}

std::vector<std::string> Lines(const std::string& text)
{
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
  {
    if (!line.empty())
    {
      lines.push_back(line);
    }
  }
  return lines;
}

/// Files in the output's folder named like toon-render's temporary ".<name>.<pid>.tmp".
std::vector<std::string> LeftoverTemporaries(const std::string& output)
{
  std::vector<std::string> found;
  std::string folder = vtksys::SystemTools::GetFilenamePath(output);
  folder = folder.empty() ? "." : folder;
  const std::string prefix = "." + vtksys::SystemTools::GetFilenameName(output) + ".";
  vtksys::Directory directory;
  if (directory.Load(folder))
  {
    for (unsigned long i = 0; i < directory.GetNumberOfFiles(); ++i)
    {
      const std::string name = directory.GetFile(i);
      if (name.compare(0, prefix.size(), prefix) == 0)
      {
        found.push_back(name);
      }
    }
  }
  return found;
}

bool IsMovie(const std::string& path)
{
  const std::string lower = vtksys::SystemTools::LowerCase(path);
  return lower.size() >= 4 && lower.compare(lower.size() - 4, 4, ".ogv") == 0;
}

/// The files the run writes: the picture, each numbered frame, or the movie.
std::vector<std::string> OutputFiles(const Settings& s)
{
  if (s.Output.empty())
  {
    return {};
  }
  if (s.Frames == 0 || IsMovie(s.Output))
  {
    return { s.Output };
  }
  std::vector<std::string> files;
  for (int frame = 0; frame < s.Frames; ++frame)
  {
    std::vector<char> name(s.Output.size() + 32);
    std::snprintf(name.data(), name.size(), s.Output.c_str(), frame);
    files.emplace_back(name.data());
  }
  return files;
}

/// Runs ffprobe on the movie and returns what it found (null when it could not read it).
Json::Value ProbeMovie(const std::string& ffprobe, const std::string& movie)
{
  const std::vector<const char*> command = { ffprobe.c_str(), "-v", "error", "-count_frames",
    "-select_streams", "v:0", "-show_entries", "stream=codec_name,width,height,nb_read_frames:format=duration",
    "-of", "json", movie.c_str(), nullptr };
  vtksysProcess* process = vtksysProcess_New();
  vtksysProcess_SetCommand(process, command.data());
  vtksysProcess_SetTimeout(process, TimeoutSeconds);
  vtksysProcess_Execute(process);
  std::string out;
  char* data = nullptr;
  int length = 0;
  int pipe;
  while ((pipe = vtksysProcess_WaitForData(process, &data, &length, nullptr)) != 0)
  {
    if (pipe == vtksysProcess_Pipe_STDOUT)
    {
      out.append(data, length);
    }
  }
  vtksysProcess_WaitForExit(process, nullptr);
  const bool ok = vtksysProcess_GetState(process) == vtksysProcess_State_Exited &&
    vtksysProcess_GetExitValue(process) == 0;
  vtksysProcess_Delete(process);
  std::cout << "ffprobe " << movie << ":\n" << out << std::endl;
  Json::Value probe, movieInfo;
  Json::CharReaderBuilder builder;
  std::istringstream in(out);
  std::string why;
  if (!ok || !Json::parseFromStream(builder, in, &probe, &why) || probe["streams"].empty())
  {
    return movieInfo;
  }
  const Json::Value& stream = probe["streams"][0];
  movieInfo["codec"] = stream["codec_name"];
  movieInfo["width"] = stream["width"];
  movieInfo["height"] = stream["height"];
  movieInfo["frames"] = std::stoi(stream.get("nb_read_frames", "0").asString());
  movieInfo["duration"] = std::stod(probe["format"].get("duration", "0").asString());
  return movieInfo;
}

/**
 * The Theora frames stored in an Ogg file, read from its pages: every packet of the first
 * logical stream after the three header packets is one frame. A frame whose picture is the
 * same as the one before is stored as a packet of length 0, which the decoder shows again
 * as the last picture: ffmpeg skips such packets, so ffprobe -count_frames does not count
 * them. `repeats` gets their number. -1 when the file is not an Ogg stream.
 */
int CountTheoraFrames(const std::string& path, int& repeats)
{
  repeats = 0;
  std::ifstream file(path, std::ios::binary);
  const std::string data((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  constexpr std::size_t HeaderSize = 27; // "OggS" to the segment count
  constexpr int TheoraHeaders = 3;
  int packets = 0;
  std::size_t packetLength = 0;
  std::size_t at = 0;
  bool first = true;
  std::string serial;
  while (at + HeaderSize <= data.size())
  {
    if (data.compare(at, 4, "OggS") != 0)
    {
      return -1;
    }
    const std::string pageSerial = data.substr(at + 14, 4);
    const std::size_t segments = static_cast<unsigned char>(data[at + 26]);
    if (at + HeaderSize + segments > data.size())
    {
      return -1;
    }
    if (first)
    {
      serial = pageSerial;
      first = false;
    }
    std::size_t body = 0;
    for (std::size_t i = 0; i < segments; ++i)
    {
      const std::size_t lacing = static_cast<unsigned char>(data[at + HeaderSize + i]);
      body += lacing;
      if (pageSerial != serial)
      {
        continue;
      }
      packetLength += lacing;
      if (lacing < 255)
      {
        // A packet ends here.
        if (++packets > TheoraHeaders && packetLength == 0)
        {
          ++repeats;
        }
        packetLength = 0;
      }
    }
    at += HeaderSize + segments + body;
  }
  return std::max(0, packets - TheoraHeaders);
}

toontest::Image ReadPicture(const std::string& path)
{
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  toontest::Image image;
  int dims[3];
  reader->GetOutput()->GetDimensions(dims);
  auto* scalars =
    vtkUnsignedCharArray::SafeDownCast(reader->GetOutput()->GetPointData()->GetScalars());
  if (!scalars)
  {
    return image;
  }
  image.Width = dims[0];
  image.Height = dims[1];
  image.Pixels.resize(static_cast<std::size_t>(dims[0]) * dims[1]);
  const int comps = scalars->GetNumberOfComponents();
  for (std::size_t i = 0; i < image.Pixels.size(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      image.Pixels[i][c] =
        scalars->GetValue(static_cast<vtkIdType>(i) * comps + std::min(c, comps - 1));
    }
  }
  return image;
}

/**
 * The outline's measured width inside the region, in pixels: 2 d - 1 for d the 90th
 * percentile, over the outline pixels, of the chessboard distance to the nearest pixel
 * that is not outline (1 in the middle of a 1-pixel line, 4 in the middle of a 7-pixel
 * one). 0 without outline pixels.
 */
int MeasureLineWidth(const toontest::Image& image,
  const toontest::Region& region,
  const std::function<bool(const toontest::RGB&)>& isOutline)
{
  const int x0 = std::max(0, region.X0);
  const int y0 = std::max(0, region.Y0);
  const int w = std::min(image.Width, region.X1) - x0;
  const int h = std::min(image.Height, region.Y1) - y0;
  if (w <= 0 || h <= 0)
  {
    return 0;
  }
  // Two-pass chamfer distance, with every pixel outside the region counted as not outline.
  std::vector<int> d(static_cast<std::size_t>(w) * h);
  const auto at = [&](int x, int y) -> int
  { return x < 0 || y < 0 || x >= w || y >= h ? 0 : d[static_cast<std::size_t>(y) * w + x]; };
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      int& v = d[static_cast<std::size_t>(y) * w + x];
      v = isOutline(image.At(x0 + x, y0 + y))
        ? 1 + std::min({ at(x - 1, y), at(x - 1, y - 1), at(x, y - 1), at(x + 1, y - 1) })
        : 0;
    }
  }
  std::vector<int> distances;
  for (int y = h - 1; y >= 0; --y)
  {
    for (int x = w - 1; x >= 0; --x)
    {
      int& v = d[static_cast<std::size_t>(y) * w + x];
      if (v > 0)
      {
        v = std::min(
          v, 1 + std::min({ at(x + 1, y), at(x + 1, y + 1), at(x, y + 1), at(x - 1, y + 1) }));
        distances.push_back(v);
      }
    }
  }
  if (distances.empty())
  {
    return 0;
  }
  const std::size_t k = distances.size() * 9 / 10;
  std::nth_element(distances.begin(), distances.begin() + k, distances.end());
  return 2 * distances[k] - 1;
}

/// Adds the picture's measurements to the report (see the top of this file).
void Measure(const toontest::Image& image, Json::Value& report)
{
  if (image.Pixels.empty())
  {
    return;
  }
  const toontest::RGB background = image.At(0, 0);
  const auto isOutline = [](const toontest::RGB& p)
  { return p[0] + p[1] + p[2] <= OutlineDarkness; };
  const toontest::Region all{ 0, 0, image.Width, image.Height };
  const int covered = toontest::CountPixels(image, all, toontest::NotBackground(background));
  report["image"]["coverage"] = static_cast<double>(covered) / (image.Width * image.Height);
  report["image"]["width"] = image.Width;
  report["image"]["height"] = image.Height;
  for (int c = 0; c < 3; ++c)
  {
    report["image"]["corner"][c] = background[c];
  }
  // The levels are counted away from the outline and the background: the lines' soft edges
  // blend the ink with what lies under it.
  const toontest::Image bands = toontest::WithoutPixelsNear(
    image, [&](const toontest::RGB& p) { return p == background || isOutline(p); }, background);
  for (auto& actor : report["actors"])
  {
    const Json::Value& box = actor["screenBox"];
    const toontest::Region region{ static_cast<int>(std::floor(box[0].asDouble())),
      static_cast<int>(std::floor(box[1].asDouble())),
      static_cast<int>(std::ceil(box[2].asDouble())) + 1,
      static_cast<int>(std::ceil(box[3].asDouble())) + 1 };
    const auto levels = toontest::Levels(
      bands, region, [&](const toontest::RGB& p) { return p != background && !isOutline(p); });
    actor["levels"] = static_cast<int>(levels.size());
    actor["outlinePixels"] = toontest::CountPixels(image, region, isOutline);
    actor["outlineWidth"] = MeasureLineWidth(image, region, isOutline);
    std::cout << "measured " << actor["name"].asString() << ": " << levels.size() << " levels, "
              << actor["outlinePixels"].asInt() << " outline pixels, lines "
              << actor["outlineWidth"].asInt() << " px wide" << std::endl;
  }
  std::cout << "measured the picture: coverage " << report["image"]["coverage"].asDouble()
            << std::endl;
}

/// The mean change from each frame to the next, over every pixel and channel (0 to 255).
void MeasureSequence(const std::vector<std::string>& files, Json::Value& report)
{
  toontest::Image before = ReadPicture(files.front());
  double largest = 0.0;
  for (std::size_t i = 1; i < files.size(); ++i)
  {
    const toontest::Image after = ReadPicture(files[i]);
    double change = 255.0;
    if (!after.Pixels.empty() && after.Pixels.size() == before.Pixels.size())
    {
      double sum = 0.0;
      for (std::size_t p = 0; p < after.Pixels.size(); ++p)
      {
        for (int c = 0; c < 3; ++c)
        {
          sum += std::abs(after.Pixels[p][c] - before.Pixels[p][c]);
        }
      }
      change = sum / (3.0 * after.Pixels.size());
    }
    report["sequence"]["changes"].append(change);
    largest = std::max(largest, change);
    before = after;
  }
  report["sequence"]["maxChange"] = largest;
  // A jump: how far a change rises above the mean of the changes on either side of it. A
  // band count that changes at once is a peak among its neighbours; a picture that moves
  // or thins steadily changes as much from frame to frame but makes no peak.
  const Json::Value& changes = report["sequence"]["changes"];
  double jump = 0.0;
  for (Json::ArrayIndex i = 0; i < changes.size(); ++i)
  {
    const bool before = i > 0;
    const bool after = i + 1 < changes.size();
    if (before || after)
    {
      const double around =
        ((before ? changes[i - 1].asDouble() : 0.0) + (after ? changes[i + 1].asDouble() : 0.0)) /
        ((before ? 1 : 0) + (after ? 1 : 0));
      jump = std::max(jump, changes[i].asDouble() - around);
    }
  }
  report["sequence"]["maxJump"] = jump;
  std::cout << "measured the frames: the largest mean change from one frame to the next is "
            << largest << ", the largest jump above its neighbours " << jump << std::endl;
}

/**
 * The share of the picture's pixels that match no baseline pixel within one pixel of them,
 * and (in `outline`) the share of those that are outline pixels in the picture or in the
 * baseline, which tells a changed outline from changed shading.
 */
double DifferingShare(const toontest::Image& picture,
  const toontest::Image& baseline,
  double& outline)
{
  outline = 0.0;
  constexpr int Tolerance = 16;
  if (picture.Width != baseline.Width || picture.Height != baseline.Height ||
    picture.Pixels.empty())
  {
    return 1.0;
  }
  long differing = 0;
  long inOutline = 0;
  for (int y = 0; y < picture.Height; ++y)
  {
    for (int x = 0; x < picture.Width; ++x)
    {
      const toontest::RGB& p = picture.At(x, y);
      bool matched = false;
      for (int dy = -1; dy <= 1 && !matched; ++dy)
      {
        for (int dx = -1; dx <= 1 && !matched; ++dx)
        {
          const int bx = x + dx, by = y + dy;
          if (bx < 0 || by < 0 || bx >= baseline.Width || by >= baseline.Height)
          {
            continue;
          }
          const toontest::RGB& b = baseline.At(bx, by);
          matched = std::abs(p[0] - b[0]) <= Tolerance && std::abs(p[1] - b[1]) <= Tolerance &&
            std::abs(p[2] - b[2]) <= Tolerance;
        }
      }
      if (!matched)
      {
        ++differing;
        const toontest::RGB& b = baseline.At(x, y);
        inOutline +=
          (p[0] + p[1] + p[2] <= OutlineDarkness || b[0] + b[1] + b[2] <= OutlineDarkness) ? 1 : 0;
      }
    }
  }
  const double pixels = static_cast<double>(picture.Width) * picture.Height;
  outline = inOutline / pixels;
  return differing / pixels;
}

/// A value from the report by path, or a literal; sets `found` false for a missing path.
Json::Value Evaluate(const Json::Value& report, const std::string& term, bool& found)
{
  found = true;
  if (term == "null")
  {
    return Json::Value();
  }
  if (term.size() >= 2 && term.front() == '\'' && term.back() == '\'')
  {
    return Json::Value(term.substr(1, term.size() - 2));
  }
  char* end = nullptr;
  const double number = std::strtod(term.c_str(), &end);
  if (!term.empty() && end == term.c_str() + term.size())
  {
    return Json::Value(number);
  }
  // PATH+NUMBER and PATH*NUMBER
  const auto op = term.find_first_of("+*", 1);
  if (op != std::string::npos)
  {
    const Json::Value base = Evaluate(report, term.substr(0, op), found);
    bool foundMore = false;
    const Json::Value more = Evaluate(report, term.substr(op + 1), foundMore);
    found = found && foundMore;
    if (!found || !base.isNumeric() || !more.isNumeric())
    {
      return Json::Value();
    }
    return Json::Value(
      term[op] == '+' ? base.asDouble() + more.asDouble() : base.asDouble() * more.asDouble());
  }
  const Json::Value* value = &report;
  std::istringstream parts(term);
  std::string part;
  while (std::getline(parts, part, '.'))
  {
    if (part == "#" && value->isArray())
    {
      return Json::Value(static_cast<int>(value->size()));
    }
    if (value->isArray() && !part.empty() && std::isdigit(static_cast<unsigned char>(part[0])))
    {
      const auto index = static_cast<Json::ArrayIndex>(std::stoul(part));
      if (index >= value->size())
      {
        found = false;
        return Json::Value();
      }
      value = &(*value)[index];
    }
    else if (value->isObject() && value->isMember(part))
    {
      value = &(*value)[part];
    }
    else
    {
      found = false;
      return Json::Value();
    }
  }
  return *value;
}

std::string Show(const Json::Value& value)
{
  Json::StreamWriterBuilder builder;
  builder["indentation"] = "";
  return Json::writeString(builder, value);
}

bool CheckReport(const Json::Value& report, const std::string& expression, const std::string& words)
{
  std::istringstream in(expression);
  std::string left, op, right;
  in >> left >> op >> right;
  bool foundLeft = false, foundRight = false;
  const Json::Value a = Evaluate(report, left, foundLeft);
  const Json::Value b = Evaluate(report, right, foundRight);
  if (!foundLeft || !foundRight)
  {
    return Check(false,
      words + " [" + expression + ": " + (foundLeft ? right : left) + " is not in the report]");
  }
  bool ok = false;
  if (a.isNumeric() && b.isNumeric())
  {
    const double x = a.asDouble(), y = b.asDouble();
    const double tolerance = 1e-6 * std::max({ 1.0, std::abs(x), std::abs(y) });
    ok = op == "==" ? std::abs(x - y) <= tolerance
      : op == "!="  ? std::abs(x - y) > tolerance
      : op == "<"   ? x < y
      : op == "<="  ? x <= y + tolerance
      : op == ">"   ? x > y
      : op == ">="  ? x + tolerance >= y
                    : false;
  }
  else if (op == "==" || op == "!=")
  {
    ok = (a == b) == (op == "==");
  }
  return Check(ok, words + " [" + expression + ": " + Show(a) + " " + op + " " + Show(b) + "]");
}

bool ParseArguments(int argc, char* argv[], Settings& s)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string
    {
      if (i + 1 >= argc)
      {
        std::cerr << arg << " needs a value" << std::endl;
        std::exit(EXIT_FAILURE);
      }
      return argv[++i];
    };
    if (arg == "--")
    {
      s.Arguments.assign(argv + i + 1, argv + argc);
      break;
    }
    else if (arg == "--toon-render")
      s.ToonRender = value();
    else if (arg == "--render")
      s.Render = true;
    else if (arg == "--output")
      s.Output = value();
    else if (arg == "--baseline")
      s.Baseline = value();
    else if (arg == "--threshold")
      s.Threshold = std::stod(value());
    else if (arg == "--max-differing")
      s.MaxDiffering = std::stod(value());
    else if (arg == "--temp")
      s.Temp = value();
    else if (arg == "--expect-error")
    {
      s.ExpectError = true;
      s.ErrorText = value();
    }
    else if (arg == "--expect-exit")
    {
      s.HasExpectedExit = true;
      s.ExpectedExit = std::stoi(value());
    }
    else if (arg == "--check")
    {
      const std::string expression = value();
      s.Checks.emplace_back(expression, value());
    }
    else if (arg == "--frames")
      s.Frames = std::stoi(value());
    else if (arg == "--ffprobe")
      s.FFprobe = value();
    else if (arg == "--save-report")
      s.SaveReport = value();
    else if (arg == "--load-report")
    {
      const std::string name = value();
      s.LoadReports.emplace_back(name, value());
    }
    else if (arg == "--stdout-has")
      s.StdoutHas.push_back(value());
    else if (arg == "--stderr-has")
      s.StderrHas.push_back(value());
    else
    {
      std::cerr << "unknown driver option " << arg << std::endl;
      return false;
    }
  }
  return !s.ToonRender.empty();
}
}

int main(int argc, char* argv[])
{
  Settings s;
  if (!ParseArguments(argc, argv, s))
  {
    std::cerr << "usage: ToonRenderTestDriver --toon-render EXE [checks] -- [arguments]"
              << std::endl;
    return EXIT_FAILURE;
  }
  if (s.Render && toontest::SkipWithoutDisplay())
  {
    return toontest::SkipReturnCode;
  }
  const std::vector<std::string> outputs = OutputFiles(s);
  for (const auto& file : outputs)
  {
    vtksys::SystemTools::RemoveFile(file);
  }

  std::cout << "toon-render";
  for (const auto& argument : s.Arguments)
  {
    std::cout << " " << argument;
  }
  std::cout << std::endl;
  const Run run = Execute(s);
  std::cout << "exit code " << run.ExitCode << "\n--- stdout ---\n"
            << run.Out << "--- stderr ---\n"
            << run.Err << "---" << std::endl;

  bool ok = Check(run.Exited,
    "toon-render ends by itself, without a crash" +
      (run.How.empty() ? std::string() : " (it " + run.How + ")"));
  if (s.HasExpectedExit)
  {
    ok &=
      Check(run.ExitCode == s.ExpectedExit, "the exit code is " + std::to_string(s.ExpectedExit));
  }
  const auto errLines = Lines(run.Err);
  if (s.ExpectError)
  {
    ok &= Check(run.ExitCode != 0, "the exit code is not 0");
    ok &= Check(errLines.size() == 1, "stderr holds exactly one line");
    const std::string first = errLines.empty() ? "" : errLines.front();
    ok &= Check(
      first.rfind("toon-render: error: ", 0) == 0, "the line starts with 'toon-render: error: '");
    ok &= Check(vtksys::SystemTools::LowerCase(first).find(
                  vtksys::SystemTools::LowerCase(s.ErrorText)) != std::string::npos,
      "the line names the problem: '" + s.ErrorText + "'");
    for (const auto& file : OutputFiles(s))
    {
      const bool left = vtksys::SystemTools::FileExists(file) &&
        !vtksys::SystemTools::FileIsDirectory(file); // a folder in the way of a frame
      ok &= Check(!left, "no picture is left behind: " + file);
      ok &= Check(LeftoverTemporaries(file).empty(), "no temporary file is left behind");
    }
  }
  else
  {
    ok &= Check(run.ExitCode == 0, "the exit code is 0");
    const bool quiet = std::none_of(errLines.begin(),
      errLines.end(),
      [](const std::string& line) { return line.find("error") != std::string::npos; });
    ok &= Check(quiet, "stderr reports no error");
    for (const auto& file : OutputFiles(s))
    {
      ok &= Check(vtksys::SystemTools::FileExists(file), "the picture " + file + " is written");
      ok &= Check(LeftoverTemporaries(file).empty(), "no temporary file is left behind");
    }
  }
  for (const auto& text : s.StdoutHas)
  {
    ok &= Check(run.Out.find(text) != std::string::npos, "stdout contains '" + text + "'");
  }
  for (const auto& text : s.StderrHas)
  {
    ok &= Check(run.Err.find(text) != std::string::npos, "stderr contains '" + text + "'");
  }

  if (!s.Checks.empty() || !s.SaveReport.empty())
  {
    Json::Value report;
    Json::CharReaderBuilder builder;
    std::string why;
    std::istringstream in(run.Out);
    const bool parsed = Json::parseFromStream(builder, in, &report, &why);
    ok &= Check(parsed, "stdout is one JSON report" + (parsed ? std::string() : " (" + why + ")"));
    const bool written = !outputs.empty() &&
      std::all_of(outputs.begin(), outputs.end(),
        [](const std::string& file) { return vtksys::SystemTools::FileExists(file); });
    if (parsed && written && !IsMovie(s.Output))
    {
      Measure(ReadPicture(outputs.front()), report);
      if (outputs.size() > 1)
      {
        MeasureSequence(outputs, report);
      }
    }
    if (parsed && written && IsMovie(s.Output) && !s.FFprobe.empty())
    {
      report["movie"] = ProbeMovie(s.FFprobe, s.Output);
      int repeats = 0;
      const int packets = CountTheoraFrames(s.Output, repeats);
      std::cout << s.Output << ": " << packets << " Theora frames stored, " << repeats
                << " of them repeats of the frame before\n";
      report["movie"]["packets"] = packets;
      report["movie"]["repeats"] = repeats;
      report["movie"]["pictures"] = packets - repeats;
    }
    for (const auto& load : s.LoadReports)
    {
      std::ifstream file(load.second);
      Json::Value other;
      const bool read = file && Json::parseFromStream(builder, file, &other, &why);
      ok &= Check(read, "the report " + load.second + " of an earlier test can be read");
      report[load.first] = other;
    }
    if (parsed && !s.SaveReport.empty())
    {
      std::ofstream(s.SaveReport) << report;
    }
    for (const auto& check : s.Checks)
    {
      ok &= parsed && CheckReport(report, check.first, check.second);
    }
  }

  if (!s.Baseline.empty() && !s.ExpectError && s.Frames == 0 &&
    vtksys::SystemTools::FileExists(s.Output))
  {
    if (!vtksys::SystemTools::FileExists(s.Baseline))
    {
      const std::string kept = s.Temp + "/" + vtksys::SystemTools::GetFilenameName(s.Baseline);
      vtksys::SystemTools::CopyFileAlways(s.Output, kept);
      ok &= Check(
        false, "the baseline " + s.Baseline + " exists (the picture is kept as " + kept + ")");
    }
    else
    {
      vtkNew<vtkTesting> testing;
      testing->AddArgument("-V");
      testing->AddArgument(s.Baseline.c_str());
      testing->AddArgument("-T");
      testing->AddArgument(s.Temp.c_str());
      const int result = testing->RegressionTest(s.Output, s.Threshold);
      ok &= Check(result == vtkTesting::PASSED,
        "vtkTesting finds the picture matches the baseline " +
          vtksys::SystemTools::GetFilenameName(s.Baseline));
      double outline = 0.0;
      const double share = DifferingShare(ReadPicture(s.Output), ReadPicture(s.Baseline), outline);
      std::ostringstream words;
      words << "at most " << 100.0 * s.MaxDiffering << "% of the pixels differ from the baseline ("
            << 100.0 * share << "%, of which " << 100.0 * outline << "% at outline pixels)";
      ok &= Check(share <= s.MaxDiffering, words.str());
    }
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
