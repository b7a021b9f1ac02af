// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * toonrender::Loader: turns a file name (or the built-in scene) into toonrender::Input, the
 * surfaces toon-render draws, or into a toonrender::Error that names the file and the problem.
 *
 * The reader is chosen by the file's extension (FileFormats() lists them). Its output goes
 * straight into a vtkToonSurfaceFilter through the pipeline, and the reader's output is
 * released once the surface is made (vtkAlgorithm::ReleaseDataFlag), so a large volume is not
 * kept in memory next to its surface and nothing is copied on the way (poly data passes the
 * filter as it is).
 *
 * Problems found, each as one error: a file that does not exist, is a folder, cannot be opened
 * or is empty; an unknown extension; a file the reader does not recognize (vtkXMLReader and
 * the PLY and OFF readers' CanReadFile); any error VTK reports while reading or making the
 * surface (collected by vtkToonRenderOutputWindow, the first one is named); a file with no
 * points; and one with points but no surface cells (points only, or only lines).
 */
#ifndef ToonRenderLoader_h
#define ToonRenderLoader_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkToonRenderOutputWindow;
class vtkToonSurfaceFilter;

namespace toonrender
{
class Progress;

/// One thing to draw.
struct Input
{
  /// What reports and messages call it: the path as given, or a name for a built-in model.
  std::string Name;
  /// The path as given; empty for a built-in model.
  std::string File;
  /// The class of the data set the file holds (vtkPolyData, vtkMultiBlockDataSet, ...).
  std::string DataType;
  /// The surface filter, up to date: port 0 the shading surface, port 1 the topology surface.
  vtkSmartPointer<vtkToonSurfaceFilter> Surface;
  /// Points and cells of the data as read.
  vtkIdType Points = 0;
  vtkIdType Cells = 0;
};

/// A file extension toon-render reads, and what it is.
struct FileFormat
{
  const char* Extension;
  const char* Description;
};

/// The formats toon-render reads, in the order --help lists them.
const std::vector<FileFormat>& FileFormats();

class Loader
{
public:
  Loader(vtkToonRenderOutputWindow* messages, Progress& progress);

  /// Reads a file and makes its surfaces. Throws toonrender::Error.
  Input Load(const std::string& path);

  /// The built-in scene: one Utah teapot (vtkTeapotSource), listed twice, near and far.
  std::vector<Input> LoadBuiltInScene();

private:
  void ThrowIfErrors(const std::string& what);
  void MakeSurface(Input& input, vtkAlgorithm* source);

  vtkToonRenderOutputWindow* Messages;
  Progress& Steps;
};
}

#endif
