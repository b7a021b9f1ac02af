/**
 * @class   vtkToonPolyDataSilhouetteExtractor
 * @brief   The default edge extractor: silhouettes from vtkPolyDataSilhouette, creases and
 *          borders from an edge table built once per surface.
 *
 * Follows the vtkToonEdgeExtractor contract. The work is split by what it depends on:
 * - The view-independent part (creases, borders, non-manifold edges) comes from an edge
 *   table that is built only when the input or FeatureAngle changes, never when the camera
 *   moves (GetEdgeTableBuildCount() counts the builds).
 * - The silhouettes come from VTK's vtkPolyDataSilhouette, with its own crease and border
 *   options off (its crease test also reports every border edge, and its border test every
 *   edge next to a degenerate polygon). vtkPolyDataSilhouette keeps its edge connectivity
 *   between runs and only redoes the per-view test, but it decides whether the view changed
 *   by comparing modification times with its last output. So that the same extractor can
 *   serve two renderers with different cameras, it holds one vtkPolyDataSilhouette per
 *   camera (GetNumberOfCachedViews()); a camera that is deleted is dropped at the next run.
 *
 * Degenerate polygons have no normal: they are never on a silhouette or a crease, and they
 * count as neighbours, so that their edges are not borders either.
 */
#ifndef vtkToonPolyDataSilhouetteExtractor_h
#define vtkToonPolyDataSilhouetteExtractor_h

#include "ToonVTKRenderingToonModule.h" // For export macro
#include "vtkToonEdgeExtractor.h"

#include <memory> // For std::unique_ptr

class TOONVTKRENDERINGTOON_EXPORT vtkToonPolyDataSilhouetteExtractor : public vtkToonEdgeExtractor
{
public:
  static vtkToonPolyDataSilhouetteExtractor* New();
  vtkTypeMacro(vtkToonPolyDataSilhouetteExtractor, vtkToonEdgeExtractor);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * How many times the view-independent edge table was built: once per new input surface
   * or FeatureAngle, never per camera move.
   */
  vtkGetMacro(EdgeTableBuildCount, int);

  /**
   * How many cameras currently have their own vtkPolyDataSilhouette.
   */
  int GetNumberOfCachedViews() const;

protected:
  vtkToonPolyDataSilhouetteExtractor();
  ~vtkToonPolyDataSilhouetteExtractor() override;

  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkToonPolyDataSilhouetteExtractor(const vtkToonPolyDataSilhouetteExtractor&) = delete;
  void operator=(const vtkToonPolyDataSilhouetteExtractor&) = delete;

  void BuildEdgeTable(vtkPolyData* input);

  int EdgeTableBuildCount = 0;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
