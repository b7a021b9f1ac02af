// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonDistanceMapping
 * @brief   Maps a camera distance to a value clamped to [Minimum, Maximum].
 *
 * One mapping turns the distance from the camera to an actor into the number of
 * shading bands (vtkDistanceBinnedToonPainter) or into an outline width in pixels
 * (the silhouette and hull outline actors). It is the only place where such a
 * value is computed; everything else reads it from here.
 *
 * Three modes:
 * - InverseDistance (default), the original design's N = K / d;
 * - Linear: Maximum at NearDistance falling linearly to Minimum at FarDistance;
 * - Logarithmic: X-Toon's detail axis D = 1 - log(d / near) / log(far / near)
 *   (Barla et al., NPAR 2006), mapped to [Minimum, Maximum].
 *
 * The result is always clamped to [Minimum, Maximum]. Degenerate input gives a
 * defined value, never NaN: a distance of 0 (or less) counts as nearest and gives
 * Maximum, a NaN or infinite distance counts as farthest and gives Minimum.
 * FarDistance <= NearDistance makes Linear and Logarithmic a step at NearDistance.
 *
 * Quantize() rounds a mapped value to the nearest integer inside the clamp range:
 * the band count used when smooth transitions are off.
 *
 * Distances are in the unit of the vtkToonDistanceReference they are measured with (world
 * units by default, or scene sizes), which also says where they are measured to.
 * vtkDistanceBinnedToonPainter evaluates the same mapping in its fragment shader
 * (glsl/vtkToonBandsDec.glsl mirrors Evaluate() and Quantize()).
 */
#ifndef vtkToonDistanceMapping_h
#define vtkToonDistanceMapping_h

#include "ToonVTKRenderingToonModule.h" // For export macro
#include "vtkObject.h"

class TOONVTKRENDERINGTOON_EXPORT vtkToonDistanceMapping : public vtkObject
{
public:
  static vtkToonDistanceMapping* New();
  vtkTypeMacro(vtkToonDistanceMapping, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MappingModes
  {
    InverseDistance = 0,
    Linear = 1,
    Logarithmic = 2
  };

  ///@{
  /**
   * How distance turns into a value. Default InverseDistance (K / d).
   */
  vtkSetClampMacro(Mode, int, InverseDistance, Logarithmic);
  vtkGetMacro(Mode, int);
  void SetModeToInverseDistance() { this->SetMode(InverseDistance); }
  void SetModeToLinear() { this->SetMode(Linear); }
  void SetModeToLogarithmic() { this->SetMode(Logarithmic); }
  const char* GetModeAsString() const;
  ///@}

  ///@{
  /**
   * K of the InverseDistance mode: the value at distance 1. Default 20.
   * Must be positive; a non-positive or non-finite K is refused with a warning.
   */
  void SetK(double k);
  vtkGetMacro(K, double);
  ///@}

  ///@{
  /**
   * Distances where the Linear and Logarithmic modes reach Maximum (near) and
   * Minimum (far), in the distance unit. Defaults 1 and 100. Both must be positive and
   * finite: zero, negative or non-finite values are refused with a warning, and
   * the old value stays.
   */
  void SetNearDistance(double d);
  vtkGetMacro(NearDistance, double);
  void SetFarDistance(double d);
  vtkGetMacro(FarDistance, double);
  ///@}

  ///@{
  /**
   * The clamp range of the result. Defaults 2 and 8. Minimum must not be
   * negative; a Maximum below Minimum is raised to Minimum with a warning
   * (and the other way round).
   */
  void SetMinimum(double v);
  vtkGetMacro(Minimum, double);
  void SetMaximum(double v);
  vtkGetMacro(Maximum, double);
  void SetRange(double minimum, double maximum);
  ///@}

  /**
   * The mapped value at distance d, clamped to [Minimum, Maximum]. Never NaN.
   */
  double Evaluate(double distance) const;

  /**
   * Evaluate(distance) rounded to the nearest integer, kept inside
   * [ceil(Minimum), floor(Maximum)] where that range holds an integer.
   */
  int Quantize(double distance) const;

  /**
   * Copies every setting from another mapping.
   */
  void DeepCopy(vtkToonDistanceMapping* other);

protected:
  vtkToonDistanceMapping() = default;
  ~vtkToonDistanceMapping() override = default;

  int Mode = InverseDistance;
  double K = 20.0;
  double NearDistance = 1.0;
  double FarDistance = 100.0;
  double Minimum = 2.0;
  double Maximum = 8.0;

private:
  vtkToonDistanceMapping(const vtkToonDistanceMapping&) = delete;
  void operator=(const vtkToonDistanceMapping&) = delete;
};

#endif
