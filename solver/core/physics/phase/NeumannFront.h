#pragma once
// Neumann's two-phase Stefan problem (docs/validation.md): a liquid at T_liquid on an isothermal wall
// at T_wall < T_m freezes from the wall with the front s(t) = 2 lambda sqrt(alpha_s t), lambda the
// root of
//   Ste_s e^(-l^2)/erf(l) - (Ste_l / r) e^(-l^2 r^2)/erfc(l r) = l sqrt(pi),  r = sqrt(alpha_s/alpha_l),
// Ste_s = c_s (T_m - T_wall)/L, Ste_l = c_l (T_liquid - T_m)/L. YSZ at 3000 K on 500 K: lambda = 0.78.
// The yardstick of the frozen layer under a splat (tests/thermal, `splatsph metrics --plot`).
#include <cmath>

#include "case/Material.h"

namespace splat {

struct NeumannFront {
  Material m;
  double T_wall, T_liquid;

  /// lambda by bisection on [1e-6, 5] (the left side falls monotonically through the root).
  double lambda() const {
    const double Ss = m.specific_heat_solid * (m.melting_temperature - T_wall) / m.latent_heat;
    const double Sl = m.specific_heat_liquid * (T_liquid - m.melting_temperature) / m.latent_heat;
    const double r = std::sqrt(m.diffusivitySolid() / m.diffusivityLiquid());
    const double sqrt_pi = std::sqrt(std::acos(-1.0));
    auto g = [&](double l) {
      return Ss * std::exp(-l * l) / std::erf(l) - Sl / r * std::exp(-l * l * r * r) / std::erfc(l * r) -
             l * sqrt_pi;
    };
    double lo = 1e-6, hi = 5.0;
    for (int k = 0; k < 200; ++k) {
      const double mid = 0.5 * (lo + hi);
      (g(mid) > 0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
  /// The front height s(t), m.
  double front(double t) const { return 2 * lambda() * std::sqrt(m.diffusivitySolid() * t); }
};

}  // namespace splat
