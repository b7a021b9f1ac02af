// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ToonRenderFileChecks.h"

#include <vtksys/SystemTools.hxx>

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <sstream>
#include <vector>

namespace toonrender
{
namespace
{
constexpr std::size_t ChunkSize = 1 << 20;

/// Sequential reads from a file through a fixed buffer.
class Reader
{
public:
  explicit Reader(const std::string& path)
    : File(std::fopen(path.c_str(), "rb"), &std::fclose)
    , Buffer(ChunkSize)
  {
  }

  bool IsOpen() const { return this->File != nullptr; }

  /// The next byte, or -1 at the end of the file.
  int Get()
  {
    if (this->Position == this->Filled && !this->Refill())
    {
      return -1;
    }
    return static_cast<unsigned char>(this->Buffer[this->Position++]);
  }

  int Peek()
  {
    if (this->Position == this->Filled && !this->Refill())
    {
      return -1;
    }
    return static_cast<unsigned char>(this->Buffer[this->Position]);
  }

  /// Reads n bytes into out; false at the end of the file.
  bool Read(unsigned char* out, std::size_t n)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      const int c = this->Get();
      if (c < 0)
      {
        return false;
      }
      out[i] = static_cast<unsigned char>(c);
    }
    return true;
  }

  /// The next line without its end of line; false at the end of the file.
  bool Line(std::string& line)
  {
    line.clear();
    int c = this->Get();
    if (c < 0)
    {
      return false;
    }
    while (c >= 0 && c != '\n')
    {
      if (c != '\r')
      {
        line += static_cast<char>(c);
      }
      c = this->Get();
    }
    return true;
  }

  /// The next white-space separated word; false at the end of the file.
  bool Word(std::string& word)
  {
    word.clear();
    int c = this->Get();
    while (c >= 0 && std::isspace(c))
    {
      c = this->Get();
    }
    while (c >= 0 && !std::isspace(c))
    {
      word += static_cast<char>(c);
      c = this->Get();
    }
    return !word.empty();
  }

private:
  bool Refill()
  {
    if (!this->File)
    {
      return false;
    }
    this->Filled = std::fread(this->Buffer.data(), 1, this->Buffer.size(), this->File.get());
    this->Position = 0;
    return this->Filled > 0;
  }

  std::unique_ptr<std::FILE, int (*)(std::FILE*)> File;
  std::vector<char> Buffer;
  std::size_t Position = 0;
  std::size_t Filled = 0;
};

/// The byte size of a PLY scalar type, 0 for an unknown one.
int TypeSize(const std::string& type)
{
  static const struct
  {
    const char* Name;
    int Size;
  } types[] = { { "char", 1 },
    { "uchar", 1 },
    { "int8", 1 },
    { "uint8", 1 },
    { "short", 2 },
    { "ushort", 2 },
    { "int16", 2 },
    { "uint16", 2 },
    { "int", 4 },
    { "uint", 4 },
    { "int32", 4 },
    { "uint32", 4 },
    { "float", 4 },
    { "float32", 4 },
    { "double", 8 },
    { "float64", 8 } };
  for (const auto& t : types)
  {
    if (type == t.Name)
    {
      return t.Size;
    }
  }
  return 0;
}

bool IsFloatType(const std::string& type)
{
  return type == "float" || type == "float32" || type == "double" || type == "float64";
}

bool IsSignedType(const std::string& type)
{
  return type == "char" || type == "int8" || type == "short" || type == "int16" || type == "int" ||
    type == "int32";
}

struct Property
{
  std::string Name;
  bool IsList = false;
  std::string CountType;
  std::string Type;
};

struct Element
{
  std::string Name;
  long long Count = 0;
  std::vector<Property> Properties;
};

/// A binary value of the given type as a double.
double Decode(const unsigned char* bytes, const std::string& type, bool bigEndian)
{
  const int size = TypeSize(type);
  unsigned char ordered[8] = { 0 };
  for (int i = 0; i < size; ++i)
  {
    ordered[i] = bytes[bigEndian ? size - 1 - i : i]; // to little endian, as on x86 and ARM
  }
  if (type == "float" || type == "float32")
  {
    float f;
    std::memcpy(&f, ordered, 4);
    return f;
  }
  if (type == "double" || type == "float64")
  {
    double d;
    std::memcpy(&d, ordered, 8);
    return d;
  }
  std::uint64_t u = 0;
  for (int i = size - 1; i >= 0; --i)
  {
    u = (u << 8) | ordered[i];
  }
  if (IsSignedType(type) && (u >> (8 * size - 1)) != 0)
  {
    return static_cast<double>(static_cast<std::int64_t>(u) - (std::int64_t(1) << (8 * size)));
  }
  return static_cast<double>(u);
}

bool IsFaceIndexList(const Element& element, const Property& property)
{
  return element.Name == "face" && property.IsList &&
    (property.Name == "vertex_indices" || property.Name == "vertex_index");
}
}

