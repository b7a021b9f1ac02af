// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ToonRenderLoader.h"

#include "ToonRenderError.h"
#include "ToonRenderFileChecks.h"
#include "ToonRenderProgress.h"
#include "vtkToonRenderOutputWindow.h"

#include "vtkAlgorithm.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataSet.h"
#include "vtkExecutive.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkOFFReader.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkTeapotSource.h"
#include "vtkToonSurfaceFilter.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLMultiBlockDataReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLRectilinearGridReader.h"
#include "vtkXMLStructuredGridReader.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <functional>

namespace toonrender
{
namespace
{
/// The teapot's tessellation in the built-in scene: smooth enough for clean band edges.
constexpr int BuiltInTeapotResolution = 16;

/// Makes a reader for a file, or returns nullptr and says why it cannot read it.
using ReaderMaker = std::function<vtkSmartPointer<vtkAlgorithm>(const std::string&, std::string&)>;

/// Finds what a reader would not survive in a file (ToonRenderFileChecks.h): "" when fine.
using FileCheck = std::string (*)(const std::string&);

struct Format
{
  FileFormat Info;
  ReaderMaker Make;
  FileCheck Check = nullptr;
};

template<class Reader>
ReaderMaker XMLReader(const std::string& type)
{
  return [type](const std::string& path, std::string& whyNot) -> vtkSmartPointer<vtkAlgorithm>
  {
    auto reader = vtkSmartPointer<Reader>::New();
    if (!reader->CanReadFile(path.c_str()))
    {
      whyNot = "not a VTK XML " + type + " file";
      return nullptr;
    }
    reader->SetFileName(path.c_str());
    return reader;
  };
}

template<class Reader>
ReaderMaker PlainReader()
{
  return [](const std::string& path, std::string&) -> vtkSmartPointer<vtkAlgorithm>
  {
    auto reader = vtkSmartPointer<Reader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  };
}

template<class Reader>
ReaderMaker CheckedReader(const std::string& whyNot)
{
  return [whyNot](const std::string& path, std::string& why) -> vtkSmartPointer<vtkAlgorithm>
  {
    if (!Reader::CanReadFile(path.c_str()))
    {
      why = whyNot;
      return nullptr;
    }
    auto reader = vtkSmartPointer<Reader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  };
}

const std::vector<Format>& Formats()
{
  static const std::vector<Format> formats = {
    { { ".vtp", "VTK XML poly data" }, XMLReader<vtkXMLPolyDataReader>("PolyData") },
    { { ".vtu", "VTK XML unstructured grid" },
      XMLReader<vtkXMLUnstructuredGridReader>("UnstructuredGrid") },
    { { ".vts", "VTK XML structured grid" },
      XMLReader<vtkXMLStructuredGridReader>("StructuredGrid") },
    { { ".vtr", "VTK XML rectilinear grid" },
      XMLReader<vtkXMLRectilinearGridReader>("RectilinearGrid") },
    { { ".vti", "VTK XML image data" }, XMLReader<vtkXMLImageDataReader>("ImageData") },
    { { ".vtm", "VTK XML multiblock data set" },
      XMLReader<vtkXMLMultiBlockDataReader>("MultiBlockDataSet") },
    { { ".vtk", "VTK legacy file, any data set" }, PlainReader<vtkGenericDataObjectReader>() },
    { { ".stl", "STL, ASCII or binary" }, PlainReader<vtkSTLReader>(), CheckSTLFile },
    { { ".ply", "PLY, ASCII or binary" }, PlainReader<vtkPLYReader>(), CheckPLYFile },
    { { ".obj", "Wavefront OBJ" }, PlainReader<vtkOBJReader>() },
    { { ".off", "Object File Format" },
      CheckedReader<vtkOFFReader>("not an OFF file (no OFF, COFF, NOFF or CNOFF header)") },
  };
  return formats;
}

std::string KnownExtensions()
{
  std::string list;
  for (const auto& format : Formats())
  {
    list += (list.empty() ? "" : " ") + std::string(format.Info.Extension);
  }
  return list;
}

/**
 * Warnings that mean a reader did not get the data its file declares. VTK's legacy reader,
 * for one, only warns when a file ends before its arrays do, and hands back what it got.
 */
bool IsReadFailure(const std::string& warning)
{
  static const char* const failures[] = { "Error reading",
    "Premature EOF",
    "mismatch of datasize",
    "Unrecognized",
    "Cannot read",
    "Unable to read",
    "Unexpected end" };
  for (const char* failure : failures)
  {
    if (warning.find(failure) != std::string::npos)
    {
      return true;
    }
  }
  return false;
}

/// Runs the algorithm's pipeline; false when an algorithm in it failed.
bool Run(vtkAlgorithm* algorithm)
{
  return algorithm->GetExecutive()->Update() != 0;
}
}

//------------------------------------------------------------------------------
const std::vector<FileFormat>& FileFormats()
{
  static const std::vector<FileFormat> list = []()
  {
    std::vector<FileFormat> infos;
    for (const auto& format : Formats())
    {
      infos.push_back(format.Info);
    }
    return infos;
  }();
  return list;
}

//------------------------------------------------------------------------------
Loader::Loader(vtkToonRenderOutputWindow* messages, Progress& progress)
  : Messages(messages)
  , Steps(progress)
{
}

//------------------------------------------------------------------------------
void Loader::ThrowIfErrors(const std::string& what)
{
  if (this->Messages->HasErrors())
  {
    const std::string first = this->Messages->GetErrors().front();
    this->Messages->Clear();
    throw Error(what + ": " + first);
  }
}

//------------------------------------------------------------------------------
Input Loader::Load(const std::string& path)
{
  const std::string name = Quote(path);
  if (!vtksys::SystemTools::FileExists(path))
  {
    throw Error("cannot read " + name + ": no such file");
  }
  if (vtksys::SystemTools::FileIsDirectory(path))
  {
    throw Error("cannot read " + name + ": it is a folder, not a file");
  }
  const std::string extension =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(path));
  const auto format = std::find_if(Formats().begin(),
    Formats().end(),
    [&extension](const Format& f) { return extension == f.Info.Extension; });
  if (format == Formats().end())
  {
    throw Error("cannot read " + name + ": unknown file type " +
      Quote(extension.empty() ? "(no extension)" : extension) + "; toon-render reads " +
      KnownExtensions());
  }
  if (!std::ifstream(path, std::ios::binary).is_open())
  {
    throw Error("cannot read " + name + ": the file cannot be opened (permissions?)");
  }
  if (vtksys::SystemTools::FileLength(path) == 0)
  {
    throw Error("cannot read " + name + ": the file is empty (0 bytes)");
  }

