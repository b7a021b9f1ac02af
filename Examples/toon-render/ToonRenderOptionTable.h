// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * toonrender::OptionTable(): every command-line option of toon-render, in the order --help
 * lists them: how it is written, what it does, how its value is read into Options, and how
 * its default is shown. The parser and the help text both read this one table.
 */
#ifndef ToonRenderOptionTable_h
#define ToonRenderOptionTable_h

#include <functional>
#include <string>
#include <vector>

namespace toonrender
{
struct Options;

struct OptionSpec
{
  const char* Long;
  const char* Short; // nullptr: none
  const char* Value; // nullptr: a flag without a value
  const char* Group;
  std::string Help;
  std::function<void(Options&, const std::string&)> Apply;
  std::function<std::string(const Options&)> Default; // nullptr: none shown
};

const std::vector<OptionSpec>& OptionTable();
}

#endif
