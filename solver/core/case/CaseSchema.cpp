// Every key of the case file, in one place. Adding a model option means adding its key here.
#include <stdexcept>

#include "case/ModelPreset.h"
#include "case/QualityPreset.h"
#include "case/Schema.h"

namespace splat {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void addMaterialKeys(Schema<Material>& s) {
  s.string(
      "name", [](Material& m) -> std::string& { return m.name; }, "material name");
  s.number(
      "density", [](Material& m) -> double& { return m.density; }, "kg/m^3", "density rho (solid = liquid)",
      0, kInf, true);
  s.number(
      "viscosity", [](Material& m) -> double& { return m.viscosity; }, "Pa s",
      "dynamic viscosity mu of the liquid", 0, kInf);
  s.number(
      "surface_tension", [](Material& m) -> double& { return m.surface_tension; }, "N/m",
      "surface tension sigma", 0, kInf);
  s.number(
      "conductivity_solid", [](Material& m) -> double& { return m.conductivity_solid; }, "W/(m K)",
      "thermal conductivity k_s", 0, kInf, true);
  s.number(
      "conductivity_liquid", [](Material& m) -> double& { return m.conductivity_liquid; }, "W/(m K)",
      "thermal conductivity k_l", 0, kInf, true);
  s.number(
      "specific_heat_solid", [](Material& m) -> double& { return m.specific_heat_solid; }, "J/(kg K)",
      "specific heat c_s", 0, kInf, true);
  s.number(
      "specific_heat_liquid", [](Material& m) -> double& { return m.specific_heat_liquid; }, "J/(kg K)",
      "specific heat c_l", 0, kInf, true);
  s.number(
      "melting_temperature", [](Material& m) -> double& { return m.melting_temperature; }, "K",
      "melting temperature T_m", 0, kInf);
  s.number(
      "latent_heat", [](Material& m) -> double& { return m.latent_heat; }, "J/kg", "latent heat of fusion L",
      0, kInf);
}

Schema<Case> makeCaseSchema() {
  Schema<Case> s;
  using C = Case;
  s.integer<int>(
      "format_version", [](C& c) -> int& { return c.format_version; },
      "case format version (this build reads 1)", 1, 1);
  s.string(
      "name", [](C& c) -> std::string& { return c.name; },
      "run name: the .pvd's file name and the default output folder out/<name>; letters, digits, '.', "
      "'_', '-', '+', at most 100 characters, not starting with '.'");
  s.enumeration<CaseModel>(
      "model", [](C& c) -> CaseModel& { return c.model; }, modelPresetNames(),
      "a preset of keys the case leaves unset: \"as_published\" is the seed study's numerical model "
      "(summation density, cubic spline at h = dx, the Eq. 3 stress, dt <= 1 ns; "
      "docs/physics-models.md, \"The study's model as published\"); \"custom\": none");
  s.enumeration<CaseQuality>(
      "quality", [](C& c) -> CaseQuality& { return c.quality; }, qualityPresetNames(),
      "a resolution preset for a case that leaves numerics.spacing unset: 2D \"draft\" 3 um, \"standard\" "
      "1.5 um, \"fine\" 0.75 um (3D 3, 2, 1.5 um); measured error and cost in docs/accuracy-speed.md, "
      "quoted by splatsph check; \"custom\": none");
  s.integer<int>(
      "dimension", [](C& c) -> int& { return c.dimension; }, "2 (x-z plane) or 3", 2, 3);

  s.string(
      "material.file", [](C& c) -> std::string& { return c.material_file; },
      "material file, relative to the case file (e.g. materials/ysz.toml); keys below override it");
  Schema<Material> ms;
  addMaterialKeys(ms);
  for (const auto& mk : ms.keys()) {
    KeySpec<Case> k;
    k.path = "material." + mk.path;
    k.type = mk.type;
    k.unit = mk.unit;
    k.doc = mk.doc;
    k.min = mk.min;
    k.max = mk.max;
    k.min_exclusive = mk.min_exclusive;
    auto g = mk.get;
    auto st = mk.set;
    k.get = [g](const Case& c) { return g(c.material); };
    k.set = [st](Case& c, const KeyValue& v) { st(c.material, v); };
    s.add(std::move(k));
  }

  // droplet
  s.boolean(
      "droplet.enabled", [](C& c) -> bool& { return c.droplet.enabled; }, "place the droplet");
  s.enumeration<DropletShape>(
      "droplet.shape", [](C& c) -> DropletShape& { return c.droplet.shape; }, {"auto", "sphere", "disk"},
      "auto: disk in 2D, sphere in 3D");
  s.number(
      "droplet.diameter", [](C& c) -> double& { return c.droplet.diameter; }, "m", "droplet diameter d", 0,
      kInf, true);
  s.number(
      "droplet.speed", [](C& c) -> double& { return c.droplet.speed; }, "m/s", "impact speed V", 0, kInf);
  s.angle(
      "droplet.impact_angle", [](C& c) -> double& { return c.droplet.impact_angle; },
      "impact angle theta from the substrate normal; v = V (sin theta, 0, -cos theta)", 0, 90);
  s.number(
      "droplet.temperature", [](C& c) -> double& { return c.droplet.temperature; }, "K",
      "initial droplet temperature", 0, kInf, true);
  s.number(
      "droplet.gap", [](C& c) -> double& { return c.droplet.gap; }, "m",
      "gap between the droplet's lowest particle and the substrate (0: one kernel support)", 0, kInf);
  s.enumeration<Lattice>(
      "droplet.lattice", [](C& c) -> Lattice& { return c.droplet.lattice; }, {"square", "hexagonal"},
      "particle lattice");

  // substrate
  s.boolean(
      "substrate.enabled", [](C& c) -> bool& { return c.substrate.enabled; },
      "the substrate plane z = 0 as fixed wall particles");
  s.number(
      "substrate.length", [](C& c) -> double& { return c.substrate.length; }, "m", "extent along x (0: 6 d)",
      0, kInf);
  s.number(
      "substrate.width", [](C& c) -> double& { return c.substrate.width; }, "m",
      "extent along y in 3D (0: 6 d)", 0, kInf);
  s.number(
      "substrate.temperature", [](C& c) -> double& { return c.substrate.temperature; }, "K",
      "substrate temperature", 0, kInf, true);
  s.enumeration<WallCondition>(
      "substrate.condition", [](C& c) -> WallCondition& { return c.substrate.condition; },
      {"no_slip", "free_slip"}, "velocity condition at the wall");
  s.enumeration<SubstrateThermal>(
      "substrate.thermal", [](C& c) -> SubstrateThermal& { return c.substrate.thermal; },
      {"isothermal", "conducting"}, "isothermal at T_sub (the study) or conducting wall particles");
  s.number(
      "substrate.density", [](C& c) -> double& { return c.substrate.density; }, "kg/m^3",
      "conducting substrate density", 0, kInf, true);
  s.number(
      "substrate.specific_heat", [](C& c) -> double& { return c.substrate.specific_heat; }, "J/(kg K)",
      "conducting substrate specific heat", 0, kInf, true);
  s.number(
      "substrate.conductivity", [](C& c) -> double& { return c.substrate.conductivity; }, "W/(m K)",
      "conducting substrate conductivity", 0, kInf, true);
  s.number(
      "substrate.thickness", [](C& c) -> double& { return c.substrate.thickness; }, "m",
      "substrate thickness (0: one kernel support)", 0, kInf);
  s.number(
      "substrate.contact_resistance", [](C& c) -> double& { return c.substrate.contact_resistance; },
      "m^2 K/W", "thermal contact resistance R_c at the interface", 0, kInf);
  s.number(
      "substrate.adhesion", [](C& c) -> double& { return c.substrate.adhesion; }, "",
      "fluid-wall surface-tension strength relative to fluid-fluid (sets wetting)", 0, 10);

  // numerics
  s.number(
      "numerics.spacing", [](C& c) -> double& { return c.numerics.spacing; }, "m",
      "initial particle spacing dx", 0, kInf, true);
  s.number(
      "numerics.smoothing_ratio", [](C& c) -> double& { return c.numerics.smoothing_ratio; }, "",
      "h/dx (the study: 1.0)", 0.5, 3.0);
  s.enumeration<KernelType>(
      "numerics.kernel", [](C& c) -> KernelType& { return c.numerics.kernel; },
      {"cubic_spline", "wendland_c2", "wendland_c4"}, "smoothing kernel (support 2h)");
  s.enumeration<DensityModel>(
      "numerics.density", [](C& c) -> DensityModel& { return c.numerics.density; },
      {"summation", "continuity"}, "density: summation (Eq. 1) or continuity equation");
  s.number(
      "numerics.density_diffusion", [](C& c) -> double& { return c.numerics.density_diffusion; }, "",
      "delta-SPH density diffusion coefficient (continuity only; 0: off)", 0, 1);
  s.number(
      "numerics.cavitation_pressure", [](C& c) -> double& { return c.numerics.cavitation_pressure; }, "Pa",
      "tension limit p >= -p_cav (a cavitation pressure; 0: off). Continuity density is floored at the EOS "
      "inverse of -p_cav, so a stretched or detached particle keeps at most p_cav of tension (without it a "
      "pair that left each other's support keeps p ~ -0.3 B); with summation the free-surface clamp already "
      "gives p >= p_b, so it changes nothing there",
      0, kInf);
  s.number(
      "numerics.sound_speed", [](C& c) -> double& { return c.numerics.sound_speed; }, "m/s",
      "artificial sound speed c0 (0: 10 x maximum speed)", 0, kInf);
  s.number(
      "numerics.eos_gamma", [](C& c) -> double& { return c.numerics.eos_gamma; }, "", "Tait exponent", 1, 10);
  s.number(
      "numerics.background_pressure", [](C& c) -> double& { return c.numerics.background_pressure; }, "Pa",
      "background pressure added to the Tait EOS", 0, kInf);
  s.enumeration<ViscosityModel>(
      "numerics.viscosity", [](C& c) -> ViscosityModel& { return c.numerics.viscosity; },
      {"newtonian_stress", "morris", "none"},
      "viscosity: full Newtonian stress (Eq. 3), Morris laminar, or none");
  s.enumeration<PressureTerm>(
      "numerics.pressure_term", [](C& c) -> PressureTerm& { return c.numerics.pressure_term; },
      {"symmetric", "tensile_control", "riemann"},
      "pressure term of the momentum equation: the study's symmetric form (Eq. 2), with the tensile "
      "instability control of Sun et al. (2018) (|p_i| for p_i < 0 away from the free surface; needs "
      "numerics.shifting = \"delta_plus\", whose free-surface indicator it uses), or the pairwise "
      "acoustic Riemann solver with the low-dissipation limiter of Zhang, Hu & Adams (2017)");
  s.number(
      "numerics.artificial_viscosity_alpha",
      [](C& c) -> double& { return c.numerics.artificial_viscosity_alpha; }, "",
      "Monaghan artificial viscosity alpha", 0, 10);
  s.number(
      "numerics.artificial_viscosity_beta",
      [](C& c) -> double& { return c.numerics.artificial_viscosity_beta; }, "",
      "Monaghan artificial viscosity beta", 0, 10);
  s.number(
      "numerics.artificial_stress", [](C& c) -> double& { return c.numerics.artificial_stress; }, "",
      "Monaghan (2000) artificial stress epsilon (0: off)", 0, 1);
  s.boolean(
      "numerics.wall_tension", [](C& c) -> bool& { return c.numerics.wall_tension; },
      "fluid-wall pairs of the pressure term carry negative pressure (tension, down to "
      "numerics.cavitation_pressure), as a wall wetted by a liquid does; false: a wall only pushes");
  s.enumeration<ShiftingModel>(
      "numerics.shifting", [](C& c) -> ShiftingModel& { return c.numerics.shifting; },
      {"none", "delta_plus", "transport_velocity"},
      "particle shifting: none; delta+-SPH (Sun et al. 2017: a Fickian shift made tangential near the "
      "free surface, detected from the renormalisation matrix); or the transport-velocity formulation "
      "(Adami, Hu & Adams 2013: a background pressure moves the particles and its momentum enters as an "
      "extra stress; the same free-surface treatment)");
  s.number(
      "numerics.shifting_coefficient", [](C& c) -> double& { return c.numerics.shifting_coefficient; }, "",
      "multiplies the delta+-SPH shift -(2h)^2 (|v|max dt/h) sum_j [1 + R (W_ij/W(dx))^4] grad W_ij V_j "
      "(1: Sun et al. 2017)",
      0, 10);
  s.number(
      "numerics.shifting_limit", [](C& c) -> double& { return c.numerics.shifting_limit; }, "",
      "largest shift per step, in units of dx", 0, 1);
  s.number(
      "numerics.transport_pressure", [](C& c) -> double& { return c.numerics.transport_pressure; }, "Pa",
      "background pressure p_b of numerics.shifting = \"transport_velocity\" (0: rho0 c0^2, Adami et al. "
      "2013)",
      0, kInf);
  s.integer<int>(
      "numerics.reorder_interval", [](C& c) -> int& { return c.numerics.reorder_interval; },
      "steps between spatial re-sorts (0: never)", 0, 1e9);
  s.integer<int>(
      "numerics.cells_per_support", [](C& c) -> int& { return c.numerics.cells_per_support; },
      "neighbour-search cells per kernel support along each axis (speed only: neighbour lists are in "
      "canonical order, so results do not depend on it)",
      1, 4);
  s.number(
      "numerics.neighbour_skin", [](C& c) -> double& { return c.numerics.neighbour_skin; }, "",
      "Verlet skin as a fraction of the kernel support: the cell search builds candidate lists out to "
      "support x (1 + skin) and runs again only when a particle has moved half the skin; each step filters "
      "them (speed only: the lists, and so every result, are the same for any skin; 0: the cell search "
      "every step, and half the list memory; 0.05 measured fastest on the dam breaks, x1.4-1.5; 0.2 on "
      "the 2D impact, whose splash crosses a thin skin in a few steps: docs/performance.md)",
      0, 1);
  s.boolean(
      "numerics.skip_idle", [](C& c) -> bool& { return c.numerics.skip_idle; },
      "skip work whose result is known: frozen fluid particles (solid acting as wall) leave the momentum "
      "loop, and with physics.solid_pressure = \"extrapolated\" the density loop (their acceleration is "
      "never used, their density is the wall extrapolation's); a conducting substrate's particles farther "
      "than a kernel support from every fluid particle and every wall particle whose temperature has "
      "changed are not updated (their rate is exactly 0). false: compute both, to measure the shortcuts "
      "(docs/performance.md, \"Only what the scene requires\")");

  // time
  s.number(
      "time.end", [](C& c) -> double& { return c.time.end; }, "s", "physical end time", 0, kInf, true);
  s.number(
      "time.output_interval", [](C& c) -> double& { return c.time.output_interval; }, "s",
      "physical time between frames", 0, kInf, true);
  s.enumeration<TimeStepMode>(
      "time.mode", [](C& c) -> TimeStepMode& { return c.time.mode; }, {"adaptive", "fixed"},
      "adaptive dt or the fixed time.dt");
  s.number(
      "time.dt", [](C& c) -> double& { return c.time.dt; }, "s", "fixed time step (the study: 1e-9)", 0, kInf,
      true);
  s.number(
      "time.cfl", [](C& c) -> double& { return c.time.cfl; }, "", "CFL coefficient: dt <= C h/(c0 + |v|max)",
      0, 1, true);
  s.number(
      "time.viscous_coefficient", [](C& c) -> double& { return c.time.viscous_coefficient; }, "",
      "dt <= C h^2/nu", 0, 1, true);
  s.number(
      "time.force_coefficient", [](C& c) -> double& { return c.time.force_coefficient; }, "",
      "dt <= C sqrt(h/|a|max)", 0, 1, true);
  s.number(
      "time.capillary_coefficient", [](C& c) -> double& { return c.time.capillary_coefficient; }, "",
      "dt <= C sqrt(rho h^3/(2 pi sigma))", 0, 1, true);
  s.number(
      "time.thermal_coefficient", [](C& c) -> double& { return c.time.thermal_coefficient; }, "",
      "dt <= C rho c h^2/k", 0, 1, true);
  s.number(
      "time.max_dt", [](C& c) -> double& { return c.time.max_dt; }, "s", "upper bound on dt (0: none)", 0,
      kInf);
  s.integer<long>(
      "time.max_steps", [](C& c) -> long& { return c.time.max_steps; },
      "stop after this many steps (0: no limit)", 0, 1e15);

  // physics
  s.vec3(
      "physics.gravity", [](C& c) -> Vec3& { return c.physics.gravity; }, "m/s^2",
      "gravity [x, y, z] (z up; off by default)");
  s.enumeration<HeatModel>(
      "physics.heat", [](C& c) -> HeatModel& { return c.physics.heat; },
      {"none", "conduction", "artificial_heat"},
      "heat: Cleary-Monaghan conduction (default) or the study's artificial heat (Eqs. 7-11)");
  s.number(
      "physics.artificial_heat_alpha", [](C& c) -> double& { return c.physics.artificial_heat_alpha; }, "",
      "alpha_Pi of Eq. 7", 0, kInf);
  s.number(
      "physics.artificial_heat_beta", [](C& c) -> double& { return c.physics.artificial_heat_beta; }, "",
      "beta_Pi of Eq. 7", 0, kInf);
  s.boolean(
      "physics.viscous_heating", [](C& c) -> bool& { return c.physics.viscous_heating; },
      "viscous dissipation heats the fluid (Eq. 12)");
  s.enumeration<PhaseModelType>(
      "physics.phase", [](C& c) -> PhaseModelType& { return c.physics.phase; }, {"none", "enthalpy"},
      "phase change: enthalpy rule (Eq. 13, two c_p) or none");
  s.boolean(
      "physics.solid_is_wall", [](C& c) -> bool& { return c.physics.solid_is_wall; },
      "solid particles stop and act as wall for the liquid");
  s.enumeration<SolidPressure>(
      "physics.solid_pressure", [](C& c) -> SolidPressure& { return c.physics.solid_pressure; },
      {"own", "extrapolated"},
      "pressure of a frozen (solid) particle: its own density through the EOS (own), or extrapolated from "
      "the moving liquid around it as for a wall particle (Adami 2012 Eq. 27)");
  s.number(
      "physics.mushy_viscosity_factor", [](C& c) -> double& { return c.physics.mushy_viscosity_factor; }, "",
      "viscosity multiplier reached at liquid fraction 0 in the mushy zone (1: no ramp)", 1, 1e6);
  s.enumeration<ContactFreezing>(
      "physics.contact_freezing", [](C& c) -> ContactFreezing& { return c.physics.contact_freezing; },
      {"particle", "skin"},
      "where the solid a liquid forms on the substrate stays: in the particle that forms it (particle: a "
      "particle sliding over the wall keeps freezing as it slides) or on the substrate under it (skin: a "
      "frozen skin that stays where it formed and turns the particle over it solid once it holds a "
      "particle's solid; needs physics.phase = \"enthalpy\" and an isothermal substrate)");
  s.number(
      "physics.skin_anchor_fraction", [](C& c) -> double& { return c.physics.skin_anchor_fraction; }, "",
      "contact_freezing = \"skin\": the solid, as a fraction of a particle's mass, a skin cell holds before "
      "the contact particle over it takes it and stops (1: the skin becomes a solid particle; 0.5: the front "
      "has "
      "passed the particle's centre, and the particle holds still while half liquid)",
      0.05, 1);
  s.enumeration<SurfaceTensionModel>(
      "physics.surface_tension", [](C& c) -> SurfaceTensionModel& { return c.physics.surface_tension; },
      {"none", "lennard_jones", "pairwise_cosine", "csf"},
      "surface tension: the study's Lennard-Jones (Eqs. 4-5), the Tartakovsky-Meakin pairwise force, or the "
      "continuum surface force (csf: sigma = material.surface_tension as given, needs numerics.density = "
      "\"continuity\")");
  s.enumeration<LjEpsilonSource>(
      "physics.lj_epsilon_source", [](C& c) -> LjEpsilonSource& { return c.physics.lj_epsilon_source; },
      {"calibrated", "direct"},
      "LJ epsilon from material.surface_tension via the calibration, or physics.lj_epsilon");
  s.number(
      "physics.lj_epsilon", [](C& c) -> double& { return c.physics.lj_epsilon; }, "J",
      "pair strength when lj_epsilon_source = direct: LJ epsilon (J; J/m in 2D) or the cosine force s (N; "
      "N/m in 2D)",
      0, kInf);
  s.number(
      "physics.lj_sigma_ratio", [](C& c) -> double& { return c.physics.lj_sigma_ratio; }, "",
      "sigma_r/dx of Eq. 4 (the study: 1)", 0.1, 3);
  s.number(
      "physics.lj_cutoff_ratio", [](C& c) -> double& { return c.physics.lj_cutoff_ratio; }, "",
      "pair force cut-off radius / h", 0.5, 3);
  s.string(
      "physics.calibration_file", [](C& c) -> std::string& { return c.physics.calibration_file; },
      "epsilon-sigma relation from `splatsph calibrate` (relative to the case file)");
  s.boolean(
      "physics.stop_when_solid", [](C& c) -> bool& { return c.physics.stop_when_solid; },
      "end the run when no droplet particle is liquid or mushy");
  s.boolean(
      "physics.freeze_quiescent", [](C& c) -> bool& { return c.physics.freeze_quiescent; },
      "once the liquid is quiescent, freeze every droplet particle and step at the thermal dt limit alone "
      "(docs/physics-models.md)");
  s.number(
      "physics.quiescent_speed_ratio", [](C& c) -> double& { return c.physics.quiescent_speed_ratio; }, "",
      "quiescent: rms speed of the moving droplet particles below this fraction of droplet.speed", 0, 1);
  s.number(
      "physics.quiescent_duration", [](C& c) -> double& { return c.physics.quiescent_duration; }, "s",
      "quiescent: for at least this long", 0, kInf);
  s.boolean(
      "physics.freeze_ejecta", [](C& c) -> bool& { return c.physics.freeze_ejecta; },
      "freeze droplet particles that leave the box over the substrate (footprint x ejecta_height_ratio d): "
      "they no longer hold stop_when_solid or the quiescence test and act on nothing (no neighbour of any "
      "particle) (docs/physics-models.md)");
  s.number(
      "physics.ejecta_height_ratio", [](C& c) -> double& { return c.physics.ejecta_height_ratio; }, "",
      "height of the ejecta box over the substrate / droplet diameter", 0.1, 1e3);

  // output
  s.string(
      "output.directory", [](C& c) -> std::string& { return c.output.directory; },
      "output folder (default: out/<name>)");
  s.boolean(
      "output.write_wall", [](C& c) -> bool& { return c.output.write_wall; },
      "write wall particles (Kind = 1) into frames");
  s.integer<long>(
      "output.max_frames", [](C& c) -> long& { return c.output.max_frames; },
      "most frames a run may write (time.end / time.output_interval + 1); a guard against a mistyped "
      "interval filling the disk: raise it to write more",
      1, 1e9);
  s.integer<long>(
      "output.checkpoint_every", [](C& c) -> long& { return c.output.checkpoint_every; },
      "write the run's complete state (checkpoint.bin, one file overwritten in place) after every this "
      "many frames and at the run's end, for `splatsph run --restart RUN_DIR`; 0: no checkpoints",
      0, 1e9);
  return s;
}

Schema<FluidBox> makeFluidBoxSchema() {
  Schema<FluidBox> s;
  s.vec3(
      "min", [](FluidBox& b) -> Vec3& { return b.min; }, "m", "lower corner [x, y, z]");
  s.vec3(
      "max", [](FluidBox& b) -> Vec3& { return b.max; }, "m", "upper corner [x, y, z]");
  s.vec3(
      "velocity", [](FluidBox& b) -> Vec3& { return b.velocity; }, "m/s", "initial velocity");
  s.number(
      "temperature", [](FluidBox& b) -> double& { return b.temperature; }, "K", "initial temperature", 0,
      kInf, true);
  return s;
}

Schema<WallBox> makeWallBoxSchema() {
  Schema<WallBox> s;
  s.vec3(
      "min", [](WallBox& b) -> Vec3& { return b.min; }, "m", "inner lower corner [x, y, z] of the container");
  s.vec3(
      "max", [](WallBox& b) -> Vec3& { return b.max; }, "m", "inner upper corner [x, y, z]");
  s.boolean(
      "open_top", [](WallBox& b) -> bool& { return b.open_top; }, "no lid");
  s.number(
      "temperature", [](WallBox& b) -> double& { return b.temperature; }, "K", "wall temperature", 0, kInf,
      true);
  return s;
}

}  // namespace

const Schema<Case>& caseSchema() {
  static const Schema<Case> s = makeCaseSchema();
  return s;
}
const Schema<Material>& materialSchema() {
  static const Schema<Material> s = [] {
    Schema<Material> m;
    addMaterialKeys(m);
    return m;
  }();
  return s;
}
const Schema<FluidBox>& fluidBoxSchema() {
  static const Schema<FluidBox> s = makeFluidBoxSchema();
  return s;
}
const Schema<WallBox>& wallBoxSchema() {
  static const Schema<WallBox> s = makeWallBoxSchema();
  return s;
}

const std::string& enumName(const std::string& path, int value) {
  const KeySpec<Case>* k = caseSchema().find(path);
  if (!k || k->type != KeyType::Enum)
    throw std::logic_error("enumName: " + path + " is not an enum key of the case");
  if (value < 0 || static_cast<std::size_t>(value) >= k->choices.size())
    throw std::logic_error("enumName: value " + std::to_string(value) + " out of range for " + path);
  return k->choices[static_cast<std::size_t>(value)];
}

}  // namespace splat
