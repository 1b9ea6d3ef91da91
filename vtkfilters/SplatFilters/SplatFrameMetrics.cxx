#include "SplatFrameMetrics.h"

#include "vtkPointSet.h"

namespace splat::vtkadapt
{

metrics::MetricsRow computeFrameMetrics(
  vtkDataObject* data, vtkMultiProcessController* controller, const FrameMetricsOptions& options)
{
  vtkPointSet* points = vtkPointSet::SafeDownCast(data);
  if (!points)
    throw FrameError("input is not a point set (expected a SplatSPH .vtp frame)");
  const metrics::FrameInfo info = readFrameInfo(points, controller);
  const metrics::FrameDroplets local = extractDroplets(points, info);
  const metrics::FrameDroplets all = gatherParticles(local, controller, nullptr);
  const std::vector<int> labels = clusterLabels(all, linkLengthFor(info, options.linkLength));
  metrics::HeightStats front = metrics::heightStats({});
  if (options.computeFront)
    front = computePhaseFront(local, controller, options.front).heights;
  return metrics::computeMetrics(all, labels, front, options.metrics);
}

} // namespace splat::vtkadapt
