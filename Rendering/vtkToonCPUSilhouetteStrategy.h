// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkToonCPUSilhouetteStrategy
 * @brief   The silhouette actor's CPU kind: an edge extractor per camera on the host, its lines
 *          split by kind and drawn by two line mappers per renderer.
 *
 * vtkToonSilhouetteActor's default strategy (SetSilhouetteExtractorToCPU()); its class notes
 * describe what it draws. Before each draw it hands its edge extractor (GetEdgeExtractor(), by
 * default a vtkToonCPUSilhouetteExtractor) the topology surface, the renderer's active camera
 * and the shaded actor, drops strokes shorter than the actor's MinimumStrokeLength
 * (vtkToonStrokeFilter), and draws the lines through a per-renderer split
 * (vtkToonSilhouetteLineSplitter): silhouettes moved off the object by the actor's shader hook,
 * the other lines where they are. Each renderer has its own chain (the extraction's lines,
 * their split, the two mappers with their buffers), kept while that renderer lives, and runs
 * the extraction again only when its camera, the shaded actor's matrix (by value), the
 * topology surface, the extractor or its settings, the stroke length or (with strokes) the
 * viewport's size changed since its own last extraction.
 *
 * The first renderer's silhouette mapper is GetSilhouetteMapper(), which the actor takes as its
 * own mapper (vtkActor::GetMapper()). AttachTo() puts the lines' shader hook
 * (vtkToonSilhouettePass, which edits this strategy's own mappers only) on the actor,
 * DetachFrom() takes it off; its shader builds are GetShaderBuildCount().
 */
#ifndef vtkToonCPUSilhouetteStrategy_h
#define vtkToonCPUSilhouetteStrategy_h

#include "ToonVTKRenderingToonModule.h" // For export macro
#include "vtkToonSilhouetteStrategy.h"

#include <memory> // For std::unique_ptr

class vtkToonEdgeExtractor;

class TOONVTKRENDERINGTOON_EXPORT vtkToonCPUSilhouetteStrategy : public vtkToonSilhouetteStrategy
{
public:
  static vtkToonCPUSilhouetteStrategy* New();
  vtkTypeMacro(vtkToonCPUSilhouetteStrategy, vtkToonSilhouetteStrategy);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The stage that extracts the edges. Default: a vtkToonCPUSilhouetteExtractor. nullptr is
   * refused with an error.
   */
  vtkToonEdgeExtractor* GetEdgeExtractor();
  void SetEdgeExtractor(vtkToonEdgeExtractor* extractor);
  ///@}

  /// The first renderer's silhouette line mapper, the actor's own mapper.
  vtkPolyDataMapper* GetSilhouetteMapper();

  void AttachTo(vtkToonSilhouetteActor* actor) override;
  void DetachFrom(vtkToonSilhouetteActor* actor) override;
  bool Prepare(vtkToonSilhouetteActor* actor,
    vtkRenderer* renderer,
    vtkCamera* camera,
    vtkAlgorithmOutput* topology,
    double width,
    const int size[2]) override;
  void Render(vtkToonSilhouetteActor* actor, vtkRenderer* renderer) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;
  int GetShaderBuildCount() override;
  vtkPolyData* GetLines() override;
  vtkPolyData* GetSilhouetteLines() override;

protected:
  vtkToonCPUSilhouetteStrategy();
  ~vtkToonCPUSilhouetteStrategy() override;

private:
  vtkToonCPUSilhouetteStrategy(const vtkToonCPUSilhouetteStrategy&) = delete;
  void operator=(const vtkToonCPUSilhouetteStrategy&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
