// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
//
// What the fuzz targets share: the input written to a file of this process (the readers
// take file names), and VTK's error output silenced (libFuzzer runs millions of inputs).
#ifndef ToonFuzzSupport_h
#define ToonFuzzSupport_h

#include "vtkObject.h"
#include "vtkOutputWindow.h"

#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

namespace toonfuzz
{
/// Writes the input to <tmp>/toonvtk-fuzz-<pid>.<extension> and returns that path.
inline const std::string& WriteInput(const char* extension, const uint8_t* data, size_t size)
{
  static std::string path;
  const char* folder = std::getenv("TMPDIR");
  path = std::string(folder && *folder ? folder : "/tmp") + "/toonvtk-fuzz-" +
    std::to_string(getpid()) + "." + extension;
  if (FILE* file = std::fopen(path.c_str(), "wb"))
  {
    if (size > 0)
    {
      std::fwrite(data, 1, size, file);
    }
    std::fclose(file);
  }
  return path;
}

/// No VTK error or warning text on the terminal.
inline bool SilenceVTK()
{
  vtkObject::GlobalWarningDisplayOff();
  vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
  return true;
}
}

#endif
