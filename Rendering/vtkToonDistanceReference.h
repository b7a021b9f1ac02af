// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonDistanceReference
 * @brief   Where a prop's camera distance is measured to, and in which unit.
 *
 * The band count of the painter and the width of an outline both come from one number: the
 * distance from the camera to a reference point of the prop, in a distance unit. This object
 * is that number's definition. The painter (vtkDistanceBinnedToonPainter) and the outline
 * actors (vtkToonOutlineActor) each have one and may share one, so that toon-render, the
 * ParaView representation and a Python script compute the same distances.
 *
 * The reference point:
 * - by default (ReferencePoint BoundsCenter) the centre of the prop's bounds;
 * - with ReferencePoint Origin, the world position of the prop's model origin;
 * - with bounds set from outside (SetBounds()), the centre of those bounds, whatever the prop.
 *   A host that shows one dataset split over several props or processes (ParaView under MPI)
 *   sets the bounds of the whole dataset, so every piece is measured to the same point.
 *
 * The unit:
 * - WorldUnits (default): distances in world coordinates;
 * - SceneSizeUnits: distances divided by a scene size, so one mapping fits data in
 *   millimetres and in kilometres alike. The scene size is SetSceneSize() when positive,
 *   else the diagonal of the bounds set from outside, else the diagonal of the prop's own
 *   bounds (the length of its bounding box).
 *
 * Degenerate cases: a prop with no valid bounds is measured to its origin, and a scene size
 * of zero (a single point) counts as 1. Distances are NaN only without a prop or a camera.
 *
 * Changing any setting calls Modified(); users of the reference (painter, outlines) read it
 * before every draw, so a change shows in the next render without rebuilding a shader.
 */
#ifndef vtkToonDistanceReference_h
#define vtkToonDistanceReference_h

#include "ToonVTKRenderingToonModule.h" // For export macro
#include "vtkObject.h"

class vtkCamera;
class vtkMatrix4x4;
class vtkProp3D;

class TOONVTKRENDERINGTOON_EXPORT vtkToonDistanceReference : public vtkObject
{
public:
  static vtkToonDistanceReference* New();
  vtkTypeMacro(vtkToonDistanceReference, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Which point of a prop is measured to when no bounds are set from outside.
  enum ReferencePoints
  {
    BoundsCenter = 0,
    Origin = 1
  };

  /// The unit distances are given in.
  enum Units
  {
    WorldUnits = 0,
    SceneSizeUnits = 1
  };

  ///@{
  /**
   * The point of each prop measured to, when no bounds are set from outside. Default
   * BoundsCenter.
   */
  vtkSetClampMacro(ReferencePoint, int, BoundsCenter, Origin);
  vtkGetMacro(ReferencePoint, int);
  void SetReferencePointToBoundsCenter() { this->SetReferencePoint(BoundsCenter); }
  void SetReferencePointToOrigin() { this->SetReferencePoint(Origin); }
  const char* GetReferencePointAsString() const;
  ///@}

  ///@{
  /**
   * The distance unit. Default WorldUnits.
   */
  vtkSetClampMacro(Unit, int, WorldUnits, SceneSizeUnits);
  vtkGetMacro(Unit, int);
  void SetUnitToWorld() { this->SetUnit(WorldUnits); }
  void SetUnitToSceneSize() { this->SetUnit(SceneSizeUnits); }
  const char* GetUnitAsString() const;
  ///@}

  ///@{
  /**
   * Bounds set from outside, in world coordinates (xmin, xmax, ymin, ymax, zmin, zmax):
   * their centre becomes every prop's reference point and their diagonal the scene size.
   * Bounds that are not valid (uninitialized, NaN or infinite, a minimum above its maximum)
   * are refused with a warning, and the old state stays. ClearBounds() goes back to each
   * prop's own point. Default: none.
   */
  void SetBounds(const double bounds[6]);
  void SetBounds(double xmin, double xmax, double ymin, double ymax, double zmin, double zmax);
  void ClearBounds();
  bool HasBounds() const { return this->UseBounds; }
  /// The bounds set from outside; uninitialized bounds when there are none.
  void GetBounds(double bounds[6]) const;
  ///@}

  ///@{
  /**
   * The length of one SceneSizeUnits unit, in world units. Default 0: derived (see the class
   * description). A negative or non-finite value is refused with a warning.
   */
  void SetSceneSize(double size);
  vtkGetMacro(SceneSize, double);
  ///@}

  /**
   * The world length of one distance unit for this prop (placed by its own matrix or the
   * given one): 1 for WorldUnits, the scene size for SceneSizeUnits. Always positive.
   */
  double GetUnitLength(vtkProp3D* prop) const;
  double GetUnitLength(vtkProp3D* prop, vtkMatrix4x4* matrix) const;

  ///@{
  /**
   * The reference point of the prop in world coordinates. Returns false (and the origin)
   * without a prop. Each method with a matrix places the prop with that matrix instead of
   * its own GetMatrix(), as a part of an assembly is placed by the assembly's matrix times
   * its own.
   */
  bool GetWorldPoint(vtkProp3D* prop, double point[3]) const;
  bool GetWorldPoint(vtkProp3D* prop, vtkMatrix4x4* matrix, double point[3]) const;
  ///@}

  ///@{
  /**
   * The reference point of the prop in its model coordinates, through the prop's current
   * matrix (during a draw, the one the draw uses: for a part of an assembly, the matrix the
   * assembly gives it) or the given one. Returns false (and the origin) without a prop.
   */
  bool GetModelPoint(vtkProp3D* prop, double point[3]) const;
  bool GetModelPoint(vtkProp3D* prop, vtkMatrix4x4* matrix, double point[3]) const;
  ///@}

  ///@{
  /**
   * Distance from the camera's position to the prop's reference point, in this unit. NaN
   * without a prop, a matrix or a camera.
   */
  double ComputeDistance(vtkProp3D* prop, vtkCamera* camera) const;
  double ComputeDistance(vtkProp3D* prop, vtkMatrix4x4* matrix, vtkCamera* camera) const;
  ///@}

  /**
   * Copies every setting from another reference.
   */
  void DeepCopy(vtkToonDistanceReference* other);

protected:
  vtkToonDistanceReference() = default;
  ~vtkToonDistanceReference() override = default;

  int ReferencePoint = BoundsCenter;
  int Unit = WorldUnits;
  double SceneSize = 0.0;
  bool UseBounds = false;
  double Bounds[6] = { 1.0, -1.0, 1.0, -1.0, 1.0, -1.0 };

private:
  vtkToonDistanceReference(const vtkToonDistanceReference&) = delete;
  void operator=(const vtkToonDistanceReference&) = delete;
};

#endif
