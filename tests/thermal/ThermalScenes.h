#pragma once
// Helpers of the thermal validation tests: 1D-like columns in 2D (periodic in x, particles held
// fixed so that only heat moves), exact solutions, and running a solver to a time.
#include <cmath>
#include <functional>
#include <utility>

#include "case/Case.h"
#include "case/CaseReader.h"
#include "kernel/CubicSpline.h"
#include "kernel/KernelConstants.h"
#include "physics/phase/NeumannFront.h"
#include "physics/surface/CalibrationFile.h"
#include "scene/SceneBuilder.h"
#include "sim/SphSolver.h"

namespace splat::thermal {

using Solver2 = SphSolver<2, CubicSpline<2>>;

/// A heat-only 2D case: no droplet, no viscosity, tiny c0 (the particles are frozen anyway).
inline Case heatOnlyCase(double dx) {
  Case c;
  c.dimension = 2;
  c.droplet.enabled = false;
  c.substrate.enabled = false;
  c.numerics.spacing = dx;
  c.numerics.kernel = KernelType::CubicSpline;
  c.numerics.viscosity = ViscosityModel::None;
  c.numerics.sound_speed = 1e-3;
  c.numerics.reorder_interval = 0;
  c.physics.heat = HeatModel::Conduction;
  c.physics.phase = PhaseModelType::None;
  c.physics.solid_is_wall = false;
  c.physics.stop_when_solid = false;
  c.physics.viscous_heating = false;
  return c;
}

/// The surface-tension drop tests' case: the YSZ reference case with `model`, Wendland C2 at
/// h = 1.5 dx (the pairwise forces cannot be calibrated with the study's kernel), no calibration file.
inline Case surfaceDropCase(SurfaceTensionModel model, int dimension, double dx) {
  Case c = readCase(std::string(SPLAT_SOURCE_DIR) + "/cases/ysz-2d-45deg-study-numerics.toml");
  c.dimension = dimension;
  c.physics.surface_tension = model;
  c.physics.calibration_file.clear();
  c.numerics.kernel = KernelType::WendlandC2;
  c.numerics.smoothing_ratio = 1.5;
  c.numerics.spacing = dx;
  return c;
}

/// The least-squares line p = p0 + b/R through a calibration relation's radii and pressures (at its
/// own strength): {p0, b}; p0 is the flat-interface pressure.
inline std::pair<double, double> relationFit(const CalibrationRelation& rel) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < rel.radii.size(); ++k) {
    const double x = 1.0 / rel.radii[k];
    sx += x, sy += rel.pressures[k], sxx += x * x, sxy += x * rel.pressures[k];
  }
  const double n = static_cast<double>(rel.radii.size());
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  return {(sy - slope * sx) / n, slope};
}

/// The case's scene with every fluid particle frozen, solved periodically over x in [-W/2, W/2).
inline std::unique_ptr<Solver2> frozenColumn(const Case& c, double width) {
  const CubicSpline<2> k(c.smoothingLength());
  Scene<2> s = buildScene<2>(
      c, [&](double r) { return k.W(r); }, k.support());
  for (std::size_t i = 0; i < s.particles.fluidCount(); ++i) s.particles.frozen[i] = 1;
  return std::make_unique<Solver2>(c, std::move(s),
                                   [&](CellGrid<2>& g) { g.setPeriodic(0, -0.5 * width, 0.5 * width); });
}

inline void runTo(Simulation& sim, double t) {
  sim.setStepLimit(t);
  while (sim.time() < t * (1 - 1e-12)) sim.step();
}

/// Two semi-infinite slabs in contact at z = 0 (docs/validation.md): T_c = (e1 T1 + e2 T2)/(e1 + e2).
struct TwoSlabs {
  double T1, e1, a1;  ///< z < 0: initial T, effusivity sqrt(k rho c), diffusivity
  double T2, e2, a2;  ///< z > 0
  double contact() const { return (e1 * T1 + e2 * T2) / (e1 + e2); }
  double at(double z, double t) const {
    const double Tc = contact();
    if (z < 0) return Tc + (T1 - Tc) * std::erf(-z / (2 * std::sqrt(a1 * t)));
    return Tc + (T2 - Tc) * std::erf(z / (2 * std::sqrt(a2 * t)));
  }
};

/// Neumann's two-phase Stefan problem (docs/validation.md): the core's NeumannFront.
using Neumann = NeumannFront;

}  // namespace splat::thermal
