#pragma once
// Cubic B-spline kernel (Monaghan & Lattanzio 1985), support 2h: the study's kernel.
#include <cmath>

#include "kernel/KernelConstants.h"

namespace splat {

/// W(r) = sigma_D/h^D [1 - 3/2 q^2 + 3/4 q^3] (q < 1), sigma_D/h^D (2 - q)^3/4 (1 <= q < 2).
/// sigma_2 = 10/(7 pi), sigma_3 = 1/pi. All evaluation is inline on precomputed constants.
template <int D>
class CubicSpline {
 public:
  static constexpr int dimension = D;
  /// Norm sigma_D: W integrates to 1 over R^D.
  static constexpr double sigma() { return D == 2 ? 10.0 / (7.0 * kPi) : 1.0 / kPi; }

  explicit CubicSpline(double h)
      : h_(h), inv_h_(1.0 / h), support_(2.0 * h), w0_(sigma() / ipow<D>(h)), g0_(sigma() / ipow<D + 2>(h)) {}

  double h() const { return h_; }
  double support() const { return support_; }

  /// Kernel value at distance r.
  double W(double r) const {
    const double q = r * inv_h_;
    if (q < 1.0) return w0_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return w0_ * 0.25 * t * t * t;
    }
    return 0.0;
  }
  /// (dW/dr)/r, so that grad_i W_ij = gradFactor(r_ij) x_ij with x_ij = x_i - x_j.
  double gradFactor(double r) const {
    const double q = r * inv_h_;
    if (q < 1.0) return g0_ * (-3.0 + 2.25 * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -0.75 * g0_ * t * t / q;
    }
    return 0.0;
  }

 private:
  double h_, inv_h_, support_;
  double w0_;  ///< sigma/h^D
  double g0_;  ///< sigma/h^(D+2)
};

}  // namespace splat
