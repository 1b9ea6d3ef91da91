#pragma once
// The enthalpy phase rule (seed paper Eq. 13 with two specific heats, docs/physics-models.md, "Decisions"):
//   u = c_s T                          T < T_m          solid   (f = 0)
//   u = c_s T_m + f L                  T = T_m          mushy   (0 <= f <= 1)
//   u = c_s T_m + L + c_l (T - T_m)    T > T_m          liquid  (f = 1)
// u is the specific internal energy (J/kg) relative to a solid at 0 K. Cooling a particle through
// T_m releases exactly L; (T, f) -> u -> (T, f) round-trips to round-off.
#include <algorithm>
#include <cstdint>

#include "case/Material.h"

namespace splat {

/// Frame contract values of the Phase array.
enum class Phase : std::int32_t { Solid = 0, Mushy = 1, Liquid = 2 };

/// Temperature, liquid fraction and phase of one particle.
struct ThermalState {
  double temperature = 0.0;      ///< K
  double liquid_fraction = 0.0;  ///< f, 0-1
  Phase phase = Phase::Solid;
};

class EnthalpyRule {
 public:
  /// latent = false: no phase change (u = c_l T for every T; always liquid), for physics.phase = none.
  EnthalpyRule(double c_solid, double c_liquid, double melting_temperature, double latent_heat,
               bool latent = true)
      : cs_(c_solid),
        cl_(c_liquid),
        tm_(melting_temperature),
        L_(latent_heat),
        latent_(latent),
        u_solidus_(c_solid * melting_temperature),
        u_liquidus_(c_solid * melting_temperature + latent_heat) {}

  static EnthalpyRule of(const Material& m, bool latent = true) {
    return {m.specific_heat_solid, m.specific_heat_liquid, m.melting_temperature, m.latent_heat, latent};
  }

  /// u(T, f): f matters only at T = T_m (the mushy plateau).
  double energy(double T, double f) const {
    if (!latent_) return cl_ * T;
    if (T < tm_) return cs_ * T;
    if (T > tm_) return u_liquidus_ + cl_ * (T - tm_);
    return u_solidus_ + std::clamp(f, 0.0, 1.0) * L_;
  }
  /// The energy of a particle at temperature T in its equilibrium phase (liquid at T_m exactly).
  double energyAt(double T) const { return energy(T, 1.0); }

  ThermalState state(double u) const {
    if (!latent_) return {u / cl_, 1.0, Phase::Liquid};
    if (u < u_solidus_) return {u / cs_, 0.0, Phase::Solid};
    if (u > u_liquidus_) return {tm_ + (u - u_liquidus_) / cl_, 1.0, Phase::Liquid};
    return {tm_, (u - u_solidus_) / L_, Phase::Mushy};
  }
  double temperature(double u) const { return state(u).temperature; }

  /// dT/du inverse where defined: c_s (solid), c_l (liquid); in the mushy zone the apparent heat
  /// capacity is infinite and c_s is returned (the conservative value for the thermal dt limit).
  double specificHeat(double u) const {
    if (!latent_) return cl_;
    return u > u_liquidus_ ? cl_ : cs_;
  }

  double solidusEnergy() const { return u_solidus_; }
  double liquidusEnergy() const { return u_liquidus_; }

 private:
  double cs_, cl_, tm_, L_;
  bool latent_;
  double u_solidus_, u_liquidus_;
};

/// Conductivity of a particle of liquid fraction f: k_s + f (k_l - k_s) (linear in the mushy zone).
inline double conductivityAt(const Material& m, double f) {
  return m.conductivity_solid + f * (m.conductivity_liquid - m.conductivity_solid);
}

}  // namespace splat
