#include "metrics/PhaseFractions.h"

#include <stdexcept>
#include <string>

namespace splat::metrics {

PhaseFractions computePhaseFractions(const FrameDroplets& set) {
  PhaseFractions f;
  double total = 0.0;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const double m = set.mass[i];
    total += m;
    switch (set.phase[i]) {
      case 0:
        f.solid += m;
        ++f.solidCount;
        break;
      case 1:
        f.mushy += m;
        ++f.mushyCount;
        break;
      case 2:
        f.liquid += m;
        ++f.liquidCount;
        break;
      default:
        throw std::invalid_argument("Phase array: value " + std::to_string(set.phase[i]) + " at particle " +
                                    std::to_string(i) + " (allowed: 0 solid, 1 mushy, 2 liquid)");
    }
  }
  if (total > 0.0) {
    f.solid /= total;
    f.mushy /= total;
    f.liquid /= total;
  }
  return f;
}

}  // namespace splat::metrics
