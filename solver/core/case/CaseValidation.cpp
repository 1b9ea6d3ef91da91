#include "case/CaseValidation.h"

#include <cctype>
#include <cmath>
#include <sstream>

#include "common/Error.h"
#include "common/NumberText.h"
#include "kernel/KernelConstants.h"

namespace splat {

namespace {

std::string wholeNumber(double v) {
  std::ostringstream o;
  o << std::fixed;
  o.precision(0);
  o << v;
  return o.str();
}

/// The name becomes a file name (<name>.pvd) and the default folder out/<name>: it must stay one plain,
/// visible path component.
template <class Fail>
void checkName(const std::string& name, const Fail& fail) {
  constexpr std::size_t kMaxLength = 100;
  if (name.empty()) fail("name", "is empty; it names the .pvd file and the default folder out/<name>");
  if (name.size() > kMaxLength)
    fail("name", "is " + std::to_string(name.size()) + " characters long; at most " +
                     std::to_string(kMaxLength) + " are allowed");
  for (const char ch : name)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '_' || ch == '-' || ch == '+'))
      fail("name",
           "\"" + name + "\" contains '" + std::string(1, ch) +
               "'; allowed are letters, digits, '.', '_', '-' and '+' (it is a file name, not a path)");
  if (name.front() == '.')
    fail("name", "\"" + name + "\" starts with '.': it would write a hidden file and folder");
}

}  // namespace

void validateCase(const Case& c, const KeyLocator& where) {
  auto fail = [&](const std::string& key, const std::string& what) {
    const auto [file, line] = where(key);
    throw CaseError(file, line, key, what);
  };
  const double dx = c.numerics.spacing;
  checkName(c.name, fail);
  if (c.droplet.enabled) {
    // The schema allows [0, 90]; at 90 the droplet moves parallel to the substrate and never lands.
    if (c.droplet.impact_angle >= 0.5 * kPi * (1.0 - 1e-12))
      fail("droplet.impact_angle",
           "90 degrees moves the droplet parallel to the substrate: it never touches "
           "it; use an angle below 90");
    if (c.physics.phase == PhaseModelType::Enthalpy && c.droplet.temperature < c.material.melting_temperature)
      fail("droplet.temperature",
           numberText(c.droplet.temperature) +
               " K is below material.melting_temperature = " + numberText(c.material.melting_temperature) +
               " K: the droplet is solid before it lands (this solver models molten droplets); raise it, "
               "or set physics.phase = \"none\" for a liquid without freezing");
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
  if (const double frames = std::ceil(c.time.end / c.time.output_interval - 1e-9) + 1;
      frames > static_cast<double>(c.output.max_frames))
    fail("time.output_interval",
         numberText(c.time.output_interval) + " s gives " + wholeNumber(frames) +
             " frames to time.end = " + numberText(c.time.end) +
             " s, more than output.max_frames = " + std::to_string(c.output.max_frames) +
             "; raise time.output_interval (or output.max_frames to write them all)");
  if (c.numerics.density_diffusion > 0 && c.numerics.density == DensityModel::Summation)
    fail("numerics.density_diffusion", "delta-SPH diffusion needs numerics.density = \"continuity\"");
  if (c.numerics.pressure_term == PressureTerm::TensileControl && c.numerics.shifting == ShiftingModel::None)
    fail("numerics.pressure_term",
         "\"tensile_control\" needs numerics.shifting = \"delta_plus\" or \"transport_velocity\" (their "
         "free-surface indicator)");
  if (c.physics.contact_freezing == ContactFreezing::Skin) {
    if (c.physics.phase != PhaseModelType::Enthalpy || c.physics.heat != HeatModel::Conduction)
      fail("physics.contact_freezing",
           "\"skin\" needs physics.phase = \"enthalpy\" and physics.heat = \"conduction\"");
    if (!c.substrate.enabled || c.substrate.thermal != SubstrateThermal::Isothermal || !c.wall_boxes.empty())
      fail("physics.contact_freezing",
           "\"skin\" needs the substrate alone as wall (substrate.enabled, substrate.thermal = "
           "\"isothermal\", no [[wall_box]])");
  }
  // At h = dx the colour gradient of the cubic spline is noise and the run blows up within a few
  // thousand steps; 1.3 is the smallest ratio measured to hold (docs/physics-models.md, "Continuum
  // surface force").
  if (c.physics.surface_tension == SurfaceTensionModel::Csf && c.numerics.smoothing_ratio < 1.3)
    fail("numerics.smoothing_ratio",
         numberText(c.numerics.smoothing_ratio) +
             " is too small for surface_tension = \"csf\": its curvature needs h/dx >= 1.3 (1.5 with "
             "wendland_c2 is the measured setting)");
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
