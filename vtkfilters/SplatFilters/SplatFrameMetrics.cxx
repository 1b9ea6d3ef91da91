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
  std::size_t offset = 0;
  const metrics::FrameDroplets all = gatherParticles(local, controller, &offset);
  const std::vector<int> labels = clusterLabels(all, linkLengthFor(info, options.linkLength));
  metrics::HeightStats front = metrics::heightStats({});
  if (options.computeFront)
  {
    // The front of the deposit only: frozen ejecta parked at the edge of the ejecta box, or a drop
    // in flight, have a liquid/solid boundary too, tens of micrometres above the splat.
    const metrics::FragmentResult fragments =
      metrics::analyzeFragments(all, labels, options.metrics.fragments);
    const std::vector<char> deposit = metrics::depositMask(all, labels, fragments);
    front = computePhaseFront(local.subset(deposit, offset), controller, options.front).heights;
  }
  return metrics::computeMetrics(all, labels, front, options.metrics);
}

} // namespace splat::vtkadapt
