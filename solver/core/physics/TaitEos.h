#pragma once
// Tait equation of state (Monaghan 1994; Batchelor): p = B [(rho/rho0)^gamma - 1] + p_b, B = c0^2 rho0/gamma.
#include <cmath>

namespace splat {

class TaitEos {
 public:
  TaitEos(double rho0, double c0, double gamma, double background)
      : rho0_(rho0),
        c0_(c0),
        gamma_(gamma),
        inv_gamma_(1.0 / gamma),
        b_(c0 * c0 * rho0 / gamma),
        background_(background),
        seven_(gamma == 7.0) {}

  double pressure(double rho) const {
    const double r = rho / rho0_;
    if (seven_) {
      const double r2 = r * r;
      return b_ * (r2 * r2 * r2 * r - 1.0) + background_;
    }
    return b_ * (std::pow(r, gamma_) - 1.0) + background_;
  }
  /// The density at pressure p (inverse EOS; clamped at a 1e-3 rho0 floor for strong tension).
  double density(double p) const {
    const double s = (p - background_) / b_ + 1.0;
    return rho0_ * (s > 1e-21 ? std::pow(s, inv_gamma_) : 1e-3);
  }
  /// Specific elastic energy e(rho) = integral of p/rho^2 from rho0 to rho, so that de/dt = p/rho^2
  /// drho/dt (energy checks): B/rho0 [r^(g-1)/(g-1) + 1/r - 1/(g-1) - 1] + p_b (1/rho0 - 1/rho).
  double elasticEnergy(double rho) const {
    const double r = rho / rho0_;
    const double g = gamma_;
    return b_ / rho0_ * (std::pow(r, g - 1.0) / (g - 1.0) + 1.0 / r - 1.0 / (g - 1.0) - 1.0) +
           background_ * (1.0 / rho0_ - 1.0 / rho);
  }
  double rho0() const { return rho0_; }
  double soundSpeed() const { return c0_; }
  double stiffness() const { return b_; }
  double background() const { return background_; }

 private:
  double rho0_, c0_, gamma_, inv_gamma_, b_, background_;
  bool seven_;
};

}  // namespace splat
