#include "metrics/FrontGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace splat::metrics {

FrontGrid frontGridFor(const std::array<double, 6>& bounds, double cell, int dimension) {
  if (!(cell > 0.0)) throw std::invalid_argument("phase front: the grid spacing must be positive");
  FrontGrid g;
  for (int k = 0; k < 3; ++k) {
    g.spacing[k] = cell;
    g.origin[k] = bounds[2 * k] - cell;
    const double extent = bounds[2 * k + 1] - bounds[2 * k] + 2.0 * cell;
    g.dims[k] = static_cast<int>(std::ceil(extent / cell - 1e-9)) + 1;
  }
  if (dimension == 2) {
    g.origin[1] = bounds[2];
    g.dims[1] = 1;
  }
  return g;
}

std::vector<double> shepardNormalize(const std::vector<double>& weightedSum,
                                     const std::vector<double>& shepardSum) {
  if (weightedSum.size() != shepardSum.size())
    throw std::invalid_argument("phase front: interpolated arrays differ in length");
  std::vector<double> out(weightedSum.size(), 0.0);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = shepardSum[i] > 0.0 ? weightedSum[i] / shepardSum[i] : 0.0;
  return out;
}

HeightStats heightStats(const std::vector<double>& heights) {
  HeightStats s;
  if (heights.empty()) {
    s.min = s.mean = s.max = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  s.count = heights.size();
  s.min = *std::min_element(heights.begin(), heights.end());
  s.max = *std::max_element(heights.begin(), heights.end());
  double sum = 0.0;
  for (double h : heights) sum += h;
  s.mean = sum / static_cast<double>(heights.size());
  return s;
}

}  // namespace splat::metrics
