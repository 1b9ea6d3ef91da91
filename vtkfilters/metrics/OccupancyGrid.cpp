#include "metrics/OccupancyGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace splat::metrics {

OccupancyGrid OccupancyGrid::covering(const FrameDroplets& set, const std::vector<std::size_t>& members,
                                      const SubstrateFrame& frame, double cell, std::size_t padding) {
  double umin = std::numeric_limits<double>::max(), vmin = umin, umax = -umin, vmax = -umin;
  for (std::size_t i : members) {
    const double u = frame.u(set.point(i)), v = frame.v(set.point(i));
    umin = std::min(umin, u);
    umax = std::max(umax, u);
    vmin = std::min(vmin, v);
    vmax = std::max(vmax, v);
  }
  OccupancyGrid g;
  g.cell_ = cell;
  const double pad = static_cast<double>(padding);
  g.u0_ = umin - (0.5 + pad) * cell;
  g.v0_ = vmin - (0.5 + pad) * cell;
  g.nx_ = static_cast<std::size_t>(std::floor((umax - g.u0_) / cell)) + 1 + padding;
  g.ny_ = static_cast<std::size_t>(std::floor((vmax - g.v0_) / cell)) + 1 + padding;
  g.filled_.assign(g.nx_ * g.ny_, 0);
  g.count_.assign(g.nx_ * g.ny_, 0);
  g.top_.assign(g.nx_ * g.ny_, 0.0);
  return g;
}

void OccupancyGrid::deposit(double u, double v, double top) {
  const auto i = std::min(nx_ - 1, static_cast<std::size_t>(std::max(0.0, std::floor((u - u0_) / cell_))));
  const auto j = std::min(ny_ - 1, static_cast<std::size_t>(std::max(0.0, std::floor((v - v0_) / cell_))));
  const std::size_t k = j * nx_ + i;
  top_[k] = count_[k] ? std::max(top_[k], top) : top;
  ++count_[k];
  filled_[k] = 1;
}

std::vector<char> OccupancyGrid::dilate(const std::vector<char>& in) const {
  std::vector<char> out(in.size(), 0);
  for (std::size_t j = 0; j < ny_; ++j)
    for (std::size_t i = 0; i < nx_; ++i) {
      if (!in[j * nx_ + i]) continue;
      for (std::size_t jj = (j ? j - 1 : 0); jj <= std::min(ny_ - 1, j + 1); ++jj)
        for (std::size_t ii = (i ? i - 1 : 0); ii <= std::min(nx_ - 1, i + 1); ++ii) out[jj * nx_ + ii] = 1;
    }
  return out;
}

std::vector<char> OccupancyGrid::erode(const std::vector<char>& in) const {
  std::vector<char> out(in.size(), 0);
  for (std::size_t j = 1; j + 1 < ny_; ++j)
    for (std::size_t i = 1; i + 1 < nx_; ++i) {
      bool all = true;
      for (std::size_t jj = j - 1; jj <= j + 1 && all; ++jj)
        for (std::size_t ii = i - 1; ii <= i + 1; ++ii)
          if (!in[jj * nx_ + ii]) {
            all = false;
            break;
          }
      out[j * nx_ + i] = all ? 1 : 0;
    }
  return out;
}

void OccupancyGrid::closeAndFillHoles() {
  std::vector<char> closed = erode(dilate(filled_));
  for (std::size_t k = 0; k < closed.size(); ++k) closed[k] = closed[k] || filled_[k];
  // Flood the empty cells from the border (4-connected); the ones not reached are holes.
  std::vector<char> outside(closed.size(), 0);
  std::vector<std::size_t> stack;
  auto push = [&](std::size_t k) {
    if (!closed[k] && !outside[k]) {
      outside[k] = 1;
      stack.push_back(k);
    }
  };
  for (std::size_t i = 0; i < nx_; ++i) {
    push(i);
    push((ny_ - 1) * nx_ + i);
  }
  for (std::size_t j = 0; j < ny_; ++j) {
    push(j * nx_);
    push(j * nx_ + nx_ - 1);
  }
  while (!stack.empty()) {
    const std::size_t k = stack.back();
    stack.pop_back();
    const std::size_t i = k % nx_, j = k / nx_;
    if (i > 0) push(k - 1);
    if (i + 1 < nx_) push(k + 1);
    if (j > 0) push(k - nx_);
    if (j + 1 < ny_) push(k + nx_);
  }
  for (std::size_t k = 0; k < closed.size(); ++k) filled_[k] = outside[k] ? 0 : 1;
}

}  // namespace splat::metrics
