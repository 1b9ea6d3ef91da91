#pragma once
// The numerics of the coherent-film formulation under test, in one place: the probes
// (EllipticalDropTest.cpp, SlidingFilmTest.cpp) call useCoherentFilmNumerics(), so switching the
// formulation they judge is a change here only.
#include <cmath>
#include <stdexcept>

#include "case/Case.h"

namespace splat::testing {

/// Largest tension a particle may hold, as a fraction of the density deficit it stands for: the
/// EOS tension at rho = (1 - kCavitationDensityDeficit) rho0. 0.5 % is half the 1 % density
/// variation weakly compressible SPH is designed to (Monaghan 1994: c0 >= 10 |v|max), so a
/// stretched particle never stores more tension than the scheme's compressibility admits. It is the
/// limit the coarse 45 deg impact keeps coherent with (CavitationTest.cpp: 2e7 Pa at c0 = 800 m/s,
/// rho >= 0.9946 rho0), and above the pressures of the probes (elliptical drop: centre pressure
/// rho (A0 R)^2 / 2 = 0.018 B; sliding film: rho U^2 = 0.05 B at U = c0/10 is dynamic, not tension).
constexpr double kCavitationDensityDeficit = 0.005;

/// The Tait tension at rho = (1 - deficit) rho0: B [1 - (1 - deficit)^gamma], B = rho0 c0^2 / gamma.
inline double cavitationPressure(const Case& c, double deficit = kCavitationDensityDeficit) {
  const double g = c.numerics.eos_gamma;
  const double B = c.material.density * c.numerics.sound_speed * c.numerics.sound_speed / g;
  return B * (1.0 - std::pow(1.0 - deficit, g));
}

/// Continuity density with delta-SPH diffusion (Molteni & Colagrossi 2009; Antuono et al. 2010,
/// delta = 0.1), Wendland C2 at h = 2 dx, the tension limit above, walls that carry tension and
/// delta+-SPH shifting (Sun et al. 2017) at half the paper's coefficient: the numerics of
/// cases/validation/impact-2d-vof.toml (docs/physics-models.md, "Coherent film"). Needs c.material.density
/// and c.numerics.sound_speed set (the limit is a fraction of the EOS stiffness).
inline void useCoherentFilmNumerics(Case& c) {
  if (!(c.numerics.sound_speed > 0.0))
    throw std::invalid_argument("useCoherentFilmNumerics: set numerics.sound_speed first");
  c.numerics.density = DensityModel::Continuity;
  c.numerics.density_diffusion = 0.1;
  c.numerics.kernel = KernelType::WendlandC2;
  c.numerics.smoothing_ratio = 2.0;  // 50 neighbours in 2D: the film tears at 1.5 (28)
  c.numerics.cavitation_pressure = cavitationPressure(c);
  c.numerics.wall_tension = true;  // a wetted wall holds the film (else it lifts off under tension)
  c.numerics.shifting = ShiftingModel::DeltaPlus;
  c.numerics.shifting_coefficient = 0.5;
  c.numerics.viscosity = ViscosityModel::Morris;  // Eq. 3 kicks free-surface particles off the sheet
}

/// A survey variant: the coherent numerics with another kernel and h/dx, and with summation density
/// (Eq. 1, no diffusion, no tension limit) when `density` says so.
inline void useSurveyNumerics(Case& c, DensityModel density, KernelType kernel, double smoothing_ratio) {
  useCoherentFilmNumerics(c);
  c.numerics.kernel = kernel;
  c.numerics.smoothing_ratio = smoothing_ratio;
  if (density == DensityModel::Summation) {
    c.numerics.density = DensityModel::Summation;
    c.numerics.density_diffusion = 0.0;
    c.numerics.cavitation_pressure = 0.0;
  }
}

}  // namespace splat::testing
