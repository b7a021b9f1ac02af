// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Where toon-render's picture goes: a PNG file, or a window.
 *
 * The PNG is written so that a failure never leaves a partial picture: the scene is rendered
 * first, then written to a hidden temporary file in the output's folder, which is renamed to
 * the output name only once it is complete (a rename within one folder replaces the file in
 * one step). Any failure removes the temporary file.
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
 * Renders the scene offscreen at the options' size, writes the PNG, and calls `ready` while
 * the render window still exists (the report is written there). Throws on failure.
 */
void RenderToFile(Scene& scene,
  const Options& options,
  vtkToonRenderOutputWindow* messages,
  Progress& progress,
  const std::function<void()>& ready);

/**
 * Opens a window showing the scene, writes the PNG first when -o was given, calls `ready`
 * after the first render (the report is written there), and returns when the window closes.
 */
void RunInteractive(Scene& scene,
  const Options& options,
  vtkToonRenderOutputWindow* messages,
  Progress& progress,
  const std::function<void()>& ready);
}

#endif
