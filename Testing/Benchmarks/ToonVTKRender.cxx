// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
// toon-vtk-render: plain VTK drawing a .vtp file, with nothing of ToonVTK: the reader,
// vtkPolyDataNormals, a vtkPolyDataMapper, one offscreen render at toon-render's default size
// (800x480) and a PNG. toon-bench's toon-render rows run it beside toon-render, as the "plain
// VTK" whose peak memory issue 9 compares the silhouette's with (toon-render --plain runs
// ToonVTK's surface filter, which also builds the topology surface and its edge table).
//
//   toon-vtk-render FILE.vtp OUT.png
#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLPolyDataReader.h"

#include <cstdlib>
#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::cerr << "usage: toon-vtk-render FILE.vtp OUT.png" << std::endl;
    return EXIT_FAILURE;
  }
  vtkNew<vtkXMLPolyDataReader> reader;
  if (!reader->CanReadFile(argv[1]))
  {
    std::cerr << "toon-vtk-render: cannot read " << argv[1] << " as a .vtp file" << std::endl;
    return EXIT_FAILURE;
  }
  reader->SetFileName(argv[1]);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(normals->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(800, 480);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  window->Render();
  vtkNew<vtkWindowToImageFilter> picture;
  picture->SetInput(window);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(picture->GetOutputPort());
  writer->SetFileName(argv[2]);
  writer->Write();
  return writer->GetErrorCode() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
