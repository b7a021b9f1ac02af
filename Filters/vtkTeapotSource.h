// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkTeapotSource
 * @brief   The Utah teapot: Martin Newell's 32 bicubic Bezier patches, tessellated into
 *          triangles with analytic normals.
 *
 * The classic public-domain data set of 306 control points and 32 patches: rim (4 patches),
 * body (8), handle (4), spout (4), lid (8) and bottom (4). Each patch is sampled at
 * (Resolution + 1) x (Resolution + 1) parameter values, so that each side of a patch is cut into
 * Resolution segments, and each cell of that grid gives two triangles. Triangles that collapse
 * to a line at the poles of the lid and the bottom are left out.
 *
 * Point normals ("Normals", float, the active normals) are computed from the patch: the
 * normalized cross product of the partial derivatives dP/du and dP/dv. Where that cross product
 * vanishes (the poles on top of the lid knob and under the bottom, where a whole patch side
 * collapses to one point), the normal is taken a small step inside the patch. Normals and the
 * triangles' winding both face out of the pot.
 *
 * Newell's data has Z up. The output is turned so that +Y is up, the VTK convention:
 * (x, y, z) becomes (x, z, -y). The spout points along +X and the handle along -X. The surface
 * then spans about x in [-3, 3.434] (handle to spout tip), y in [0, 3.15] (bottom to knob) and
 * z in [-2, 2] before centring.
 *
 * The int cell array "PatchId" holds each triangle's patch, 0 to 31 in Newell's order (rim 0-3,
 * body 4-11, handle 12-15, spout 16-19, lid 20-27, bottom 28-31).
 *
 * The teapot is not a closed surface: the lid does not meet the rim, and the handle and the
 * spout are open tubes that pass through the body's wall instead of being joined to it (the
 * handle's lower end touches the body at one point).
 */
#ifndef vtkTeapotSource_h
#define vtkTeapotSource_h

#include "ToonVTKFiltersToonModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class TOONVTKFILTERSTOON_EXPORT vtkTeapotSource : public vtkPolyDataAlgorithm
{
public:
  static vtkTeapotSource* New();
  vtkTypeMacro(vtkTeapotSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The range of Resolution, and the number of patches of Newell's data.
   */
  static constexpr int MinimumResolution = 1;
  static constexpr int MaximumResolution = 64;
  static constexpr int NumberOfPatches = 32;

  ///@{
  /**
   * The number of segments along each side of each patch. Each patch gives
   * (Resolution + 1)^2 points (before merging) and 2 Resolution^2 triangles (fewer at the
   * poles). Default 8, clamped to [MinimumResolution, MaximumResolution] = [1, 64].
   */
  vtkSetClampMacro(Resolution, int, MinimumResolution, MaximumResolution);
  vtkGetMacro(Resolution, int);
  ///@}

  ///@{
  /**
   * Whether points that coincide along the seams between patches are merged into one, so that
   * neighbouring patches share points and the surface is connected there (vtkStaticCleanPolyData
   * with a tiny absolute tolerance). When off, every patch has its own points. Default on.
   */
  vtkSetMacro(MergePoints, vtkTypeBool);
  vtkGetMacro(MergePoints, vtkTypeBool);
  vtkBooleanMacro(MergePoints, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Whether the output is moved so that the centre of its bounding box is the origin.
   * When off, the bottom rests on y = 0 and the lid's axis is the y axis. Default on.
   */
  vtkSetMacro(Centered, vtkTypeBool);
  vtkGetMacro(Centered, vtkTypeBool);
  vtkBooleanMacro(Centered, vtkTypeBool);
  ///@}

protected:
  vtkTeapotSource();
  ~vtkTeapotSource() override;

  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int Resolution = 8;
  vtkTypeBool MergePoints = 1;
  vtkTypeBool Centered = 1;

private:
  vtkTeapotSource(const vtkTeapotSource&) = delete;
  void operator=(const vtkTeapotSource&) = delete;
};

#endif
