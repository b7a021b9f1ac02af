// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonPropShaderPass.h"

#include "vtkInformation.h"
#include "vtkInformationObjectBaseVectorKey.h"
#include "vtkNew.h"
#include "vtkProp.h"
#include "vtkSmartPointer.h"

#include <vector>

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
  // Set(), not Append(): in VTK 9.1 Append() takes two references and a vtkInformation
  // deleted while holding the value gives back one, so keys that are deleted or replaced
  // (vtkAssembly hands its own keys to its parts) would keep the pass alive for ever. Set()
  // takes one, which the keys give back however they go.
  passes->Set(keys, this, keys->Length(passes));
}

//------------------------------------------------------------------------------
void vtkToonPropShaderPass::RemoveFrom(vtkProp* prop)
{
  vtkInformation* keys = prop ? prop->GetPropertyKeys() : nullptr;
  vtkInformationObjectBaseVectorKey* passes = vtkOpenGLRenderPass::RenderPasses();
  if (!keys || !keys->Has(passes))
  {
    return;
  }
  // Not Remove(keys, this), which gives back the two references Append() takes: this pass
  // went on with Set() and holds one. The key is dropped (one reference per entry) and the
  // other passes put back in order.
  std::vector<vtkSmartPointer<vtkObjectBase>> others;
  bool found = false;
  for (int i = 0; i < keys->Length(passes); ++i)
  {
    vtkObjectBase* pass = keys->Get(passes, i);
    if (pass == this)
    {
      found = true;
    }
    else
    {
      others.emplace_back(pass);
    }
  }
  if (!found)
  {
    return;
  }
  keys->Remove(passes);
  for (size_t i = 0; i < others.size(); ++i)
  {
    passes->Set(keys, others[i], static_cast<int>(i));
  }
}

//------------------------------------------------------------------------------
void vtkToonPropShaderPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ShaderBuildCount: " << this->ShaderBuildCount << "\n";
}
