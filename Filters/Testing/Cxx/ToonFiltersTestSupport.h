// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Helpers shared by the Filters tests: a failure counter that says what went wrong, a count
 * of the errors a vtkTest::ErrorObserver caught, and files written to the test's temporary
 * directory.
 */
#ifndef ToonFiltersTestSupport_h
#define ToonFiltersTestSupport_h

#include "vtkTestErrorObserver.h"
#include "vtkTestUtilities.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

namespace toon_test
{
/**
 * Counts failed checks; each failure is printed with what was expected.
 */
class Status
{
public:
  bool Check(bool ok, const std::string& what)
  {
    if (!ok)
    {
      std::cerr << "FAILED: " << what << std::endl;
      ++this->Failures;
    }
    return ok;
  }

  template<typename T, typename U>
  bool Equal(const T& got, const U& expected, const std::string& what)
  {
    const bool ok = got == expected;
    if (!ok)
    {
      std::cerr << "FAILED: " << what << ": got " << got << ", expected " << expected << std::endl;
      ++this->Failures;
    }
    return ok;
  }

  bool Near(double got, double expected, double tolerance, const std::string& what)
  {
    const bool ok = std::abs(got - expected) <= tolerance;
    if (!ok)
    {
      std::cerr << "FAILED: " << what << ": got " << got << ", expected " << expected << " within "
                << tolerance << std::endl;
      ++this->Failures;
    }
    return ok;
  }

  int Failures = 0;

  int Result() const { return this->Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE; }
};

/**
 * How many vtkErrorMacro messages the observer caught: each one starts with "ERROR: In ".
 */
inline int CountErrors(vtkTest::ErrorObserver* observer)
{
  const std::string messages = observer->GetErrorMessage();
  int count = 0;
  for (auto at = messages.find("ERROR: In "); at != std::string::npos;
       at = messages.find("ERROR: In ", at + 1))
  {
    ++count;
  }
  return count;
}

/**
 * The directory given with -T (or VTK_TEMP_DIR), where tests may write files.
 */
inline std::string TemporaryDirectory(int argc, char* argv[])
{
  std::unique_ptr<char[]> directory(
    vtkTestUtilities::GetArgOrEnvOrDefault("-T", argc, argv, "VTK_TEMP_DIR", "Testing/Temporary"));
  return directory.get();
}

/**
 * Writes contents, byte for byte, to directory/name and returns the path.
 */
inline std::string WriteFile(const std::string& directory,
  const std::string& name,
  const std::string& contents)
{
  const std::string path = directory + "/" + name;
  std::ofstream file(path, std::ios::out | std::ios::binary | std::ios::trunc);
  file << contents;
  return path;
}
}

#endif
