#include "case/ModelPreset.h"

namespace splat {

const std::vector<std::string>& modelPresetNames() {
  static const std::vector<std::string> names{"custom", "as_published"};
  return names;
}

std::vector<KeyOverride> modelPresetKeys(const std::string& name) {
  if (name != "as_published") return {};
  return {
      {"numerics.kernel", "\"cubic_spline\""},
      {"numerics.smoothing_ratio", "1.0"},
      {"numerics.density", "\"summation\""},
      {"numerics.density_diffusion", "0.0"},
      {"numerics.viscosity", "\"newtonian_stress\""},
      {"numerics.pressure_term", "\"symmetric\""},
      {"numerics.shifting", "\"none\""},
      {"numerics.wall_tension", "false"},
      {"numerics.cavitation_pressure", "0.0"},
      {"numerics.artificial_stress", "0.0"},
      {"numerics.sound_speed", "250.0"},
      {"time.mode", "\"adaptive\""},
      {"time.max_dt", "1e-9"},
      {"physics.heat", "\"conduction\""},
      {"physics.phase", "\"enthalpy\""},
      {"physics.contact_freezing", "\"particle\""},
      {"physics.solid_pressure", "\"own\""},
      {"physics.surface_tension", "\"none\""},
  };
}

}  // namespace splat
