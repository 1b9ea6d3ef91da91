#pragma once
// The metrics of one frame from a VTK data object, shared by vtkSplatMetrics (single and over
// time). Private to SplatFilters.
#include "SplatFrameAdaptor.h"
#include "metrics/SplatMetrics.h"

namespace splat::vtkadapt
{

struct FrameMetricsOptions
{
  double linkLength = 0.0; ///< 0: 1.5 dx
  metrics::MetricsOptions metrics;
  bool computeFront = true;
  PhaseFrontOptions front;
};

/// Throws FrameError for a frame that breaks the contract.
metrics::MetricsRow computeFrameMetrics(
  vtkDataObject* data, vtkMultiProcessController* controller, const FrameMetricsOptions& options);

/// Default link length: 1.5 dx (docs/metrics.md, "Parameters and their defaults").
inline double linkLengthFor(const metrics::FrameInfo& info, double requested)
{
  return requested > 0.0 ? requested : 1.5 * info.spacing;
}

} // namespace splat::vtkadapt
