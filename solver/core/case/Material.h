#pragma once
// Material properties (SI). The defaults are the study's YSZ (seed paper, Table 1; sigma, which the
// study does not give, from docs/physics-models.md, "Decisions"); cases/materials/ysz.toml holds the
// same values as a file users copy.
#include <string>

namespace splat {

struct Material {
  std::string name = "YSZ";
  double density = 5890.0;              ///< rho, kg/m^3 (rho_s = rho_l in the study)
  double viscosity = 0.008;             ///< mu, Pa s
  double surface_tension = 0.45;        ///< sigma, N/m (the study gives none; the project's 0.45 for YSZ)
  double conductivity_solid = 2.0;      ///< k_s, W/(m K)
  double conductivity_liquid = 2.32;    ///< k_l, W/(m K)
  double specific_heat_solid = 580.0;   ///< c_s, J/(kg K)
  double specific_heat_liquid = 713.0;  ///< c_l, J/(kg K)
  double melting_temperature = 2950.0;  ///< T_m, K
  double latent_heat = 7.07e5;          ///< L, J/kg

  double kinematicViscosity() const { return viscosity / density; }
  /// Solid thermal diffusivity alpha_s = k_s/(rho c_s).
  double diffusivitySolid() const { return conductivity_solid / (density * specific_heat_solid); }
  double diffusivityLiquid() const { return conductivity_liquid / (density * specific_heat_liquid); }
};

}  // namespace splat
