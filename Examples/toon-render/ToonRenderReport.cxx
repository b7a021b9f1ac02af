// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ToonRenderReport.h"

#include "ToonRenderOptions.h"
#include "ToonRenderScene.h"

#include "vtkCamera.h"
#include "vtkRenderer.h"
#include "vtkToonDistanceMapping.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

namespace toonrender
{
namespace
{
std::string String(const std::string& text)
{
  std::string out = "\"";
  for (unsigned char c : text)
  {
    switch (c)
    {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20)
        {
          char code[8];
          std::snprintf(code, sizeof(code), "\\u%04x", c);
          out += code;
        }
        else
        {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

std::string Number(double value)
{
  if (!std::isfinite(value))
  {
    return "null";
  }
  std::ostringstream out;
  out.precision(8);
  out << value;
  return out.str();
}

std::string Array(const double* values, int n)
{
  std::string out = "[";
  for (int i = 0; i < n; ++i)
  {
    out += (i ? ", " : "") + Number(values[i]);
  }
  return out + "]";
}

std::string Camera(const FrameState& frame)
{
  return "{ \"position\": " + Array(frame.Position, 3) +
    ", \"focalPoint\": " + Array(frame.FocalPoint, 3) + ", \"viewUp\": " +
    Array(frame.ViewUp, 3) + ", \"viewAngle\": " + Number(frame.ViewAngle) + " }";
}

/// The keys of an actor that a camera path changes.
std::string Seen(const ActorState& s, double unit)
{
  return "\"distance\": " + Number(s.Distance) +
    ", \"relativeDistance\": " + Number(s.Distance / unit) +
    ", \"bands\": " + (s.Bands >= 0.0 ? Number(s.Bands) : "null") +
    ", \"lineWidth\": " + (s.LineWidth >= 0.0 ? Number(s.LineWidth) : "null") +
    ", \"screenBox\": " + Array(s.ScreenBox, 4);
}

std::string Mapping(vtkToonDistanceMapping* m, const std::string& mode)
{
  return "{ \"mode\": " + String(mode) + ", \"k\": " + Number(m->GetK()) +
    ", \"near\": " + Number(m->GetNearDistance()) + ", \"far\": " + Number(m->GetFarDistance()) +
    ", \"min\": " + Number(m->GetMinimum()) + ", \"max\": " + Number(m->GetMaximum()) + " }";
}
}

//------------------------------------------------------------------------------
FrameState CaptureFrame(const Scene& scene, const std::string& file)
{
  FrameState frame;
  frame.File = file;
  vtkCamera* camera = scene.GetRenderer()->GetActiveCamera();
  camera->GetPosition(frame.Position);
  camera->GetFocalPoint(frame.FocalPoint);
  camera->GetViewUp(frame.ViewUp);
  frame.ViewAngle = camera->GetViewAngle();
  frame.Actors = scene.GetActorStates();
  return frame;
}

//------------------------------------------------------------------------------
void WriteJsonReport(std::ostream& out,
  const Options& options,
  const Scene& scene,
  const std::vector<FrameState>& frames,
  bool wroteOutput)
{
  const double unit = scene.GetDistanceUnit();
  const bool toon = !options.Plain;
  const bool lines = toon && options.Outline != "none";
  out << "{\n";
  out << "  \"output\": " << (wroteOutput ? String(options.Output) : "null") << ",\n";
  out << "  \"width\": " << options.Width << ",\n";
  out << "  \"height\": " << options.Height << ",\n";
  out << "  \"shading\": " << String(toon ? "toon" : "plain") << ",\n";
  out << "  \"outline\": " << String(lines ? options.Outline : "none") << ",\n";
  out << "  \"silhouetteExtractor\": "
      << (lines && options.Outline == "silhouette" ? String(options.SilhouetteExtractor) : "null")
      << ",\n";
  out << "  \"sceneSize\": " << Number(scene.GetSceneSize()) << ",\n";
  out << "  \"distanceUnit\": " << Number(unit) << ",\n";
  out << "  \"bandMapping\": "
      << (toon ? Mapping(scene.GetBandMapping(), options.BandMapping) : "null") << ",\n";
  out << "  \"widthMapping\": "
      << (lines ? Mapping(scene.GetWidthMapping(), options.BandMapping) : "null") << ",\n";
  out << "  \"camera\": " << Camera(frames.front()) << ",\n";
  out << "  \"actors\": [";
  const auto& states = frames.front().Actors;
  for (std::size_t i = 0; i < states.size(); ++i)
  {
    const ActorState& s = states[i];
    out << (i ? ",\n" : "\n") << "    { \"name\": " << String(s.Name)
        << ", \"file\": " << (s.File.empty() ? "null" : String(s.File))
        << ", \"dataType\": " << String(s.DataType)
        << ", \"colorArray\": " << (s.ColorArray.empty() ? "null" : String(s.ColorArray))
        << ", \"points\": " << s.Points << ", \"triangles\": " << s.Triangles
        << ", \"scale\": " << Number(s.Scale) << ", " << Seen(s, unit) << " }";
  }
  out << "\n  ]";
  if (frames.size() > 1)
  {
    out << ",\n  \"frames\": [";
    for (std::size_t f = 0; f < frames.size(); ++f)
    {
      const FrameState& frame = frames[f];
      out << (f ? ",\n" : "\n") << "    { \"frame\": " << f
          << ", \"file\": " << (frame.File.empty() ? "null" : String(frame.File))
          << ", \"camera\": " << Camera(frame) << ",\n      \"actors\": [";
      for (std::size_t i = 0; i < frame.Actors.size(); ++i)
      {
        out << (i ? ", " : " ") << "{ \"name\": " << String(frame.Actors[i].Name) << ", "
            << Seen(frame.Actors[i], unit) << " }";
      }
      out << " ] }";
    }
    out << "\n  ]";
  }
  out << "\n}\n";
}
}