  if (format->Check)
  {
    const std::string problem = format->Check(path);
    if (!problem.empty())
    {
      throw Error("cannot read " + name + ": " + problem);
    }
  }

  this->Messages->Clear();
  std::string whyNot;
  vtkSmartPointer<vtkAlgorithm> reader = format->Make(path, whyNot);
  this->Messages->Clear(); // CanReadFile may complain; its verdict is whyNot
  if (!reader)
  {
    throw Error("cannot read " + name + ": " + whyNot);
  }

  Input input;
  input.Name = path;
  input.File = path;
  {
    Progress::Step step(this->Steps, "reading " + path);
    step.Watch(reader);
    this->Messages->Watch(reader);
    const bool ok = Run(reader);
    for (const auto& warning : this->Messages->GetWarnings())
    {
      if (IsReadFailure(warning))
      {
        throw Error("cannot read " + name + ": " + warning);
      }
    }
    this->ThrowIfErrors("cannot read " + name);
    if (!ok)
    {
      throw Error("cannot read " + name + ": the reader failed without saying why");
    }
  }

  vtkDataObject* data = reader->GetOutputDataObject(0);
  if (!vtkDataSet::SafeDownCast(data) && !vtkCompositeDataSet::SafeDownCast(data))
  {
    throw Error("cannot draw " + name + ": it holds " +
      (data ? std::string("a ") + data->GetClassName() : std::string("nothing")) +
      ", not a data set");
  }
  input.DataType = data->GetClassName();
  input.Points = data->GetNumberOfElements(vtkDataObject::POINT);
  input.Cells = data->GetNumberOfElements(vtkDataObject::CELL);
  if (input.Points == 0)
  {
    throw Error("cannot draw " + name + ": the data set is empty (no points)");
  }
  // The surface is all that is drawn: once it is made, the reader's output can go.
  reader->ReleaseDataFlagOn();
  this->MakeSurface(input, reader);
  return input;
}

//------------------------------------------------------------------------------
void Loader::MakeSurface(Input& input, vtkAlgorithm* source)
{
  const std::string name = Quote(input.Name);
  input.Surface = vtkSmartPointer<vtkToonSurfaceFilter>::New();
  input.Surface->SetInputConnection(source->GetOutputPort());
  {
    Progress::Step step(this->Steps, "extracting the surface of " + input.Name);
    step.Watch(input.Surface);
    this->Messages->Watch(input.Surface);
    const bool ok = Run(input.Surface);
    this->ThrowIfErrors("cannot extract a surface from " + name);
    if (!ok)
    {
      throw Error("cannot extract a surface from " + name);
    }
  }
  vtkPolyData* surface = input.Surface->GetShadingSurface();
  if (surface->GetNumberOfPolys() + surface->GetNumberOfStrips() == 0)
  {
    const vtkIdType lines = surface->GetNumberOfLines();
    std::string what;
    if (lines > 0)
    {
      what = "it has lines but no surface cells (" + std::to_string(lines) + " lines)";
    }
    else
    {
      what = "it has points only (" + std::to_string(input.Points) + " points, no surface cells)";
    }
    throw Error("cannot draw " + name + ": " + what + "; toon-render draws surfaces");
  }
}

//------------------------------------------------------------------------------
std::vector<Input> Loader::LoadBuiltInScene()
{
  vtkNew<vtkTeapotSource> teapot;
  teapot->SetResolution(BuiltInTeapotResolution);
  Input nearTeapot;
  nearTeapot.Name = "built-in teapot (near)";
  nearTeapot.DataType = "vtkPolyData";
  this->MakeSurface(nearTeapot, teapot);
  nearTeapot.Points = teapot->GetOutput()->GetNumberOfPoints();
  nearTeapot.Cells = teapot->GetOutput()->GetNumberOfCells();
  Input farTeapot = nearTeapot; // the same surfaces, drawn a second time further away
  farTeapot.Name = "built-in teapot (far)";
  return { nearTeapot, farTeapot };
}
}
