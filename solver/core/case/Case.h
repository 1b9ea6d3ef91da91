#pragma once
// The resolved case: every choice of a run, SI units, angles in radians inside.
// Filled by CaseReader from TOML (docs/case-format.md); every field has its key in CaseSchema.cpp.
#include <array>
#include <string>
#include <vector>

#include "case/Material.h"

namespace splat {

enum class KernelType { CubicSpline, WendlandC2, WendlandC4 };
enum class DensityModel { Summation, Continuity };
enum class ViscosityModel { NewtonianStress, Morris, None };
enum class PressureTerm { Symmetric, TensileControl, Riemann };
enum class ShiftingModel { None, DeltaPlus, TransportVelocity };
enum class ContactFreezing { Particle, Skin };
enum class SolidPressure { Own, Extrapolated };
enum class WallCondition { NoSlip, FreeSlip };
enum class Lattice { Square, Hexagonal };
enum class DropletShape { Auto, Sphere, Disk };
enum class TimeStepMode { Adaptive, Fixed };
enum class HeatModel { None, Conduction, ArtificialHeat };
enum class PhaseModelType { None, Enthalpy };
enum class SubstrateThermal { Isothermal, Conducting };
enum class SurfaceTensionModel { None, LennardJones, PairwiseCosine, Csf };
enum class LjEpsilonSource { Calibrated, Direct };
enum class CaseModel { Custom, AsPublished };              ///< case/ModelPreset.h
enum class CaseQuality { Custom, Draft, Standard, Fine };  ///< case/QualityPreset.h

using Vec3 = std::array<double, 3>;

struct DropletSpec {
  bool enabled = true;
  DropletShape shape = DropletShape::Auto;  ///< auto: disk in 2D, sphere in 3D
  double diameter = 60e-6;                  ///< d, m
  double speed = 80.0;                      ///< V, m/s
  double impact_angle = 0.0;                ///< theta from the substrate normal, rad
  double temperature = 3000.0;              ///< K
  double gap = 0.0;  ///< distance of the lowest point above the substrate, m (0: kernel support)
  Lattice lattice = Lattice::Square;
};

/// A block of fluid (validation scenes: dam break, water column, slabs).
struct FluidBox {
  Vec3 min{0, 0, 0};
  Vec3 max{0, 0, 0};
  Vec3 velocity{0, 0, 0};
  double temperature = 300.0;
};

/// Walls other than the substrate: a box container (open top) of fixed wall particles.
struct WallBox {
  Vec3 min{0, 0, 0};
  Vec3 max{0, 0, 0};
  bool open_top = true;
  double temperature = 300.0;
};

struct SubstrateSpec {
  bool enabled = true;
  double length = 0.0;         ///< extent along x, m (0: 6 d)
  double width = 0.0;          ///< extent along y in 3D, m (0: 6 d)
  double temperature = 500.0;  ///< K
  WallCondition condition = WallCondition::NoSlip;
  SubstrateThermal thermal = SubstrateThermal::Isothermal;
  // conducting substrate
  double density = 5890.0;
  double specific_heat = 580.0;
  double conductivity = 2.0;
  double thickness = 0.0;           ///< m (0: the kernel support)
  double contact_resistance = 0.0;  ///< R_c, m^2 K / W
  double adhesion = 0.0;  ///< fluid-substrate surface-tension strength relative to fluid-fluid (wetting)
};

struct NumericsSpec {
  double spacing = 1.5e-6;       ///< dx, m
  double smoothing_ratio = 1.0;  ///< h/dx (the study: 1.0)
  KernelType kernel = KernelType::CubicSpline;
  DensityModel density = DensityModel::Summation;
  double density_diffusion = 0.0;    ///< delta of delta-SPH (0: off; 0.1 typical)
  double cavitation_pressure = 0.0;  ///< Pa; tension limit p >= -p_cav (continuity: density floor); 0: off
  double sound_speed = 0.0;          ///< c0, m/s (0: 10 x the scene's maximum speed)
  double eos_gamma = 7.0;
  double background_pressure = 0.0;  ///< Pa
  ViscosityModel viscosity = ViscosityModel::NewtonianStress;
  PressureTerm pressure_term = PressureTerm::Symmetric;
  double artificial_viscosity_alpha = 0.0;
  double artificial_viscosity_beta = 0.0;
  double artificial_stress = 0.0;  ///< epsilon of Monaghan (2000); 0: off, 0.2 typical
  bool wall_tension = false;       ///< fluid-wall pairs carry negative pressure (false: a wall only pushes)
  ShiftingModel shifting = ShiftingModel::None;  ///< particle shifting (physics/hydro/ParticleShifting.h)
  double shifting_coefficient = 1.0;             ///< multiplies the delta+-SPH shift (Sun et al. 2017: 1)
  double shifting_limit = 0.1;                   ///< largest shift per step, in dx
  double transport_pressure = 0.0;               ///< p_b of the transport velocity (Pa; 0: rho0 c0^2)
  int reorder_interval = 50;                     ///< steps between spatial re-sorts of particles
  int cells_per_support =
      1;  ///< neighbour-search cells per kernel support (speed only: results do not depend on it)
  double neighbour_skin = 0.05;  ///< Verlet skin / kernel support (0: the cell search every step)
  bool skip_idle = true;  ///< skip work whose result is known: frozen particles, quiet conducting walls
};

struct TimeSpec {
  double end = 10e-6;             ///< s
  double output_interval = 1e-6;  ///< s
  TimeStepMode mode = TimeStepMode::Adaptive;
  double dt = 1e-9;                     ///< fixed dt, s (the study: 1 ns)
  double cfl = 0.25;                    ///< dt <= cfl h/(c0 + |v|max)
  double viscous_coefficient = 0.125;   ///< dt <= C h^2/nu
  double force_coefficient = 0.25;      ///< dt <= C sqrt(h/|a|max)
  double capillary_coefficient = 0.25;  ///< dt <= C sqrt(rho h^3/(2 pi sigma))
  double thermal_coefficient = 0.1;     ///< dt <= C rho c h^2/k
  double max_dt = 0.0;                  ///< upper bound, s (0: none)
  long max_steps = 0;                   ///< stop after this many steps (0: none)
};

struct PhysicsSpec {
  Vec3 gravity{0, 0, 0};  ///< m/s^2, frame axes (z up)
  HeatModel heat = HeatModel::Conduction;
  double artificial_heat_alpha = 1.0;  ///< alpha_Pi of Eq. 7
  double artificial_heat_beta = 1.0;   ///< beta_Pi of Eq. 7
  bool viscous_heating = true;
  PhaseModelType phase = PhaseModelType::Enthalpy;
  bool solid_is_wall = true;                          ///< solid particles stop and act as wall
  SolidPressure solid_pressure = SolidPressure::Own;  ///< a frozen particle's pressure (AdamiWalls.h)
  double mushy_viscosity_factor = 1.0;                ///< mu multiplier at f = 0 in the mushy ramp (1: off)
  ContactFreezing contact_freezing = ContactFreezing::Particle;  ///< physics/phase/FrozenSkin.h
  double skin_anchor_fraction = 1.0;  ///< a particle's solid a skin holds before a particle takes it
  SurfaceTensionModel surface_tension = SurfaceTensionModel::None;
  LjEpsilonSource lj_epsilon_source = LjEpsilonSource::Calibrated;
  double lj_epsilon = 0.0;              ///< J, when lj_epsilon_source = direct
  double lj_sigma_ratio = 1.0;          ///< sigma_r / dx (Eq. 4: 1.0)
  double lj_cutoff_ratio = 2.0;         ///< cut-off radius / h
  std::string calibration_file;         ///< epsilon <-> sigma relation from `splatsph calibrate`
  bool stop_when_solid = true;          ///< end the run once no particle is liquid or mushy
  bool freeze_quiescent = true;         ///< freeze the quiescent splat, then step at the thermal limit
  double quiescent_speed_ratio = 0.02;  ///< quiescent: rms droplet speed < ratio x droplet.speed ...
  double quiescent_duration = 2e-6;     ///< ... for this long, s
  bool freeze_ejecta = true;            ///< freeze droplet particles that leave the box over the substrate
  double ejecta_height_ratio = 2.0;     ///< that box's height / droplet diameter
};

struct OutputSpec {
  std::string directory;      ///< relative to the working directory (default: out/<name>)
  bool write_wall = true;     ///< write substrate/wall particles (Kind = 1)
  long max_frames = 20000;    ///< refuse a case that would write more frames (a mistyped interval)
  long checkpoint_every = 1;  ///< frames between checkpoints (checkpoint.bin, for --restart); 0: none
};

struct Case {
  int format_version = 1;
  std::string name = "case";
  std::string source_file;                    ///< where it was read from (for messages), not a key
  CaseModel model = CaseModel::Custom;        ///< the preset its unset keys came from (case/ModelPreset.h)
  CaseQuality quality = CaseQuality::Custom;  ///< the resolution preset (case/QualityPreset.h)
  int dimension = 2;
  Material material;
  std::string material_file;  ///< the material file it came from, if any
  DropletSpec droplet;
  std::vector<FluidBox> fluid_boxes;
  std::vector<WallBox> wall_boxes;
  SubstrateSpec substrate;
  NumericsSpec numerics;
  TimeSpec time;
  PhysicsSpec physics;
  OutputSpec output;

  double smoothingLength() const { return numerics.smoothing_ratio * numerics.spacing; }
};

}  // namespace splat
