// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkOFFReader
 * @brief   Reads polygon meshes in the Object File Format (.off).
 *
 * The ASCII Object File Format of Geomview and of the Princeton Shape Benchmark:
 *
 * @code
 * OFF                             # or COFF, NOFF, CNOFF; the counts may follow on this line
 * nv nf ne                        # vertex, face, edge counts (edges ignored, may be left out)
 * x y z [nx ny nz] [r g b [a]]    # nv vertex lines: normal with N, colour with C
 * n i0 i1 ... [r g b [a]]         # nf face lines: n indices, an optional colour
 * @endcode
 *
 * `#` starts a comment that runs to the end of the line; comments and blank lines may appear
 * anywhere. Each vertex and each face is one line. Vertex indices start at 0.
 *
 * A colour is 3 or 4 components. When any component of a colour has a decimal point or an
 * exponent, the colour is read as floats in [0, 1]; otherwise as integers in [0, 255]. Values
 * out of range are clamped. A face line with a single value after its indices (a Geomview
 * colour-map index) gets no colour.
 *
 * Output: a vtkPolyData with the vertices as float points and the faces as polygons (quads and
 * larger polygons are kept as they are). With the N prefix, the vertex normals are the active
 * point normals ("Normals", float). With the C prefix, the point array "Colors" (unsigned char,
 * 3 components, or 4 when any vertex has alpha) holds the vertex colours. When any face has a
 * colour, the cell array "Colors" holds the face colours; faces without one are white
 * (255, 255, 255, 255). A file with no faces gives points and no cells.
 *
 * The whole file is read into memory and parsed in one pass without streams, so meshes with
 * millions of faces read quickly.
 *
 * A malformed file (no header, bad or negative counts, counts larger than the file could hold,
 * a value that is not a number, a truncated file, a face with fewer than 3 vertices or with an
 * index out of range, ...) is reported with exactly one error of the form
 * `"<file>:<line>: <what is wrong>"`, for example
 * `"bunny.off:12: face 3 refers to vertex 907 but the file has 500 vertices"`; the output is
 * then empty and the update fails. The binary variant ("OFF BINARY"), the 4 and n prefixes and
 * the ST (texture coordinate) prefix are not supported and are reported the same way.
 */
#ifndef vtkOFFReader_h
#define vtkOFFReader_h

#include "ToonVTKFiltersToonModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For std::string

class TOONVTKFILTERSTOON_EXPORT vtkOFFReader : public vtkPolyDataAlgorithm
{
public:
  static vtkOFFReader* New();
  vtkTypeMacro(vtkOFFReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The file to read. Default empty (an update then fails with an error).
   */
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /**
   * Whether the file starts (after comments and blank lines, within its first 4096 bytes)
   * with a header this reader supports: OFF, COFF, NOFF or CNOFF. Returns 1 if so, 0 if not
   * or if it cannot be opened. Only the header is looked at, not the rest of the file.
   */
  static int CanReadFile(const char* fileName);

protected:
  vtkOFFReader();
  ~vtkOFFReader() override;

  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  std::string FileName;

private:
  vtkOFFReader(const vtkOFFReader&) = delete;
  void operator=(const vtkOFFReader&) = delete;
};

#endif
