// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkOFFReader.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <vtksys/FStream.hxx>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

vtkStandardNewMacro(vtkOFFReader);

namespace
{
constexpr const char* ColorsArrayName = "Colors";
constexpr const char* NormalsArrayName = "Normals";

// The shortest vertex line is "x y z" and the shortest face line "3 a b c", each followed by
// a line break (except the file's last line). Counts that need more bytes than the file has
// left are refused before anything is allocated.
constexpr long long MinimumBytesPerVertex = 6;
constexpr long long MinimumBytesPerFace = 8;

// At most x y z, nx ny nz, r g b a on a vertex line.
constexpr int MaximumValuesPerVertex = 10;
// At most r g b a after the indices of a face.
constexpr int MaximumValuesAfterFace = 4;

struct OFFLayout
{
  bool HasColors = false;
  bool HasNormals = false;
};

enum class HeaderStatus
{
  Supported,
  NotOFF,
  Unsupported
};

bool IsBlank(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/**
 * Reads the header keyword [ST][C][N][4][n]OFF; only the C and N prefixes are supported.
 * Sets why for an unsupported variant.
 */
HeaderStatus ParseHeaderKeyword(std::string_view keyword, OFFLayout& layout, std::string& why)
{
  constexpr std::string_view suffix = "OFF";
  if (keyword.size() < suffix.size() || keyword.substr(keyword.size() - suffix.size()) != suffix)
  {
    return HeaderStatus::NotOFF;
  }
  std::string_view prefix = keyword.substr(0, keyword.size() - suffix.size());
  if (prefix.substr(0, 2) == "ST")
  {
    why = "texture coordinates (the ST prefix)";
    return HeaderStatus::Unsupported;
  }
  if (!prefix.empty() && prefix.front() == 'C')
  {
    layout.HasColors = true;
    prefix.remove_prefix(1);
  }
  if (!prefix.empty() && prefix.front() == 'N')
  {
    layout.HasNormals = true;
    prefix.remove_prefix(1);
  }
  if (!prefix.empty() && (prefix.front() == '4' || prefix.front() == 'n'))
  {
    why = "other than 3 dimensions (the 4 and n prefixes)";
    return HeaderStatus::Unsupported;
  }
  return prefix.empty() ? HeaderStatus::Supported : HeaderStatus::NotOFF;
}

bool ParseInteger(std::string_view token, long long& value)
{
  const char* end = token.data() + token.size();
  auto result = std::from_chars(token.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

/**
 * strtod on a token; the buffer holding the token is null-terminated and the token ends at a
 * blank, a '#' or a line break, where strtod stops too.
 */
bool ParseReal(std::string_view token, double& value)
{
  char* end = nullptr;
  value = std::strtod(token.data(), &end);
  return end == token.data() + token.size() && std::isfinite(value);
}

/**
 * A colour of 3 or 4 components: floats in [0, 1] when any component has a decimal point or
 * an exponent, integers in [0, 255] otherwise. Returns the index of a bad token, or -1.
 */
int ParseColor(const std::string_view* tokens, int count, unsigned char rgba[4])
{
  bool isFloat = false;
  for (int i = 0; i < count; ++i)
  {
    isFloat = isFloat || tokens[i].find_first_of(".eE") != std::string_view::npos;
  }
  rgba[3] = 255;
  for (int i = 0; i < count; ++i)
  {
    double value = 0.0;
    if (!ParseReal(tokens[i], value))
    {
      return i;
    }
    value = isFloat ? value * 255.0 : value;
    rgba[i] = static_cast<unsigned char>(std::lround(std::min(255.0, std::max(0.0, value))));
  }
  return -1;
}

/**
 * Makes an unsigned char array of 4 components, or of 3 when no alpha differs from 255.
 */
vtkSmartPointer<vtkUnsignedCharArray> MakeColorArray(const std::vector<unsigned char>& rgba,
  vtkIdType count,
  bool hasAlpha)
{
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetName(ColorsArrayName);
  const int components = hasAlpha ? 4 : 3;
  colors->SetNumberOfComponents(components);
  colors->SetNumberOfTuples(count);
  unsigned char* out = colors->GetPointer(0);
  for (vtkIdType i = 0; i < count; ++i)
  {
    std::copy_n(&rgba[4 * i], components, out + components * i);
  }
  return colors;
}

/**
 * One pass over a null-terminated buffer holding a whole OFF file. Lines are numbered from 1;
 * a failure keeps the message and the number of the line where it happened.
 */
class OFFParser
{
public:
  OFFParser(const char* begin, const char* end)
    : Position(begin)
    , End(end)
  {
    // A UTF-8 byte order mark is not part of the header.
    if (end - begin >= 3 && std::memcmp(begin, "\xEF\xBB\xBF", 3) == 0)
    {
      this->Position += 3;
    }
  }

  bool Parse(vtkPolyData* output);

  const std::string& GetError() const { return this->Error; }
  long long GetErrorLine() const { return this->ErrorLine; }

  /**
   * Reads only the header keyword (for CanReadFile).
   */
  bool HasSupportedHeader()
  {
    std::string_view keyword;
    OFFLayout layout;
    std::string why;
    return this->NextLine() && this->NextToken(keyword) &&
      ParseHeaderKeyword(keyword, layout, why) == HeaderStatus::Supported;
  }

private:
  bool ParseHeaderAndCounts();
  bool ParseVertices(vtkPolyData* output);
  bool ParseFaces(vtkPolyData* output);

  /**
   * Moves to the next line that has something other than blanks and a comment.
   */
  bool NextLine()
  {
    while (this->Position < this->End)
    {
      ++this->LineNumber;
      const std::size_t left = static_cast<std::size_t>(this->End - this->Position);
      auto eol = static_cast<const char*>(std::memchr(this->Position, '\n', left));
      eol = eol ? eol : this->End;
      auto comment = static_cast<const char*>(
        std::memchr(this->Position, '#', static_cast<std::size_t>(eol - this->Position)));
      this->Cursor = this->Position;
      this->LineEnd = comment ? comment : eol;
      this->Position = eol < this->End ? eol + 1 : this->End;
      while (this->Cursor < this->LineEnd && IsBlank(*this->Cursor))
      {
        ++this->Cursor;
      }
      if (this->Cursor < this->LineEnd)
      {
        return true;
      }
    }
    return false;
  }

  /**
   * The next token of the current line.
   */
  bool NextToken(std::string_view& token)
  {
    while (this->Cursor < this->LineEnd && IsBlank(*this->Cursor))
    {
      ++this->Cursor;
    }
    if (this->Cursor == this->LineEnd)
    {
      return false;
    }
    const char* start = this->Cursor;
    while (this->Cursor < this->LineEnd && !IsBlank(*this->Cursor))
    {
      ++this->Cursor;
    }
    token = std::string_view(start, static_cast<std::size_t>(this->Cursor - start));
    return true;
  }

  /**
   * Up to maximum tokens of the rest of the line; returns maximum + 1 when there are more.
   */
  int RestOfLine(std::string_view* tokens, int maximum)
  {
    int count = 0;
    std::string_view token;
    while (this->NextToken(token))
    {
      if (count == maximum)
      {
        return maximum + 1;
      }
      tokens[count++] = token;
    }
    return count;
  }

  bool Fail(const std::string& what)
  {
    this->Error = what;
    // An empty file has no line; its error is on line 1.
    this->ErrorLine = std::max(this->LineNumber, 1LL);
    return false;
  }

  const char* Position;
  const char* End;
  const char* Cursor = nullptr;
  const char* LineEnd = nullptr;
  long long LineNumber = 0;

  OFFLayout Layout;
  long long NumberOfVertices = 0;
  long long NumberOfFaces = 0;

  std::string Error;
  long long ErrorLine = 0;
};

//------------------------------------------------------------------------------
bool OFFParser::Parse(vtkPolyData* output)
{
  return this->ParseHeaderAndCounts() && this->ParseVertices(output) && this->ParseFaces(output);
}

//------------------------------------------------------------------------------
bool OFFParser::ParseHeaderAndCounts()
{
  std::string_view keyword;
  if (!this->NextLine() || !this->NextToken(keyword))
  {
    return this->Fail("the file is empty; expected the header OFF, COFF, NOFF or CNOFF");
  }
  std::string why;
  switch (ParseHeaderKeyword(keyword, this->Layout, why))
  {
    case HeaderStatus::NotOFF:
      return this->Fail(
        "expected the header OFF, COFF, NOFF or CNOFF but found '" + std::string(keyword) + "'");
    case HeaderStatus::Unsupported:
      return this->Fail("'" + std::string(keyword) + "' files with " + why + " are not supported");
    case HeaderStatus::Supported:
      break;
  }

  std::array<std::string_view, 4> tokens;
  int count = this->RestOfLine(tokens.data(), 3);
  if (count > 0 && tokens[0] == "BINARY")
  {
    return this->Fail("binary OFF files are not supported");
  }
  if (count == 0)
  {
    if (!this->NextLine())
    {
      return this->Fail("the file ends before the counts 'vertices faces edges'");
    }
    count = this->RestOfLine(tokens.data(), 3);
  }
  std::ostringstream found;
  for (int i = 0; i < std::min(count, 3); ++i)
  {
    found << (i ? " " : "") << tokens[i];
  }
  if (count < 2 || count > 3)
  {
    return this->Fail("expected the counts 'vertices faces edges' but found '" + found.str() + "'");
  }
  long long counts[3] = { 0, 0, 0 };
  for (int i = 0; i < count; ++i)
  {
    if (!ParseInteger(tokens[i], counts[i]))
    {
      return this->Fail("expected the counts 'vertices faces edges' but '" +
        std::string(tokens[i]) + "' is not an integer");
    }
    if (counts[i] < 0)
    {
      return this->Fail("negative count " + std::to_string(counts[i]) + " in '" + found.str() +
        "'; counts must be 0 or more");
    }
  }
  this->NumberOfVertices = counts[0];
  this->NumberOfFaces = counts[1];

  const long long left = static_cast<long long>(this->End - this->Position);
  const bool tooMany = this->NumberOfVertices > left || this->NumberOfFaces > left ||
    (this->NumberOfVertices + this->NumberOfFaces > 0 &&
      MinimumBytesPerVertex * this->NumberOfVertices + MinimumBytesPerFace * this->NumberOfFaces -
          1 >
        left);
  if (tooMany)
  {
    return this->Fail("the counts say " + std::to_string(this->NumberOfVertices) +
      " vertices and " + std::to_string(this->NumberOfFaces) + " faces, more than the remaining " +
      std::to_string(left) + " bytes of the file can hold");
  }
  return true;
}

//------------------------------------------------------------------------------
bool OFFParser::ParseVertices(vtkPolyData* output)
{
  const vtkIdType numberOfVertices = static_cast<vtkIdType>(this->NumberOfVertices);
  const int positionValues = this->Layout.HasNormals ? 6 : 3;

  vtkNew<vtkFloatArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(numberOfVertices);
  float* xyz = coordinates->GetPointer(0);

  vtkNew<vtkFloatArray> normals;
  float* nxyz = nullptr;
  if (this->Layout.HasNormals)
  {
    normals->SetName(NormalsArrayName);
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(numberOfVertices);
    nxyz = normals->GetPointer(0);
  }
  std::vector<unsigned char> rgba(this->Layout.HasColors ? 4 * numberOfVertices : 0);
  bool hasAlpha = false;

  std::array<std::string_view, MaximumValuesPerVertex> tokens;
  for (vtkIdType vertex = 0; vertex < numberOfVertices; ++vertex)
  {
    if (!this->NextLine())
    {
      return this->Fail("the file ends after " + std::to_string(vertex) + " of " +
        std::to_string(numberOfVertices) + " vertices");
    }
    const int count = this->RestOfLine(tokens.data(), MaximumValuesPerVertex);
    const int colorValues = count - positionValues;
    const bool countOk =
      this->Layout.HasColors ? (colorValues == 3 || colorValues == 4) : colorValues == 0;
    if (!countOk)
    {
      const std::string expected = this->Layout.HasColors
        ? std::to_string(positionValues + 3) + " or " + std::to_string(positionValues + 4)
        : std::to_string(positionValues);
      return this->Fail("vertex " + std::to_string(vertex) + " has " +
        (count > MaximumValuesPerVertex ? "more than " + std::to_string(MaximumValuesPerVertex)
                                        : std::to_string(count)) +
        " values; expected " + expected);
    }
    for (int i = 0; i < positionValues; ++i)
    {
      double value = 0.0;
      if (!ParseReal(tokens[i], value))
      {
        return this->Fail("vertex " + std::to_string(vertex) + ": '" + std::string(tokens[i]) +
          "' is not a number");
      }
      if (i < 3)
      {
        xyz[3 * vertex + i] = static_cast<float>(value);
      }
      else
      {
        nxyz[3 * vertex + i - 3] = static_cast<float>(value);
      }
    }
    if (this->Layout.HasColors)
    {
      const int bad = ParseColor(&tokens[positionValues], colorValues, &rgba[4 * vertex]);
      if (bad >= 0)
      {
        return this->Fail("vertex " + std::to_string(vertex) + ": colour component '" +
          std::string(tokens[positionValues + bad]) + "' is not a number");
      }
      hasAlpha = hasAlpha || colorValues == 4;
    }
  }

  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  output->SetPoints(points);
  if (this->Layout.HasNormals)
  {
    output->GetPointData()->SetNormals(normals);
  }
  if (this->Layout.HasColors)
  {
    output->GetPointData()->AddArray(MakeColorArray(rgba, numberOfVertices, hasAlpha));
  }
  return true;
}

//------------------------------------------------------------------------------
bool OFFParser::ParseFaces(vtkPolyData* output)
{
  const vtkIdType numberOfFaces = static_cast<vtkIdType>(this->NumberOfFaces);
  const long long numberOfVertices = this->NumberOfVertices;

  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(numberOfFaces + 1);
  vtkIdType* offset = offsets->GetPointer(0);
  offset[0] = 0;
  std::vector<vtkIdType> connectivity;
  connectivity.reserve(3 * static_cast<std::size_t>(numberOfFaces));
  std::vector<unsigned char> rgba; // filled when the first face with a colour is met
  bool hasAlpha = false;

  std::array<std::string_view, MaximumValuesAfterFace> colorTokens;
  for (vtkIdType face = 0; face < numberOfFaces; ++face)
  {
    std::string_view token;
    if (!this->NextLine())
    {
      return this->Fail("the file ends after " + std::to_string(face) + " of " +
        std::to_string(numberOfFaces) + " faces");
    }
    this->NextToken(token);
    long long size = 0;
    if (!ParseInteger(token, size))
    {
      return this->Fail("face " + std::to_string(face) + ": the vertex count '" +
        std::string(token) + "' is not an integer");
    }
    if (size < 3)
    {
      return this->Fail("face " + std::to_string(face) + " has " + std::to_string(size) +
        " vertices; a face needs at least 3");
    }
    for (long long i = 0; i < size; ++i)
    {
      long long index = 0;
      if (!this->NextToken(token))
      {
        return this->Fail("face " + std::to_string(face) + " lists " + std::to_string(i) +
          " of its " + std::to_string(size) + " vertex indices");
      }
      if (!ParseInteger(token, index))
      {
        return this->Fail("face " + std::to_string(face) + ": the vertex index '" +
          std::string(token) + "' is not an integer");
      }
      if (index < 0 || index >= numberOfVertices)
      {
        return this->Fail("face " + std::to_string(face) + " refers to vertex " +
          std::to_string(index) + " but the file has " + std::to_string(numberOfVertices) +
          " vertices");
      }
      connectivity.push_back(static_cast<vtkIdType>(index));
    }
    offset[face + 1] = static_cast<vtkIdType>(connectivity.size());

    const int colorValues = this->RestOfLine(colorTokens.data(), MaximumValuesAfterFace);
    if (colorValues == 3 || colorValues == 4)
    {
      if (rgba.empty())
      {
        rgba.assign(4 * static_cast<std::size_t>(numberOfFaces), 255);
      }
      const int bad = ParseColor(colorTokens.data(), colorValues, &rgba[4 * face]);
      if (bad >= 0)
      {
        return this->Fail("face " + std::to_string(face) + ": colour component '" +
          std::string(colorTokens[bad]) + "' is not a number");
      }
      hasAlpha = hasAlpha || colorValues == 4;
    }
    else if (colorValues != 0 && colorValues != 1) // one value: a colour-map index, ignored
    {
      return this->Fail("face " + std::to_string(face) + " has " +
        (colorValues > MaximumValuesAfterFace ? "more than 4" : std::to_string(colorValues)) +
        " values after its " + std::to_string(size) +
        " vertex indices; expected none, a colour (r g b [a]) or a colour-map index");
    }
  }

  if (numberOfFaces > 0)
  {
    vtkNew<vtkIdTypeArray> connectivityArray;
    connectivityArray->SetNumberOfValues(static_cast<vtkIdType>(connectivity.size()));
    std::copy(connectivity.begin(), connectivity.end(), connectivityArray->GetPointer(0));
    vtkNew<vtkCellArray> polys;
    polys->SetData(offsets, connectivityArray);
    output->SetPolys(polys);
  }
  if (!rgba.empty())
  {
    output->GetCellData()->AddArray(MakeColorArray(rgba, numberOfFaces, hasAlpha));
  }
  return true;
}

/**
 * The whole file, null-terminated; false if it cannot be read.
 */
bool ReadWholeFile(const std::string& fileName, std::string& contents, std::size_t limit)
{
  vtksys::ifstream file(fileName.c_str(), std::ios::in | std::ios::binary);
  if (!file)
  {
    return false;
  }
  file.seekg(0, std::ios::end);
  const std::streamoff size = file.tellg();
  if (size < 0)
  {
    return false;
  }
  file.seekg(0, std::ios::beg);
  contents.resize(std::min(static_cast<std::size_t>(size), limit));
  file.read(&contents[0], static_cast<std::streamsize>(contents.size()));
  return static_cast<std::size_t>(file.gcount()) == contents.size();
}
}

//------------------------------------------------------------------------------
vtkOFFReader::vtkOFFReader()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
vtkOFFReader::~vtkOFFReader() = default;

//------------------------------------------------------------------------------
int vtkOFFReader::CanReadFile(const char* fileName)
{
  // The header is near the start, after comments and blank lines at most.
  constexpr std::size_t headerBytes = 4096;
  std::string contents;
  if (!fileName || !ReadWholeFile(fileName, contents, headerBytes))
  {
    return 0;
  }
  OFFParser parser(contents.data(), contents.data() + contents.size());
  return parser.HasSupportedHeader() ? 1 : 0;
}

//------------------------------------------------------------------------------
int vtkOFFReader::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** vtkNotUsed(inputVector),
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!output)
  {
    vtkErrorMacro("The output is missing or is not a vtkPolyData.");
    return 0;
  }
  output->Initialize();
  if (this->FileName.empty())
  {
    vtkErrorMacro("No FileName was set.");
    return 0;
  }

  std::string contents;
  if (!ReadWholeFile(this->FileName, contents, contents.max_size()))
  {
    vtkErrorMacro("Cannot read the OFF file '" << this->FileName << "'.");
    return 0;
  }

  vtkNew<vtkPolyData> mesh;
  OFFParser parser(contents.data(), contents.data() + contents.size());
  if (!parser.Parse(mesh))
  {
    vtkErrorMacro(<< this->FileName << ":" << parser.GetErrorLine() << ": " << parser.GetError());
    return 0;
  }
  output->ShallowCopy(mesh);
  return 1;
}

//------------------------------------------------------------------------------
void vtkOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName.empty() ? "(none)" : this->FileName) << "\n";
}
