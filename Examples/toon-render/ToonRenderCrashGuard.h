// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The last line of defence of toon-render's promise of one error line and no core dump.
 *
 * Some failures inside VTK end the process instead of reporting an error: VTK's X render
 * window calls abort() when it cannot make a GLX context, and some readers crash on files
 * they do not expect. Install() sets handlers for SIGABRT, SIGSEGV, SIGBUS, SIGFPE and SIGILL
 * that print "toon-render: error: crashed while <step>: <VTK's last error>", remove the
 * temporary picture if one is being written, and end the process with exit code 1 (no core
 * dump). The handlers only call async-signal-safe functions (write, unlink, _exit), on text
 * copied into fixed buffers beforehand by SetStep(), SetLastError() and SetTemporaryFile().
 *
 * The readers are still guarded against the bad files known to crash them (see
 * ToonRenderFileChecks.h); this is for the ones nobody has found yet.
 */
#ifndef ToonRenderCrashGuard_h
#define ToonRenderCrashGuard_h

#include <string>

namespace toonrender
{
namespace crashguard
{
void Install();
void SetStep(const std::string& step);
void SetLastError(const std::string& error);
void SetTemporaryFile(const std::string& path);
}
}

#endif
