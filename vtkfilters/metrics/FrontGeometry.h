#pragma once
// VTK-free parts of the phase front: the interpolation grid over the droplet and the
// statistics of the front's height above the substrate (docs/metrics.md, "Phase front").
#include <array>
#include <vector>

#include "metrics/FrameDroplets.h"

namespace splat::metrics {

/// A regular grid of points; in 2D it is one point thick in y (the x-z plane).
struct FrontGrid {
  std::array<double, 3> origin{0.0, 0.0, 0.0};
  std::array<double, 3> spacing{1.0, 1.0, 1.0};
  std::array<int, 3> dims{1, 1, 1};
};

/// Grid covering `bounds` (xmin,xmax,ymin,ymax,zmin,zmax) plus one cell on each side, cells of
/// `cell`; y collapses to the single plane y = bounds[2] in 2D.
FrontGrid frontGridFor(const std::array<double, 6>& bounds, double cell, int dimension);

/// Normalised interpolation f = sum(V W f) / sum(V W) where the Shepard sum is positive, else 0.
std::vector<double> shepardNormalize(const std::vector<double>& weightedSum,
                                     const std::vector<double>& shepardSum);

struct HeightStats {
  double min = 0.0, mean = 0.0, max = 0.0;  ///< NaN when there are no heights
  std::size_t count = 0;
};

HeightStats heightStats(const std::vector<double>& heights);

}  // namespace splat::metrics
