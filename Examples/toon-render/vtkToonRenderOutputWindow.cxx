// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonRenderOutputWindow.h"

#include "ToonRenderCrashGuard.h"

#include "vtkCommand.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"

#include <iostream>
#include <regex>
#include <sstream>

vtkStandardNewMacro(vtkToonRenderOutputWindow);

//------------------------------------------------------------------------------
vtkToonRenderOutputWindow* vtkToonRenderOutputWindow::Install()
{
  vtkNew<vtkToonRenderOutputWindow> window;
  vtkOutputWindow::SetInstance(window);
  // vtkOutputWindowDisplayErrorText() also logs each message through vtkLogger, which
  // writes to stderr on its own; the output window is the one place that sees them all.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  return window;
}

//------------------------------------------------------------------------------
void vtkToonRenderOutputWindow::DisplayText(const char* text)
{
  if (this->Verbose && text)
  {
    this->Echo(OneLine(text));
  }
}

//------------------------------------------------------------------------------
void vtkToonRenderOutputWindow::DisplayErrorText(const char* text)
{
  this->Errors.push_back(OneLine(text ? text : ""));
  toonrender::crashguard::SetLastError(this->Errors.back());
}

//------------------------------------------------------------------------------
void vtkToonRenderOutputWindow::DisplayWarningText(const char* text)
{
  this->Warnings.push_back(OneLine(text ? text : ""));
  if (this->Verbose)
  {
    this->Echo(this->Warnings.back());
  }
}

//------------------------------------------------------------------------------
void vtkToonRenderOutputWindow::DisplayGenericWarningText(const char* text)
{
  this->DisplayWarningText(text);
}

//------------------------------------------------------------------------------
void vtkToonRenderOutputWindow::DisplayDebugText(const char*) {}

//------------------------------------------------------------------------------
void vtkToonRenderOutputWindow::Watch(vtkObject* object)
{
  if (object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this, &vtkToonRenderOutputWindow::OnEvent);
    object->AddObserver(vtkCommand::WarningEvent, this, &vtkToonRenderOutputWindow::OnEvent);
  }
}

//------------------------------------------------------------------------------
void vtkToonRenderOutputWindow::OnEvent(vtkObject*, unsigned long event, void* callData)
{
  const char* text = static_cast<const char*>(callData);
  if (event == vtkCommand::ErrorEvent)
  {
    this->DisplayErrorText(text);
  }
  else
  {
    this->DisplayWarningText(text);
  }
}

//------------------------------------------------------------------------------
void vtkToonRenderOutputWindow::Clear()
{
  this->Errors.clear();
  this->Warnings.clear();
}

//------------------------------------------------------------------------------
std::string vtkToonRenderOutputWindow::OneLine(const std::string& message)
{
  static const std::regex location("^(ERROR|Warning|Generic Warning|Debug): In .*, line [0-9]+$");
  static const std::regex sender("^[A-Za-z_][A-Za-z0-9_:]* \\((0x)?[0-9a-fA-F]+\\): ");
  std::istringstream lines(message);
  std::string line;
  std::string joined;
  bool first = true;
  while (std::getline(lines, line))
  {
    if (std::regex_match(line, location))
    {
      continue;
    }
    if (first)
    {
      line = std::regex_replace(line, sender, "", std::regex_constants::format_first_only);
    }
    joined += " " + line;
    first = false;
  }
  std::string result;
  for (char c : joined)
  {
    const bool space = c == ' ' || c == '\t' || c == '\r' || c == '\n';
    if (!space)
    {
      result += c;
    }
    else if (!result.empty() && result.back() != ' ')
    {
      result += ' ';
    }
  }
  while (!result.empty() && result.back() == ' ')
  {
    result.pop_back();
  }
  return result;
}

//------------------------------------------------------------------------------
void vtkToonRenderOutputWindow::Echo(const std::string& line) const
{
  if (!line.empty())
  {
    std::cerr << "toon-render: vtk: " << line << std::endl;
  }
}

//------------------------------------------------------------------------------
void vtkToonRenderOutputWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Errors: " << this->Errors.size() << "\n";
  os << indent << "Warnings: " << this->Warnings.size() << "\n";
  os << indent << "Verbose: " << this->Verbose << "\n";
}
