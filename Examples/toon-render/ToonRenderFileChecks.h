// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Checks of files that VTK's readers do not survive, run before the reader sees them.
 *
 * vtkPLYReader (VTK 9.1 and 9.2) prints one line per missing element straight to stderr and
 * then frees an invalid pointer when a PLY file ends early, and crashes when a face names a
 * vertex that does not exist. vtkSTLReader reads a binary STL whose header counts more
 * triangles than the file holds without a word, giving a few degenerate triangles. These
 * checks find such files first, so that toon-render can name the problem in one line.
 *
 * Each returns an empty string for a file that passes, else what is wrong with it, without
 * the file name. Both read the file once, sequentially, in fixed-size chunks, and keep
 * nothing of it.
 */
#ifndef ToonRenderFileChecks_h
#define ToonRenderFileChecks_h

#include <string>

namespace toonrender
{
/**
 * A PLY file: its header is well formed (ply, format, element and property lines, end_header),
 * its body holds every element the header counts (ASCII: enough numbers; binary: enough
 * bytes), and every index in a face's vertex list names one of the vertices.
 */
std::string CheckPLYFile(const std::string& path);

/**
 * An STL file: either its size is exactly that of a binary STL with the triangle count of its
 * header (84 + 50 bytes per triangle), or it starts with "solid", as an ASCII STL does.
 */
std::string CheckSTLFile(const std::string& path);
}

#endif
