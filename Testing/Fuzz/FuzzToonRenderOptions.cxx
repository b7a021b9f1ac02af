// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
//
// libFuzzer target: toon-render's command line. The input's lines are the arguments. Any
// command line must give Options or a toonrender::Error (one message, an exit code); any
// other exception or a crash is a bug. --config is left out: it reads files.
#include "ToonRenderError.h"
#include "ToonRenderOptions.h"

#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  std::vector<std::string> arguments{ "toon-render" };
  std::string current;
  for (size_t i = 0; i < size && arguments.size() < 64; ++i)
  {
    if (data[i] == '\n')
    {
      arguments.push_back(current);
      current.clear();
    }
    else if (data[i] != '\0')
    {
      current += static_cast<char>(data[i]);
    }
  }
  arguments.push_back(current);
  std::vector<char*> argv;
  for (auto& argument : arguments)
  {
    if (argument.find("--config") != std::string::npos)
    {
      return 0;
    }
    argv.push_back(&argument[0]);
  }
  argv.push_back(nullptr);
  try
  {
    toonrender::Options options =
      toonrender::ParseOptions(static_cast<int>(arguments.size()), argv.data());
    (void)options;
  }
  catch (const toonrender::Error& error)
  {
    (void)error.GetExitCode();
  }
  return 0;
}
