#include "case/CaseValidation.h"

#include <cmath>

#include "common/Error.h"

namespace splat {

void validateCase(const Case& c, const KeyLocator& where) {
  auto fail = [&](const std::string& key, const std::string& what) {
    const auto [file, line] = where(key);
    throw CaseError(file, line, key, what);
  };
  const double dx = c.numerics.spacing;
  if (c.droplet.enabled) {
    if (c.dimension == 2 && c.droplet.shape == DropletShape::Sphere)
      fail("droplet.shape", "\"sphere\" needs dimension = 3; use \"disk\" or \"auto\" in 2D");
    if (c.dimension == 3 && c.droplet.shape == DropletShape::Disk)
      fail("droplet.shape", "\"disk\" needs dimension = 2; use \"sphere\" or \"auto\" in 3D");
    if (c.droplet.diameter < 4 * dx)
      fail("droplet.diameter", "droplet must span at least 4 particle spacings (numerics.spacing = " +
                                   std::to_string(dx) + " m)");
  }
  if (!c.droplet.enabled && c.fluid_boxes.empty())
    fail("droplet.enabled", "the scene has no fluid: enable the droplet or add a [[fluid_box]]");
  for (const auto& b : c.fluid_boxes)
    for (int a = 0; a < 3; ++a) {
      if (c.dimension == 2 && a == 1) continue;
      if (!(b.max[a] > b.min[a])) fail("fluid_box", "each fluid_box needs max > min on every axis");
    }
  for (const auto& b : c.wall_boxes)
    for (int a = 0; a < 3; ++a) {
      if (c.dimension == 2 && a == 1) continue;
      if (!(b.max[a] > b.min[a])) fail("wall_box", "each wall_box needs max > min on every axis");
    }
  if (c.time.output_interval > c.time.end) fail("time.output_interval", "must not exceed time.end");
  if (c.numerics.density_diffusion > 0 && c.numerics.density == DensityModel::Summation)
    fail("numerics.density_diffusion", "delta-SPH diffusion needs numerics.density = \"continuity\"");
  if (c.numerics.pressure_term == PressureTerm::TensileControl &&
      c.numerics.shifting != ShiftingModel::DeltaPlus)
    fail("numerics.pressure_term",
         "\"tensile_control\" needs numerics.shifting = \"delta_plus\" (its free-surface indicator)");
  if (c.physics.contact_freezing == ContactFreezing::Skin) {
    if (c.physics.phase != PhaseModelType::Enthalpy || c.physics.heat != HeatModel::Conduction)
      fail("physics.contact_freezing",
           "\"skin\" needs physics.phase = \"enthalpy\" and physics.heat = \"conduction\"");
    if (!c.substrate.enabled || c.substrate.thermal != SubstrateThermal::Isothermal || !c.wall_boxes.empty())
      fail("physics.contact_freezing",
           "\"skin\" needs the substrate alone as wall (substrate.enabled, substrate.thermal = "
           "\"isothermal\", no [[wall_box]])");
  }
  if (c.physics.phase == PhaseModelType::Enthalpy && c.material.melting_temperature <= 0)
    fail("material.melting_temperature", "the enthalpy phase model needs a melting temperature > 0");
  if (c.physics.surface_tension != SurfaceTensionModel::None && c.material.surface_tension <= 0 &&
      !(c.physics.surface_tension == SurfaceTensionModel::LennardJones &&
        c.physics.lj_epsilon_source == LjEpsilonSource::Direct))
    fail("material.surface_tension", "surface tension is on but material.surface_tension is 0");
  if (c.physics.lj_epsilon_source == LjEpsilonSource::Direct &&
      c.physics.surface_tension == SurfaceTensionModel::LennardJones && c.physics.lj_epsilon <= 0)
    fail("physics.lj_epsilon", "lj_epsilon_source = \"direct\" needs physics.lj_epsilon > 0");
}

}  // namespace splat
