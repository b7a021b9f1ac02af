// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonRenderOutputWindow
 * @brief   Collects VTK's error and warning messages so that toon-render can report each
 *          problem as one line.
 *
 * VTK prints an error as several lines ("ERROR: In <source file>, line <n>", then
 * "<class> (<address>): <message>", then a blank line), and vtkLogger prints a copy of it.
 * Install() makes an instance of this class VTK's output window (vtkOutputWindow::SetInstance)
 * and turns vtkLogger's copy on stderr off; from then on nothing of VTK's reaches stderr, and
 * every error and warning is kept here, turned into one line by OneLine().
 *
 * Errors that an algorithm reports through an ErrorEvent observer do not reach the output
 * window; Watch() adds such observers to an algorithm (a reader, a filter) and routes its
 * ErrorEvent and WarningEvent here as well, so that both paths end in the same lists.
 *
 * Plain text (vtkOutputWindow::DisplayText) and debug text are dropped, unless Verbose is on,
 * in which case warnings and plain text are also echoed to stderr as
 * "toon-render: vtk: <line>".
 */
#ifndef vtkToonRenderOutputWindow_h
#define vtkToonRenderOutputWindow_h

#include "vtkOutputWindow.h"

#include <string>
#include <vector>

class vtkToonRenderOutputWindow : public vtkOutputWindow
{
public:
  static vtkToonRenderOutputWindow* New();
  vtkTypeMacro(vtkToonRenderOutputWindow, vtkOutputWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Makes a new instance VTK's output window and silences vtkLogger on stderr.
   * Returns the instance (VTK's output window holds a reference).
   */
  static vtkToonRenderOutputWindow* Install();

  void DisplayText(const char* text) override;
  void DisplayErrorText(const char* text) override;
  void DisplayWarningText(const char* text) override;
  void DisplayGenericWarningText(const char* text) override;
  void DisplayDebugText(const char* text) override;

  /**
   * Routes the object's ErrorEvent and WarningEvent to this window.
   */
  void Watch(vtkObject* object);

  ///@{
  /**
   * The errors and warnings since the last Clear(), one line each, oldest first.
   */
  const std::vector<std::string>& GetErrors() const { return this->Errors; }
  const std::vector<std::string>& GetWarnings() const { return this->Warnings; }
  bool HasErrors() const { return !this->Errors.empty(); }
  void Clear();
  ///@}

  ///@{
  /**
   * Echo warnings and plain text to stderr (they are still collected). Default off.
   */
  vtkSetMacro(Verbose, bool);
  vtkGetMacro(Verbose, bool);
  ///@}

  /**
   * One line from a VTK message: drops the "ERROR: In <file>, line <n>" line and the
   * "<class> (<address>): " prefix, joins the remaining lines with spaces and collapses runs
   * of white space. "ERROR: In a.cxx, line 3\nvtkXMLDataParser (0x1f): Error parsing XML\n\n"
   * becomes "Error parsing XML".
   */
  static std::string OneLine(const std::string& message);

protected:
  vtkToonRenderOutputWindow() = default;
  ~vtkToonRenderOutputWindow() override = default;

private:
  vtkToonRenderOutputWindow(const vtkToonRenderOutputWindow&) = delete;
  void operator=(const vtkToonRenderOutputWindow&) = delete;

  void OnEvent(vtkObject* caller, unsigned long event, void* callData);
  void Echo(const std::string& line) const;

  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
  bool Verbose = false;
};

#endif
