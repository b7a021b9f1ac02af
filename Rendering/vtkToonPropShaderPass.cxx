// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonPropShaderPass.h"

#include "vtkInformation.h"
#include "vtkInformationObjectBaseVectorKey.h"
#include "vtkNew.h"
#include "vtkProp.h"

//------------------------------------------------------------------------------
void vtkToonPropShaderPass::Render(const vtkRenderState*) {}

//------------------------------------------------------------------------------
void vtkToonPropShaderPass::InstallOn(vtkProp* prop)
{
  if (!prop)
  {
    return;
  }
  vtkInformation* keys = prop->GetPropertyKeys();
  if (!keys)
  {
    vtkNew<vtkInformation> newKeys;
    prop->SetPropertyKeys(newKeys);
    keys = newKeys;
  }
  // Props can share one key object (vtkAssembly hands its own to its parts): once is enough.
  vtkInformationObjectBaseVectorKey* passes = vtkOpenGLRenderPass::RenderPasses();
  for (int i = 0; i < keys->Length(passes); ++i)
  {
    if (keys->Get(passes, i) == this)
    {
      return;
    }
  }
  keys->Append(passes, this);
}

//------------------------------------------------------------------------------
void vtkToonPropShaderPass::RemoveFrom(vtkProp* prop)
{
  vtkInformation* keys = prop ? prop->GetPropertyKeys() : nullptr;
  if (!keys)
  {
    return;
  }
  keys->Remove(vtkOpenGLRenderPass::RenderPasses(), this);
  if (keys->Length(vtkOpenGLRenderPass::RenderPasses()) == 0)
  {
    keys->Remove(vtkOpenGLRenderPass::RenderPasses());
  }
}

//------------------------------------------------------------------------------
void vtkToonPropShaderPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ShaderBuildCount: " << this->ShaderBuildCount << "\n";
}
