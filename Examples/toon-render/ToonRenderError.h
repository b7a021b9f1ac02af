// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * toonrender::Error: a problem that ends toon-render with one line on stderr,
 * "toon-render: error: <what>", and a non-zero exit code: Usage (2) for a bad
 * command line, Failure (1) for everything else (bad input, rendering, writing).
 * The message names the problem and the file or option it is about.
 */
#ifndef ToonRenderError_h
#define ToonRenderError_h

#include <stdexcept>
#include <string>

namespace toonrender
{
class Error : public std::runtime_error
{
public:
  enum ExitCodes
  {
    Failure = 1,
    Usage = 2
  };

  explicit Error(const std::string& what, int exitCode = Failure)
    : std::runtime_error(what)
    , ExitCode(exitCode)
  {
  }

  int GetExitCode() const { return this->ExitCode; }

private:
  int ExitCode;
};

/// Quotes a file name or a value for a message: 'name'.
inline std::string Quote(const std::string& text)
{
  return "'" + text + "'";
}
}

#endif
