// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Where toon-render's pictures go: a PNG file, the frames of a camera path (numbered PNGs or a
 * movie, ToonRenderCameraPath.h), or a window. ToonRenderFrameWriter.h writes the files, so
 * that a failure never leaves a partial picture or an incomplete sequence.
 */
#ifndef ToonRenderOutput_h
#define ToonRenderOutput_h

#include <functional>
#include <string>

class vtkToonRenderOutputWindow;

namespace toonrender
{
struct Options;
class Progress;
class Scene;

/// Called after each frame is written, while the render window exists, with the frame's file
/// (empty for a movie frame, or a window without -o).
using FrameDone = std::function<void(const std::string& file)>;

/**
 * Throws toonrender::Error when the output cannot be written: its folder does not exist or is
 * not writable, or the path is a folder. Called before any reading, so that a long load does
 * not end in that error.
 */
void CheckOutputPath(const std::string& path);

/**
 * Throws toonrender::Error when this process cannot open the render window the options ask
 * for (vtkToonRenderEnvironment): an offscreen one, or with --interactive one on a display.
 * Called before any window is made: VTK's X window ends the process when it finds no display.
 */
void CheckCanRender(const Options& options);

/**
 * Renders the scene offscreen at the options' size, once per frame of the camera path, and
 * writes the frames. Throws on failure, having removed what it wrote.
 */
void RenderToFile(Scene& scene,
  const Options& options,
  vtkToonRenderOutputWindow* messages,
  Progress& progress,
  const FrameDone& frameDone);

/**
 * Opens a window showing the scene, writes the PNG first when -o was given, calls `frameDone`
 * after the first render, and returns when the window closes.
 */
void RunInteractive(Scene& scene,
  const Options& options,
  vtkToonRenderOutputWindow* messages,
  Progress& progress,
  const FrameDone& frameDone);
}

#endif
