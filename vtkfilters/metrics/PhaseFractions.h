#pragma once
// Solid / mushy / liquid mass fractions of the droplet (Eq. 13 phases, contract Phase array).
#include <cstddef>

#include "metrics/FrameDroplets.h"

namespace splat::metrics {

struct PhaseFractions {
  double solid = 0.0, mushy = 0.0, liquid = 0.0;                ///< mass fractions, sum to 1 when mass > 0
  std::size_t solidCount = 0, mushyCount = 0, liquidCount = 0;  ///< particle counts
};

/// Throws std::invalid_argument for a phase code other than 0, 1, 2.
PhaseFractions computePhaseFractions(const FrameDroplets& set);

}  // namespace splat::metrics
