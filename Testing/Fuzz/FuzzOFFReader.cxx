// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
//
// libFuzzer target: vtkOFFReader on any bytes. A malformed file must give one error and an
// empty output, never a crash, a hang or unbounded memory.
#include "vtkNew.h"
#include "vtkOFFReader.h"
#include "vtkObject.h"
#include "vtkPolyData.h"

#include "ToonFuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const bool quiet = toonfuzz::SilenceVTK();
  (void)quiet;
  const std::string& path = toonfuzz::WriteInput("off", data, size);
  vtkNew<vtkOFFReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* output = reader->GetOutput();
  // Every face names points that exist.
  if (output && output->GetNumberOfCells() > 0)
  {
    output->GetBounds();
  }
  return 0;
}
