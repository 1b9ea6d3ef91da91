#pragma once
// Uniform grid of cells over the particles' bounding box, with optional periodic axes. A cell is
// 1/cellsPerSupport() of a kernel support wide, so a particle's neighbours lie within
// cellsPerSupport() cells along each axis. Cells are numbered row-major with axis 0 fastest.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "common/Error.h"
#include "particles/ParticleSet.h"

namespace splat {

template <int D>
class CellGrid {
 public:
  using Vec = VecD<D>;

  explicit CellGrid(double support) : support_(support) {
    periodic_.fill(false);
    period_lo_.setZero();
    period_len_.setZero();
  }

  /// Makes axis periodic over [lo, hi); needs hi - lo >= 3 supports.
  void setPeriodic(int axis, double lo, double hi) {
    if (hi - lo < 3.0 * support_)
      throw std::invalid_argument("periodic length must be at least 3 kernel supports");
    periodic_[axis] = true;
    period_lo_[axis] = lo;
    period_len_[axis] = hi - lo;
    any_periodic_ = true;
  }
  bool periodic(int axis) const { return periodic_[axis]; }
  bool anyPeriodic() const { return any_periodic_; }
  double periodLength(int axis) const { return period_len_[axis]; }
  double periodLow(int axis) const { return period_lo_[axis]; }
  double support() const { return support_; }
  /// Cells per kernel support along each axis (1: cells one support wide; 2: half as wide).
  int cellsPerSupport() const { return per_support_; }
  void setCellsPerSupport(int k) {
    if (k < 1 || k > 4) throw std::invalid_argument("cells per support must be 1 to 4");
    per_support_ = k;
  }

  /// Wraps a position into the periodic box.
  void wrap(Vec& x) const {
    for (int a = 0; a < D; ++a)
      if (periodic_[a]) {
        x[a] = period_lo_[a] + std::fmod(x[a] - period_lo_[a], period_len_[a]);
        if (x[a] < period_lo_[a]) x[a] += period_len_[a];
      }
  }
  /// x_i - x_j with the minimum image on periodic axes.
  Vec separation(const Vec& xi, const Vec& xj) const {
    Vec d = xi - xj;
    if (any_periodic_)
      for (int a = 0; a < D; ++a)
        if (periodic_[a]) {
          const double L = period_len_[a];
          if (d[a] > 0.5 * L)
            d[a] -= L;
          else if (d[a] < -0.5 * L)
            d[a] += L;
        }
    return d;
  }

  /// Sets the grid over [lo, hi] (periodic axes use their period). Throws if it would be absurdly large.
  void fit(Vec lo, Vec hi) {
    long total = 1;
    for (int a = 0; a < D; ++a) {
      const double cell = support_ / per_support_;
      if (periodic_[a]) {
        lo[a] = period_lo_[a];
        n_[a] = static_cast<int>(std::floor(period_len_[a] / cell));
        size_[a] = period_len_[a] / n_[a];
      } else {
        n_[a] = std::max(1, static_cast<int>(std::floor((hi[a] - lo[a]) / cell)) + 1);
        size_[a] = cell;
      }
      inv_size_[a] = 1.0 / size_[a];
      lo_[a] = lo[a];
      total *= n_[a];
      if (!std::isfinite(hi[a] - lo[a]) || total > (1L << 27))
        throw InstabilityError(-1, -1, "position",
                               "particles spread over too many cells (a particle escaped to " +
                                   std::to_string(hi[a]) + " m on axis " + std::to_string(a) + ")");
    }
    cells_ = total;
  }

  long cellCount() const { return cells_; }
  int cells(int axis) const { return n_[axis]; }

  std::array<int, D> coords(const Vec& x) const {
    std::array<int, D> c;
    for (int a = 0; a < D; ++a) {
      int k = static_cast<int>((x[a] - lo_[a]) * inv_size_[a]);
      c[a] = k < 0 ? 0 : (k >= n_[a] ? n_[a] - 1 : k);
    }
    return c;
  }
  long index(const std::array<int, D>& c) const {
    long k = c[D - 1];
    for (int a = D - 2; a >= 0; --a) k = k * n_[a] + c[a];
    return k;
  }
  long cellOf(const Vec& x) const { return index(coords(x)); }

  /// The cell at c + offset (periodic wrap), or -1 outside a non-periodic grid.
  long neighbourCell(const std::array<int, D>& c, const std::array<int, D>& off) const {
    std::array<int, D> q;
    for (int a = 0; a < D; ++a) {
      q[a] = c[a] + off[a];
      if (q[a] < 0 || q[a] >= n_[a]) {
        if (!periodic_[a]) return -1;
        q[a] = (q[a] + n_[a]) % n_[a];
      }
    }
    return index(q);
  }

 private:
  double support_;
  int per_support_ = 1;
  std::array<bool, D> periodic_;
  bool any_periodic_ = false;
  Vec period_lo_, period_len_;
  std::array<int, D> n_{};
  Vec lo_, size_, inv_size_;
  long cells_ = 0;
};

}  // namespace splat
