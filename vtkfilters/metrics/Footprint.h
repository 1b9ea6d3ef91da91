#pragma once
// The splat footprint: the main cluster projected onto the substrate and binned on a grid
// of the particle spacing (docs/metrics.md, "Footprint").
#include <cstddef>
#include <vector>

#include "metrics/FrameDroplets.h"

namespace splat::metrics {

struct FootprintOptions {
  double cellSize = 0.0;  ///< grid cell edge, m (default: the particle spacing)
  bool closeGaps = true;  ///< 3x3 morphological closing + hole filling of the occupancy grid
};

/// Footprint geometry. Lengths in metres; in 2D the "area" is the footprint length (per unit depth).
struct Footprint {
  double area = 0.0;               ///< A (3D, m^2) or footprint length (2D, m)
  double effectiveDiameter = 0.0;  ///< D = sqrt(4A/pi) (3D) or the footprint length (2D)
  double majorAxis = 0.0;          ///< major diameter 2a from the second moments (2D: D)
  double minorAxis = 0.0;          ///< minor diameter 2b (2D: NaN)
  double aspectRatio = 0.0;        ///< a/b (2D: NaN)
  double majorAxisAngleDeg = 0.0;  ///< angle of the major axis from t1 towards t2, in (-90, 90]
  double maxThickness = 0.0;       ///< highest column top above the substrate
  double meanThickness = 0.0;      ///< mean column top over the columns that hold particles
  std::size_t cells = 0;           ///< cells in the footprint (after closing)
};

/// Footprint of the particles `members` of `set` (indices into set). Empty members -> zeros/NaN.
Footprint computeFootprint(const FrameDroplets& set, const std::vector<std::size_t>& members,
                           const FootprintOptions& options);

}  // namespace splat::metrics
