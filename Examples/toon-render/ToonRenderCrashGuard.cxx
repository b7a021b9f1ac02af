// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ToonRenderCrashGuard.h"

#include <algorithm>
#include <csignal>
#include <cstring>
#include <unistd.h>

namespace toonrender
{
namespace crashguard
{
namespace
{
constexpr std::size_t BufferSize = 4096;
char Step[BufferSize] = "";
char LastError[BufferSize] = "";
char TemporaryFile[BufferSize] = "";

void Copy(char* buffer, const std::string& text)
{
  const std::size_t n = std::min(text.size(), BufferSize - 1);
  std::memcpy(buffer, text.data(), n);
  buffer[n] = '\0';
}

void Write(const char* text)
{
  const std::size_t n = std::strlen(text);
  if (n > 0 && ::write(STDERR_FILENO, text, n) < 0)
  {
    return;
  }
}

extern "C" void OnFatalSignal(int signal)
{
  if (TemporaryFile[0])
  {
    ::unlink(TemporaryFile);
  }
  Write("toon-render: error: crashed");
  if (Step[0])
  {
    Write(" while ");
    Write(Step);
  }
  Write(signal == SIGABRT ? " (VTK aborted)" : " (a fatal signal)");
  if (LastError[0])
  {
    Write(": ");
    Write(LastError);
  }
  Write("\n");
  ::_exit(1);
}
}

//------------------------------------------------------------------------------
void Install()
{
  struct sigaction action;
  std::memset(&action, 0, sizeof(action));
  action.sa_handler = OnFatalSignal;
  sigemptyset(&action.sa_mask);
  for (int signal : { SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL })
  {
    sigaction(signal, &action, nullptr);
  }
}

//------------------------------------------------------------------------------
void SetStep(const std::string& step)
{
  Copy(Step, step);
}

//------------------------------------------------------------------------------
void SetLastError(const std::string& error)
{
  Copy(LastError, error);
}

//------------------------------------------------------------------------------
void SetTemporaryFile(const std::string& path)
{
  Copy(TemporaryFile, path);
}
}
}
