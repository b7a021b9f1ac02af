// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * toonrender::FrameWriter: writes the rendered frames where --output says: one PNG, numbered
 * PNGs (frame-%04d.png, frames numbered from 0), or an .ogv Theora movie
 * (vtkOggTheoraWriter, 25 frames a second); and WriteTextFile(), the --write-config file.
 *
 * Nothing half-written is ever left under an output name. Each PNG and the option file are
 * written to a hidden temporary file in the output's folder (".<name>.<pid>.tmp") and renamed
 * over the output once complete; the movie is written to one such file over all frames and
 * renamed by Finish(). A FrameWriter destroyed before Finish() (an error in a later frame)
 * removes its temporary file and the frames it has already written, so a failed run leaves
 * no output at all. On a crash, ToonRenderCrashGuard removes the temporary file.
 */
#ifndef ToonRenderFrameWriter_h
#define ToonRenderFrameWriter_h

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkOggTheoraWriter;
class vtkRenderWindow;
class vtkToonRenderOutputWindow;
class vtkWindowToImageFilter;

namespace toonrender
{
struct Options;

class FrameWriter
{
public:
  FrameWriter(const Options& options, vtkToonRenderOutputWindow* messages);
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  /// The file frame `frame` is written to; empty for a movie's frames.
  std::string GetFrameFile(int frame) const;

  /// Writes the window's picture as frame `frame`. Throws toonrender::Error on failure.
  void Write(vtkRenderWindow* window, int frame);

  /// Ends the movie and puts it in place; keeps the PNGs. Throws on failure.
  void Finish();

private:
  void Grab(vtkRenderWindow* window);

  const Options& Opts;
  vtkToonRenderOutputWindow* Messages;
  bool Movie;
  bool Finished = false;
  vtkNew<vtkWindowToImageFilter> Grabber;
  vtkSmartPointer<vtkOggTheoraWriter> MovieWriter;
  std::string MovieTemporary;
  std::vector<std::string> Written; // the PNGs already in place
};

/**
 * Writes `text` to `path` through a temporary file in its folder. Throws toonrender::Error
 * naming the path on failure.
 */
void WriteTextFile(const std::string& path, const std::string& text);
}

#endif
