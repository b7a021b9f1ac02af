// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonGPUSilhouetteStrategy
 * @brief   The silhouette actor's GPU kind: every edge of the topology surface uploaded once,
 *          the lines chosen in the vertex shader, one mapper per window.
 *
 * vtkToonSilhouetteActor's strategy for SetSilhouetteExtractorToGPU(). The topology surface goes
 * through one vtkToonEdgeSegmentFilter (the view-independent product, made once per surface)
 * into a vtkToonGPUSilhouetteMapper, which decides at each draw which segments are silhouettes,
 * creases and borders. The kinds drawn and the feature angle are the actor's edge extractor's
 * (vtkToonSilhouetteActor::GetEdgeExtractor(): Silhouettes, Creases, Borders, FeatureAngle; a
 * subclass's other settings do not apply). Prepare() runs no pipeline and touches no edge: the
 * mapper's own update finds the segments current unless the topology surface changed, so a
 * camera move costs the host nothing but uniforms. One mapper with its buffers serves every
 * renderer of a window: the first window's is GetMapper(), each further window (another OpenGL
 * context) gets one and an upload of its own. GetLines() and GetSilhouetteLines() are nullptr:
 * the host never knows which edges were drawn.
 */
#ifndef vtkToonGPUSilhouetteStrategy_h
#define vtkToonGPUSilhouetteStrategy_h

#include "ToonVTKRenderingToonModule.h" // For export macro
#include "vtkToonSilhouetteStrategy.h"

#include <memory> // For std::unique_ptr

class vtkToonGPUSilhouetteMapper;

class TOONVTKRENDERINGTOON_EXPORT vtkToonGPUSilhouetteStrategy : public vtkToonSilhouetteStrategy
{
public:
  static vtkToonGPUSilhouetteStrategy* New();
  vtkTypeMacro(vtkToonGPUSilhouetteStrategy, vtkToonSilhouetteStrategy);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The mapper of the first window drawn in, for its counters (uploads, shader builds).
  vtkToonGPUSilhouetteMapper* GetMapper();

  bool Prepare(vtkToonSilhouetteActor* actor,
    vtkRenderer* renderer,
    vtkCamera* camera,
    vtkAlgorithmOutput* topology,
    double width,
    const int size[2]) override;
  void Render(vtkToonSilhouetteActor* actor, vtkRenderer* renderer) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;
  int GetShaderBuildCount() override;

protected:
  vtkToonGPUSilhouetteStrategy();
  ~vtkToonGPUSilhouetteStrategy() override;

private:
  vtkToonGPUSilhouetteStrategy(const vtkToonGPUSilhouetteStrategy&) = delete;
  void operator=(const vtkToonGPUSilhouetteStrategy&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
