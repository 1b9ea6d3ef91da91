#include "metrics/Footprint.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "metrics/Constants.h"
#include "metrics/OccupancyGrid.h"
#include "metrics/SubstrateFrame.h"

namespace splat::metrics {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Footprint footprint2D(const FrameDroplets& set, const std::vector<std::size_t>& members,
                      const SubstrateFrame& frame, double cell) {
  // 1D grid along t1; the footprint is the run of cells from the first to the last occupied
  // one (the main cluster is connected, so interior gaps are projection holes).
  double umin = std::numeric_limits<double>::max(), umax = -umin;
  for (std::size_t i : members) {
    const double u = frame.u(set.point(i));
    umin = std::min(umin, u);
    umax = std::max(umax, u);
  }
  const double u0 = umin - 0.5 * cell;
  const auto n = static_cast<std::size_t>(std::floor((umax - u0) / cell)) + 1;
  std::vector<double> top(n, -std::numeric_limits<double>::max());
  std::vector<char> hit(n, 0);
  for (std::size_t i : members) {
    const auto k = std::min(n - 1, static_cast<std::size_t>(std::floor((frame.u(set.point(i)) - u0) / cell)));
    hit[k] = 1;
    top[k] = std::max(top[k], frame.height(set.point(i)) + 0.5 * set.info.spacing);
  }
  Footprint f;
  f.cells = n;
  f.area = static_cast<double>(n) * cell;
  f.effectiveDiameter = f.area;
  f.majorAxis = f.area;
  f.minorAxis = kNaN;
  f.aspectRatio = kNaN;
  f.majorAxisAngleDeg = 0.0;
  double sum = 0.0;
  std::size_t columns = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (!hit[k]) continue;
    f.maxThickness = std::max(f.maxThickness, top[k]);
    sum += top[k];
    ++columns;
  }
  f.meanThickness = columns ? sum / static_cast<double>(columns) : 0.0;
  return f;
}

Footprint footprint3D(const FrameDroplets& set, const std::vector<std::size_t>& members,
                      const SubstrateFrame& frame, double cell, bool closeGaps) {
  OccupancyGrid grid = OccupancyGrid::covering(set, members, frame, cell, /*padding=*/2);
  for (std::size_t i : members)
    grid.deposit(frame.u(set.point(i)), frame.v(set.point(i)),
                 frame.height(set.point(i)) + 0.5 * set.info.spacing);
  if (closeGaps) grid.closeAndFillHoles();

  // Second moments of the filled cells; each cell adds its own c^2/12 (a uniform square).
  double s0 = 0.0, su = 0.0, sv = 0.0, suu = 0.0, svv = 0.0, suv = 0.0;
  double topSum = 0.0, topMax = 0.0;
  std::size_t columns = 0;
  for (std::size_t j = 0; j < grid.ny(); ++j)
    for (std::size_t i = 0; i < grid.nx(); ++i) {
      if (!grid.filled(i, j)) continue;
      const double u = grid.centreU(i), v = grid.centreV(j);
      s0 += 1.0;
      su += u;
      sv += v;
      suu += u * u;
      svv += v * v;
      suv += u * v;
      if (grid.hasParticles(i, j)) {
        topSum += grid.top(i, j);
        topMax = std::max(topMax, grid.top(i, j));
        ++columns;
      }
    }
  Footprint f;
  f.cells = static_cast<std::size_t>(s0);
  f.area = s0 * cell * cell;
  f.effectiveDiameter = std::sqrt(4.0 * f.area / kPi);
  const double mu = su / s0, mv = sv / s0;
  const double cuu = suu / s0 - mu * mu + cell * cell / 12.0;
  const double cvv = svv / s0 - mv * mv + cell * cell / 12.0;
  const double cuv = suv / s0 - mu * mv;
  // Eigenvalues of the 2x2 covariance; a filled ellipse has lambda = a^2/4, b^2/4.
  const double mean = 0.5 * (cuu + cvv);
  const double diff = std::sqrt(0.25 * (cuu - cvv) * (cuu - cvv) + cuv * cuv);
  const double l1 = mean + diff, l2 = std::max(0.0, mean - diff);
  const double a = 2.0 * std::sqrt(l1), b = 2.0 * std::sqrt(l2);
  f.majorAxis = 2.0 * a;
  f.minorAxis = 2.0 * b;
  f.aspectRatio = b > 0.0 ? a / b : std::numeric_limits<double>::infinity();
  double angle = 0.5 * std::atan2(2.0 * cuv, cuu - cvv) * 180.0 / kPi;  // in (-90, 90]
  if (angle <= -90.0 + 1e-9) angle += 180.0;
  f.majorAxisAngleDeg = angle;
  f.maxThickness = topMax;
  f.meanThickness = columns ? topSum / static_cast<double>(columns) : 0.0;
  return f;
}

}  // namespace

Footprint computeFootprint(const FrameDroplets& set, const std::vector<std::size_t>& members,
                           const FootprintOptions& options) {
  const double cell = options.cellSize > 0.0 ? options.cellSize : set.info.spacing;
  if (!(cell > 0.0))
    throw std::invalid_argument("footprint: the cell size must be positive (set ParticleSpacing)");
  if (members.empty()) {
    Footprint f;
    f.minorAxis = f.aspectRatio = kNaN;
    return f;
  }
  const SubstrateFrame frame(set.info);
  return set.info.dimension == 2 ? footprint2D(set, members, frame, cell)
                                 : footprint3D(set, members, frame, cell, options.closeGaps);
}

}  // namespace splat::metrics
