#include "case/ImpactNumbers.h"

#include <cmath>

namespace splat {

ImpactNumbers impactNumbers(const Case& c) {
  ImpactNumbers n;
  const Material& m = c.material;
  const double d = c.droplet.diameter, V = c.droplet.speed, vn = V * std::cos(c.droplet.impact_angle);
  const double rho = m.density, mu = m.viscosity, sigma = m.surface_tension;
  n.reynolds = mu > 0 ? rho * d * vn / mu : INFINITY;
  n.weber = sigma > 0 ? rho * d * vn * vn / sigma : INFINITY;
  n.ohnesorge = sigma > 0 ? mu / std::sqrt(rho * sigma * d) : INFINITY;
  n.sommerfeld = std::sqrt(n.weber) * std::pow(n.reynolds, 0.25);
  n.splash_predicted = n.sommerfeld > 58.0;
  // Eq. 18: cos(theta_c) = 58^(4/5) sigma^(2/5) mu^(1/5) rho^(-3/5) d^(-3/5) / V.
  const double cos_c = std::pow(58.0, 0.8) * std::pow(sigma, 0.4) * std::pow(mu, 0.2) * std::pow(rho, -0.6) *
                       std::pow(d, -0.6) / V;
  n.critical_angle = cos_c >= 1.0 ? 0.0 : std::acos(cos_c);
  n.stefan = m.latent_heat > 0
                 ? m.specific_heat_solid * (m.melting_temperature - c.substrate.temperature) / m.latent_heat
                 : 0.0;
  n.prandtl = mu * m.specific_heat_liquid / m.conductivity_liquid;
  n.madejski_jones_flattening = 1.2941 * std::pow(n.reynolds, 0.125);
  return n;
}

}  // namespace splat
