// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ToonRenderFrameWriter.h"

#include "ToonRenderCrashGuard.h"
#include "ToonRenderError.h"
#include "ToonRenderOptions.h"
#include "vtkToonRenderOutputWindow.h"

#include "vtkImageData.h"
#include "vtkOggTheoraWriter.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkWindowToImageFilter.h"

#include <vtksys/SystemTools.hxx>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <unistd.h>

namespace toonrender
{
namespace
{
/// ".<name>.<pid>.tmp" in the folder of `path`.
std::string TemporaryFor(const std::string& path)
{
  std::string folder = vtksys::SystemTools::GetFilenamePath(path);
  folder = folder.empty() ? "." : folder;
  return folder + "/." + vtksys::SystemTools::GetFilenameName(path) + "." +
    std::to_string(getpid()) + ".tmp";
}

/// Renames the complete temporary file over `path`; removes it and throws on failure.
void PutInPlace(const std::string& temporary, const std::string& path)
{
  const bool renamed = std::rename(temporary.c_str(), path.c_str()) == 0;
  const std::string why = renamed ? "" : std::strerror(errno);
  if (!renamed)
  {
    std::remove(temporary.c_str());
  }
  crashguard::SetTemporaryFile("");
  if (!renamed)
  {
    throw Error("cannot write " + Quote(path) + ": " + why);
  }
}

/// Removes the temporary file and throws "cannot write <path>: <why>".
[[noreturn]] void Fail(const std::string& temporary, const std::string& path, const std::string& why)
{
  std::remove(temporary.c_str());
  crashguard::SetTemporaryFile("");
  throw Error("cannot write " + Quote(path) + ": " + why);
}

bool EndsWithOgv(const std::string& path)
{
  const std::string lower = vtksys::SystemTools::LowerCase(path);
  return lower.size() >= 4 && lower.compare(lower.size() - 4, 4, ".ogv") == 0;
}
}

//------------------------------------------------------------------------------
FrameWriter::FrameWriter(const Options& options, vtkToonRenderOutputWindow* messages)
  : Opts(options)
  , Messages(messages)
  , Movie(EndsWithOgv(options.Output))
{
  this->Grabber->SetInputBufferTypeToRGB();
  this->Grabber->ReadFrontBufferOff();
  this->Grabber->ShouldRerenderOff();
}

//------------------------------------------------------------------------------
FrameWriter::~FrameWriter()
{
  if (this->Finished)
  {
    return;
  }
  if (this->MovieWriter)
  {
    this->MovieWriter->End();
  }
  if (!this->MovieTemporary.empty())
  {
    std::remove(this->MovieTemporary.c_str());
    crashguard::SetTemporaryFile("");
  }
  for (const auto& file : this->Written)
  {
    std::remove(file.c_str());
  }
}

//------------------------------------------------------------------------------
std::string FrameWriter::GetFrameFile(int frame) const
{
  if (this->Movie)
  {
    return "";
  }
  if (!IsFramePattern(this->Opts.Output))
  {
    return this->Opts.Output;
  }
  std::vector<char> name(this->Opts.Output.size() + 32);
  std::snprintf(name.data(), name.size(), this->Opts.Output.c_str(), frame);
  return name.data();
}

//------------------------------------------------------------------------------
void FrameWriter::Grab(vtkRenderWindow* window)
{
  this->Grabber->SetInput(window);
  this->Grabber->Modified();
  this->Grabber->Update();
  int dims[3];
  this->Grabber->GetOutput()->GetDimensions(dims);
  if (this->Messages->HasErrors() || dims[0] != this->Opts.Width || dims[1] != this->Opts.Height)
  {
    throw Error("rendering failed: " +
      (this->Messages->HasErrors() ? this->Messages->GetErrors().front()
                                   : "the picture read back is " + std::to_string(dims[0]) + "x" +
            std::to_string(dims[1]) + ", not the requested size"));
  }
}

//------------------------------------------------------------------------------
void FrameWriter::Write(vtkRenderWindow* window, int frame)
{
  this->Grab(window);
  if (this->Movie)
  {
    const std::string& output = this->Opts.Output;
    if (!this->MovieWriter)
    {
      this->MovieTemporary = TemporaryFor(output);
      crashguard::SetTemporaryFile(this->MovieTemporary);
      this->MovieWriter = vtkSmartPointer<vtkOggTheoraWriter>::New();
      this->MovieWriter->SetInputConnection(this->Grabber->GetOutputPort());
      this->MovieWriter->SetFileName(this->MovieTemporary.c_str());
      this->MovieWriter->Start();
    }
    this->MovieWriter->Write();
    if (this->Messages->HasErrors() || this->MovieWriter->GetError())
    {
      const std::string why = this->Messages->HasErrors() ? this->Messages->GetErrors().front()
                                                          : "the Theora writer failed";
      this->MovieWriter = nullptr;
      this->MovieTemporary.clear();
      Fail(TemporaryFor(output), output, why);
    }
    return;
  }
  const std::string file = this->GetFrameFile(frame);
  const std::string temporary = TemporaryFor(file);
  crashguard::SetTemporaryFile(temporary);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(this->Grabber->GetOutputPort());
  writer->SetFileName(temporary.c_str());
  writer->Write();
  if (this->Messages->HasErrors() || writer->GetErrorCode() != 0)
  {
    Fail(temporary, file,
      this->Messages->HasErrors() ? this->Messages->GetErrors().front() : "the PNG writer failed");
  }
  PutInPlace(temporary, file);
  this->Written.push_back(file);
}

//------------------------------------------------------------------------------
void FrameWriter::Finish()
{
  if (this->MovieWriter)
  {
    this->MovieWriter->End();
    const bool failed = this->Messages->HasErrors() || this->MovieWriter->GetError();
    this->MovieWriter = nullptr;
    const std::string temporary = this->MovieTemporary;
    this->MovieTemporary.clear();
    if (failed)
    {
      Fail(temporary, this->Opts.Output, "the Theora writer failed");
    }
    PutInPlace(temporary, this->Opts.Output);
  }
  this->Finished = true;
}

//------------------------------------------------------------------------------
void WriteTextFile(const std::string& path, const std::string& text)
{
  const std::string temporary = TemporaryFor(path);
  crashguard::SetTemporaryFile(temporary);
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    out.close();
    if (!out)
    {
      Fail(temporary, path, std::strerror(errno));
    }
  }
  PutInPlace(temporary, path);
}
}
