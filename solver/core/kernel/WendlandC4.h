#pragma once
// Wendland C4 kernel (Wendland 1995; Dehnen & Aly 2012), support 2h.
#include "kernel/KernelConstants.h"

namespace splat {

/// W(r) = alpha_D/h^D (1 - q/2)^6 (35/12 q^2 + 3q + 1), q = r/h < 2;
/// alpha_2 = 9/(4 pi), alpha_3 = 495/(256 pi).
template <int D>
class WendlandC4 {
 public:
  static constexpr int dimension = D;
  static constexpr double sigma() { return D == 2 ? 9.0 / (4.0 * kPi) : 495.0 / (256.0 * kPi); }

  explicit WendlandC4(double h)
      : h_(h),
        inv_h_(1.0 / h),
        support_(2.0 * h),
        w0_(sigma() / ipow<D>(h)),
        g0_(-7.0 / 3.0 * sigma() / ipow<D + 2>(h)) {}

  double h() const { return h_; }
  double support() const { return support_; }

  double W(double r) const {
    const double q = r * inv_h_;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    const double t2 = t * t;
    return w0_ * t2 * t2 * t2 * ((35.0 / 12.0) * q * q + 3.0 * q + 1.0);
  }
  /// (dW/dr)/r = -7/3 alpha/h^(D+2) (1 - q/2)^5 (5q + 2).
  double gradFactor(double r) const {
    const double q = r * inv_h_;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    const double t2 = t * t;
    return g0_ * t2 * t2 * t * (5.0 * q + 2.0);
  }

 private:
  double h_, inv_h_, support_;
  double w0_, g0_;
};

}  // namespace splat
