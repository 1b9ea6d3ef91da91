#pragma once
// Indices of the per-particle thermal fields, shared by the heat, phase and surface models.
// Exported names follow the frame contract (docs/output-format.md).
#include "particles/ParticleSet.h"
#include "physics/phase/EnthalpyRule.h"

namespace splat {

struct ThermalFields {
  int u = -1;          ///< InternalEnergy, J/kg (walls: the substrate's own c T when conducting)
  int T = -1;          ///< Temperature, K
  int f = -1;          ///< LiquidFraction, 0-1
  int phase = -1;      ///< Phase (Int32: 0 solid, 1 mushy, 2 liquid)
  int dudt = -1;       ///< du/dt of the last force evaluation (not exported; survives re-sorts)
  int wall_heat = -1;  ///< per fluid particle: heat rate into isothermal walls, W/kg (not exported)

  template <int D>
  static ThermalFields registerIn(ParticleSet<D>& ps, double initial_temperature) {
    ThermalFields t;
    t.T = ps.addField("Temperature", initial_temperature);
    t.u = ps.addField("InternalEnergy", 0.0);
    t.f = ps.addField("LiquidFraction", 1.0);
    t.phase = ps.addField("Phase", 2.0, 1, ArrayType::Int32);
    t.dudt = ps.addField("dudt", 0.0, 1, ArrayType::Float64, false);
    t.wall_heat = ps.addField("WallHeatRate", 0.0, 1, ArrayType::Float64, false);
    return t;
  }
  /// Writes particle i's thermal state (T, f, Phase) from the enthalpy rule's answer.
  template <int D>
  void setState(ParticleSet<D>& ps, std::size_t i, const ThermalState& s) const {
    ps.fields.values(T)[i] = s.temperature;
    ps.fields.values(f)[i] = s.liquid_fraction;
    ps.fields.values(phase)[i] = static_cast<double>(s.phase);
  }

  /// The indices of fields another model registered already (-1 where absent).
  template <int D>
  static ThermalFields find(const ParticleSet<D>& ps) {
    ThermalFields t;
    t.T = ps.fields.find("Temperature");
    t.u = ps.fields.find("InternalEnergy");
    t.f = ps.fields.find("LiquidFraction");
    t.phase = ps.fields.find("Phase");
    t.dudt = ps.fields.find("dudt");
    t.wall_heat = ps.fields.find("WallHeatRate");
    return t;
  }
};

}  // namespace splat