//------------------------------------------------------------------------------
std::string CheckPLYFile(const std::string& path)
{
  Reader in(path);
  if (!in.IsOpen())
  {
    return "the file cannot be opened";
  }
  std::string line;
  if (!in.Line(line) || line != "ply")
  {
    return "not a PLY file (it does not start with 'ply')";
  }
  std::string format;
  std::vector<Element> elements;
  bool ended = false;
  int lineNumber = 1;
  while (!ended && in.Line(line))
  {
    ++lineNumber;
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    const std::string where = "header line " + std::to_string(lineNumber) + ": ";
    if (keyword == "format")
    {
      std::string version;
      words >> format >> version;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
      {
        return where + "unknown format '" + format + "'";
      }
    }
    else if (keyword == "element")
    {
      Element element;
      if (!(words >> element.Name >> element.Count) || element.Count < 0)
      {
        return where + "an element needs a name and a count that is not negative";
      }
      elements.push_back(element);
    }
    else if (keyword == "property")
    {
      Property property;
      std::string type;
      words >> type;
      if (type == "list")
      {
        property.IsList = true;
        words >> property.CountType >> property.Type >> property.Name;
        if (TypeSize(property.CountType) == 0 || IsFloatType(property.CountType))
        {
          return where + "a list's count type must be an integer type";
        }
      }
      else
      {
        property.Type = type;
        words >> property.Name;
      }
      if (TypeSize(property.Type) == 0 || property.Name.empty())
      {
        return where + "unknown property type '" + property.Type + "'";
      }
      if (elements.empty())
      {
        return where + "a property before any element";
      }
      elements.back().Properties.push_back(property);
    }
    else if (keyword == "end_header")
    {
      ended = true;
    }
    else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty())
    {
      return where + "unknown keyword '" + keyword + "'";
    }
  }
  if (!ended)
  {
    return "the header has no end_header line";
  }
  if (format.empty())
  {
    return "the header has no format line";
  }

  long long vertices = 0;
  for (const auto& element : elements)
  {
    if (element.Name == "vertex")
    {
      vertices = element.Count;
    }
  }
  const bool ascii = format == "ascii";
  const bool bigEndian = format == "binary_big_endian";
  std::string word;
  unsigned char bytes[8];
  // Reads one value of a type: false when the file ends first or an ASCII word is not a number.
  const auto next = [&](const std::string& type, double& value)
  {
    if (ascii)
    {
      if (!in.Word(word))
      {
        return false;
      }
      char* end = nullptr;
      value = std::strtod(word.c_str(), &end);
      return end == word.c_str() + word.size();
    }
    if (!in.Read(bytes, static_cast<std::size_t>(TypeSize(type))))
    {
      return false;
    }
    value = Decode(bytes, type, bigEndian);
    return true;
  };
  for (const auto& element : elements)
  {
    const std::string ends = "the file ends early: element '" + element.Name + "' (" +
      std::to_string(element.Count) + " declared) stops at ";
    for (long long k = 0; k < element.Count; ++k)
    {
      for (const auto& property : element.Properties)
      {
        double value = 0.0;
        if (!property.IsList)
        {
          if (!next(property.Type, value))
          {
            return ends + std::to_string(k);
          }
          continue;
        }
        if (!next(property.CountType, value) || value < 0.0)
        {
          return ends + std::to_string(k);
        }
        const long long n = static_cast<long long>(value);
        for (long long i = 0; i < n; ++i)
        {
          if (!next(property.Type, value))
          {
            return ends + std::to_string(k);
          }
          if (IsFaceIndexList(element, property) && (value < 0.0 || value >= vertices))
          {
            std::ostringstream what;
            what << "face " << k << " refers to vertex " << value << " but the file has "
                 << vertices << " vertices";
            return what.str();
          }
        }
      }
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string CheckSTLFile(const std::string& path)
{
  Reader in(path);
  if (!in.IsOpen())
  {
    return "the file cannot be opened";
  }
  unsigned char header[84];
  std::size_t size = 0;
  while (size < sizeof(header) && in.Peek() >= 0)
  {
    header[size++] = static_cast<unsigned char>(in.Get());
  }
  const std::uint64_t total = vtksys::SystemTools::FileLength(path);
  std::size_t start = 0;
  while (start < size && std::isspace(header[start]))
  {
    ++start;
  }
  const bool solid = size - start >= 5 && std::memcmp(header + start, "solid", 5) == 0;
  if (size == sizeof(header))
  {
    const std::uint64_t triangles = static_cast<std::uint64_t>(header[80]) |
      (static_cast<std::uint64_t>(header[81]) << 8) |
      (static_cast<std::uint64_t>(header[82]) << 16) |
      (static_cast<std::uint64_t>(header[83]) << 24);
    const std::uint64_t expected = 84 + 50 * triangles;
    if (expected == total)
    {
      return std::string();
    }
    if (!solid)
    {
      return "a binary STL whose header counts " + std::to_string(triangles) + " triangles needs " +
        std::to_string(expected) + " bytes, and the file has " + std::to_string(total) +
        " (truncated or corrupt)";
    }
  }
  return solid ? std::string() : "not an STL file (too short, and no 'solid' at its start)";
}
}
