// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonRemoveDuplicateFaces
 * @brief   Removes polygons that repeat an earlier polygon's points, so that coincident copies
 *          of one face count once.
 *
 * Input: vtkPolyData. Two polygons are duplicates when they use the same point ids, in any
 * order or winding (a triangle (0, 1, 2) and a triangle (2, 1, 0) are one face). Ids are
 * compared, not coordinates: merge coincident points first (vtkStaticCleanPolyData) to find
 * copies that have points of their own. The first polygon of each set of duplicates is kept,
 * with its cell data; the later ones are dropped.
 *
 * Output: the input's points, point data, vertices, lines and strips unchanged (shared, not
 * copied), and its polygons without the duplicates. Cell data follows the kept cells. When
 * there is no duplicate the output is a shallow copy of the input, so the filter costs one pass
 * over the polygons (grouped by smallest point id, no tree) on surfaces that need nothing.
 * GetNumberOfRemovedFaces() says how many polygons the last run dropped.
 *
 * This is the one place where the topology surfaces of ToonVTK lose their duplicates:
 * vtkToonSurfaceFilter's topology stage and vtkToonOutlineActor's both use MarkDuplicates(), so
 * that an edge used by a face and its copy is not classified as non-manifold. Empty input gives
 * empty output.
 */
#ifndef vtkToonRemoveDuplicateFaces_h
#define vtkToonRemoveDuplicateFaces_h

#include "ToonVTKFiltersToonModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <vector> // For MarkDuplicates

class vtkCellArray;

class TOONVTKFILTERSTOON_EXPORT vtkToonRemoveDuplicateFaces : public vtkPolyDataAlgorithm
{
public:
  static vtkToonRemoveDuplicateFaces* New();
  vtkTypeMacro(vtkToonRemoveDuplicateFaces, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * How many polygons the last run removed. 0 before the first run.
   */
  vtkGetMacro(NumberOfRemovedFaces, vtkIdType);

  /**
   * Sets duplicate[i] to 1 for every polygon i of polygons that repeats the point ids of an
   * earlier polygon (any order), 0 otherwise, and returns how many were marked. Ids must lie in
   * [0, numberOfPoints). duplicate is resized to the number of polygons.
   */
  static vtkIdType MarkDuplicates(vtkCellArray* polygons,
    vtkIdType numberOfPoints,
    std::vector<unsigned char>& duplicate);

protected:
  vtkToonRemoveDuplicateFaces();
  ~vtkToonRemoveDuplicateFaces() override;

  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  vtkIdType NumberOfRemovedFaces = 0;

private:
  vtkToonRemoveDuplicateFaces(const vtkToonRemoveDuplicateFaces&) = delete;
  void operator=(const vtkToonRemoveDuplicateFaces&) = delete;
};

#endif
