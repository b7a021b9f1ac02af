// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkOFFReader on malformed files: each one gives exactly one error that names the file and
// the line, an empty output, and a failed update.

#include "ToonFiltersTestSupport.h"
#include "vtkOFFReader.h"

#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <string>

namespace
{
struct BadFile
{
  const char* Name;
  const char* Contents;
  int Line;            // the line the error must name
  const char* Message; // what the error must say after "<path>:<line>: "
};

// Padding comments make the files long enough to pass the size check on the counts, so that
// the later checks are reached.
const BadFile BadFiles[] = {
  { "no_header.off",
    "4 4 6\n0 0 0\n",
    1,
    "expected the header OFF, COFF, NOFF or CNOFF but found '4'" },
  { "wrong_header.off",
    "# an OBJ file\n\nv 0 0 0\n",
    3,
    "expected the header OFF, COFF, NOFF or CNOFF but found 'v'" },
  { "empty.off", "", 1, "the file is empty" },
  { "only_header.off", "OFF\n# nothing else\n", 2, "the file ends before the counts" },
  { "short_counts.off",
    "OFF\n3\n0 0 0\n",
    2,
    "expected the counts 'vertices faces edges' but found '3'" },
  { "word_count.off",
    "OFF\n3 one 0\n0 0 0\n",
    2,
    "expected the counts 'vertices faces edges' but 'one' is not an integer" },
  { "negative_count.off", "OFF\n-3 1 0\n", 2, "negative count -3" },
  { "negative_faces.off", "OFF 3 -1 0\n0 0 0\n1 0 0\n0 1 0\n", 1, "negative count -1" },
  { "absurd_counts.off",
    "OFF\n1000000 2000000 0\n0 0 0\n",
    2,
    "the counts say 1000000 vertices and 2000000 faces, more than the remaining 6 bytes" },
  { "huge_counts.off",
    "OFF\n99999999999999999999 1 0\n",
    2,
    "expected the counts 'vertices faces edges' but '99999999999999999999' is not an integer" },
  { "word_vertex.off",
    "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n",
    4,
    "vertex 1: 'x' is not a number" },
  { "short_vertex.off",
    "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n# pad\n",
    4,
    "vertex 1 has 2 values; expected 3" },
  { "colourless.coff",
    "COFF\n3 1 0\n0 0 0 1 2 3\n1 0 0 1 2 3\n0 1 0\n3 0 1 2\n",
    5,
    "vertex 2 has 3 values; expected 6 or 7" },
  { "word_colour.coff",
    "COFF\n3 1 0\n0 0 0 1 2 3\n1 0 0 1 red 3\n0 1 0 1 2 3\n3 0 1 2\n",
    4,
    "vertex 1: colour component 'red' is not a number" },
  { "truncated_vertices.off",
    "OFF\n3 1 0\n# padding padding padding padding\n0 0 0\n1 0 0\n",
    5,
    "the file ends after 2 of 3 vertices" },
  { "truncated_faces.off",
    "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n# padding padding\n",
    7,
    "the file ends after 1 of 2 faces" },
  { "index_too_big.off",
    "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 7\n",
    7,
    "face 1 refers to vertex 7 but the file has 3 vertices" },
  { "negative_index.off",
    "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n\n# the face\n3 0 -1 2\n",
    8,
    "face 0 refers to vertex -1 but the file has 3 vertices" },
  { "two_vertex_face.off",
    "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n# padding\n",
    6,
    "face 0 has 2 vertices; a face needs at least 3" },
  { "short_face.off",
    "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2\n",
    7,
    "face 0 lists 3 of its 4 vertex indices" },
  { "word_index.off",
    "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 one 2\n",
    6,
    "face 0: the vertex index 'one' is not an integer" },
  { "face_extra.off",
    "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 9 9\n",
    6,
    "face 0 has 2 values after its 3 vertex indices" },
  { "word_face_colour.off",
    "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 1 1 x\n",
    6,
    "face 0: colour component 'x' is not a number" },
  { "binary.off", "OFF BINARY\n", 1, "binary OFF files are not supported" },
  { "texture.off",
    "STOFF\n1 0 0\n0 0 0 0 0\n",
    1,
    "'STOFF' files with texture coordinates (the ST prefix) are not supported" },
  { "four.off", "4OFF\n1 0 0\n0 0 0 0\n", 1, "'4OFF' files with other than 3 dimensions" },
};

/**
 * Reads path expecting failure: one reader error containing expected, a failed update and an
 * empty output.
 */
void ExpectFailure(toon_test::Status& status,
  vtkOFFReader* reader,
  const std::string& path,
  const std::string& expected)
{
  vtkNew<vtkTest::ErrorObserver> errors;
  vtkNew<vtkTest::ErrorObserver> executiveErrors;
  const unsigned long readerTag = reader->AddObserver(vtkCommand::ErrorEvent, errors);
  const unsigned long executiveTag =
    reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, executiveErrors);
  reader->SetFileName(path.c_str());
  const int ok = reader->GetExecutive()->Update();
  reader->RemoveObserver(readerTag);
  reader->GetExecutive()->RemoveObserver(executiveTag);

  status.Equal(ok, 0, path + ": the update fails");
  status.Equal(toon_test::CountErrors(errors), 1, path + ": number of errors");
  status.Check(errors->GetErrorMessage().find(expected) != std::string::npos,
    path + ": the error should contain \"" + expected + "\" but is \"" + errors->GetErrorMessage() +
      "\"");
  status.Equal(reader->GetOutput()->GetNumberOfPoints(), 0, path + ": no points");
  status.Equal(reader->GetOutput()->GetNumberOfCells(), 0, path + ": no cells");
}
}

int TestOFFReaderErrors(int argc, char* argv[])
{
  toon_test::Status status;
  const std::string directory = toon_test::TemporaryDirectory(argc, argv);
  vtkNew<vtkOFFReader> reader;

  for (const BadFile& bad : BadFiles)
  {
    const std::string path = toon_test::WriteFile(directory, bad.Name, bad.Contents);
    ExpectFailure(status, reader, path, path + ":" + std::to_string(bad.Line) + ": " + bad.Message);
  }

  const std::string missing = directory + "/does_not_exist.off";
  ExpectFailure(status, reader, missing, "Cannot read the OFF file '" + missing + "'");
  ExpectFailure(status, reader, "", "No FileName was set");

  // The same reader reads a good file after all of that.
  const std::string good =
    toon_test::WriteFile(directory, "good.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  reader->SetFileName(good.c_str());
  status.Equal(reader->GetExecutive()->Update(), 1, "good file after bad ones: the update works");
  status.Equal(reader->GetOutput()->GetNumberOfPolys(), 1, "good file after bad ones: faces");
  return status.Result();
}
