// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
//
// libFuzzer target: toon-render's own checks of PLY and STL files (ToonRenderFileChecks),
// which stand before VTK's readers because those crash or abort on some broken files. The
// first byte chooses the check (even: PLY, odd: STL), the rest is the file.
#include "ToonRenderFileChecks.h"

#include "ToonFuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  if (size == 0)
  {
    return 0;
  }
  const bool ply = (data[0] & 1) == 0;
  const std::string& path = toonfuzz::WriteInput(ply ? "ply" : "stl", data + 1, size - 1);
  const std::string problem =
    ply ? toonrender::CheckPLYFile(path) : toonrender::CheckSTLFile(path);
  (void)problem;
  return 0;
}
