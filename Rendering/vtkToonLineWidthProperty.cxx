// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonLineWidthProperty.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkToonLineWidthProperty);

namespace
{
// Which shader a width needs: plain lines, hardware wide lines, VTK's geometry shader.
int WidthClass(float width, float maximumHardwareWidth)
{
  return width <= 1.0f ? 0 : (width <= maximumHardwareWidth ? 1 : 2);
}
}

//------------------------------------------------------------------------------
void vtkToonLineWidthProperty::SetDrawLineWidth(float width, float maximumHardwareWidth)
{
  if (width == this->LineWidth)
  {
    return;
  }
  if (WidthClass(width, maximumHardwareWidth) != WidthClass(this->LineWidth, maximumHardwareWidth))
  {
    this->SetLineWidth(width);
    return;
  }
  this->LineWidth = width;
}

//------------------------------------------------------------------------------
void vtkToonLineWidthProperty::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
