// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonSilhouetteStrategy.h"

#include "vtkMapper.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"

//------------------------------------------------------------------------------
void vtkToonSilhouetteStrategy::AttachTo(vtkToonSilhouetteActor*) {}

//------------------------------------------------------------------------------
void vtkToonSilhouetteStrategy::DetachFrom(vtkToonSilhouetteActor*) {}

//------------------------------------------------------------------------------
int vtkToonSilhouetteStrategy::GetShaderBuildCount()
{
  return 0;
}

//------------------------------------------------------------------------------
vtkPolyData* vtkToonSilhouetteStrategy::GetLines()
{
  return nullptr;
}

//------------------------------------------------------------------------------
vtkPolyData* vtkToonSilhouetteStrategy::GetSilhouetteLines()
{
  return nullptr;
}

//------------------------------------------------------------------------------
void vtkToonSilhouetteStrategy::SetLineDrawing(vtkProperty* property,
  double lineOffset,
  vtkPolyDataMapper* mapper)
{
  // Net offset: none from the slope, lineOffset units towards the camera, whatever the
  // process-wide line offset is. The width reaches the lines' geometry shader as a uniform
  // (vtkToonSilhouettePass, vtkToonGPUSilhouetteMapper), so the mappers add no wide-line code
  // of their own; a width set on the property is put back once, at the cost of one rebuild.
  double globalFactor, globalUnits;
  vtkMapper::GetResolveCoincidentTopologyLineOffsetParameters(globalFactor, globalUnits);
  const double wantFactor = -globalFactor;
  const double wantUnits = -globalUnits - lineOffset;
  if (mapper)
  {
    double factor, units;
    mapper->GetRelativeCoincidentTopologyLineOffsetParameters(factor, units);
    if (factor != wantFactor || units != wantUnits)
    {
      mapper->SetRelativeCoincidentTopologyLineOffsetParameters(wantFactor, wantUnits);
    }
  }
  if (property && property->GetLineWidth() != 1.0f)
  {
    property->SetLineWidth(1.0f);
  }
}

//------------------------------------------------------------------------------
void vtkToonSilhouetteStrategy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ShaderBuildCount: " << this->GetShaderBuildCount() << "\n";
}
