// numerics.cavitation_pressure: the tension limit p >= -p_cav for continuity density (a density
// floor at the EOS inverse of -p_cav), and the continuity stepper (ContinuityDensity.h) under
// tension. (1) A pair under tension oscillates with constant energy (the old predictor-corrector let
// such pairs grow until the 45 deg impact blew up at 0.6 us). (2) A pair flying apart loses m W(r0)
// of its continuity density (nothing refills it once the pair has left the support): without the
// floor it ends at p ~ -0.3 B; with it the density stops at the floor. (3) The study's 45 deg
// reference impact (cases/ysz-2d-45deg-study-numerics.toml with continuity + delta-SPH 0.1 + the limit) at
// dx = 3 um stays a coherent liquid for 3 us: median rho/rho0 > 0.98 and ~no mass above 3 D (with
// summation + the free-surface clamp the drop expands like a gas: median 0.57 at 3 us).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "PhysicsScenes.h"
#include "case/CaseReader.h"
#include "common/Error.h"
#include "kernel/CubicSpline.h"
#include "sim/Simulation.h"

namespace splat {
namespace {

using PairSolver = SphSolver<2, CubicSpline<2>>;

struct PairResult {
  double rho_min, p_min, v_max, energy_drift;
};

// Two fluid particles r0 apart (cubic spline, h = dx as in the study) at density rho_init, flying
// apart at +-u. energy_drift: worst |E - E0| / E0 of E = sum m (|v|^2/2 + e(rho)).
PairResult particlePair(double p_cav, double u, double r0_dx, double rho_init, long steps) {
  const double dx = 3e-6, rho0 = 5890.0, c0 = 800.0;
  Case c = testing::hydroCase(2, dx, rho0, 0.0);
  c.numerics.kernel = KernelType::CubicSpline;
  c.numerics.smoothing_ratio = 1.0;
  c.numerics.viscosity = ViscosityModel::None;
  c.numerics.density = DensityModel::Continuity;
  c.numerics.density_diffusion = 0.1;
  c.numerics.sound_speed = c0;
  c.numerics.cavitation_pressure = p_cav;
  // Fixed dt (as in the study): with the adaptive dt, which follows max |v|, the step is no longer
  // time-reversible and this oscillator loses 4 % of its energy in 20000 steps (0.3 % at fixed dt).
  c.time.mode = TimeStepMode::Fixed;
  c.time.dt = 0.25 * dx / c0;
  Scene<2> s;
  const double m = rho0 * dx * dx;
  s.particles.add(ParticleKind::Fluid, VecD<2>(-0.5 * r0_dx * dx, 0.0), VecD<2>(-u, 0.0), m, rho_init, 0.0);
  s.particles.add(ParticleKind::Fluid, VecD<2>(0.5 * r0_dx * dx, 0.0), VecD<2>(u, 0.0), m, rho_init, 0.0);
  s.temperature = {300.0, 300.0};
  s.max_speed = u;
  PairSolver sim(c, std::move(s));
  PairResult r{rho0, 0.0, 0.0, 0.0};
  const auto& ps = sim.particles();
  auto energy = [&] {
    double e = 0.0;
    for (std::size_t i = 0; i < 2; ++i)
      e += ps.m[i] * (0.5 * ps.v[i].squaredNorm() + sim.eos().elasticEnergy(ps.rho[i]));
    return e;
  };
  const double E0 = energy();
  for (long n = 0; n < steps; ++n) {
    sim.step();
    for (std::size_t i = 0; i < 2; ++i) {
      r.rho_min = std::min(r.rho_min, ps.rho[i]);
      r.p_min = std::min(r.p_min, ps.p[i]);
      r.v_max = std::max(r.v_max, ps.v[i].norm());
    }
    r.energy_drift = std::max(r.energy_drift, std::abs(energy() - E0) / E0);
  }
  std::printf(
      "pair r0 = %.2f dx, rho %.3f rho0, p_cav = %.2e Pa, u = %.0f m/s: min rho/rho0 %.4f, min p %.3e Pa "
      "(= %.3f B), max speed %.2f m/s, energy drift %.3f %% after %ld steps\n",
      r0_dx, rho_init / rho0, p_cav, u, r.rho_min / rho0, r.p_min, r.p_min / sim.eos().stiffness(), r.v_max,
      100 * r.energy_drift, steps);
  return r;
}

TEST(Cavitation, PairUnderTensionOscillatesWithConstantEnergy) {
  // Two particles at rest 1.5 dx apart at 0.95 rho0 (p = -0.3 B) pull each other in and oscillate
  // about the density at which the tension vanishes. Continuity for a pair is rho = rho_init +
  // m (W(r) - W(r0)): a conservative oscillator, so E must stay constant; with the old
  // predictor-corrector density this is the 'detached pair' whose amplitude grew until the
  // 45 deg impact blew up at 0.6 us (docs/architecture.md). Measured: worst drift 0.33 %, no trend.
  const PairResult r = particlePair(0.0, 0.0, 1.5, 0.95 * 5890.0, 20000);
  EXPECT_LT(r.energy_drift, 0.01);
  EXPECT_LT(r.v_max, 0.1 * 800.0);
  EXPECT_GT(r.v_max, 1.0);  // it did move
}

TEST(Cavitation, SeparatingPairStopsAtTheTensionLimit) {
  const double p_cav = 2e7, u = 40.0;  // Pa (0.037 B at c0 = 800 m/s), m/s (0.05 c0)
  const PairResult off = particlePair(0.0, u, 1.0, 5890.0, 2000);
  const PairResult on = particlePair(p_cav, u, 1.0, 5890.0, 2000);
  // Without the limit the continuity density falls by m W(dx) (5 %: p ~ -0.3 B).
  EXPECT_LT(off.p_min, -5 * p_cav);
  EXPECT_GE(on.p_min, -p_cav * (1 + 1e-9));
  EXPECT_GT(on.rho_min, 0.99 * 5890.0);
  EXPECT_LT(on.v_max, 1.01 * u);  // the limited tension can only slow the pair
}

struct ImpactResult {
  double median_rho, mass_high, zmax;
  long steps;
  bool stable;
};

ImpactResult coarseImpact(const std::string& file, const std::vector<KeyOverride>& extra) {
  std::vector<KeyOverride> o = {parseOverride("physics.heat=none"), parseOverride("physics.phase=none"),
                                parseOverride("physics.stop_when_solid=false"),
                                parseOverride("physics.freeze_quiescent=false"),
                                parseOverride("numerics.spacing=3e-6")};
  o.insert(o.end(), extra.begin(), extra.end());
  Case c = readCase(std::string(SPLAT_SOURCE_DIR) + "/cases/" + file, o);
  const double t_end = 3e-6, D = c.droplet.diameter, rho0 = c.material.density;
  auto sim = makeSimulation(c);
  sim->setStepLimit(t_end);
  ImpactResult r{0.0, 0.0, 0.0, 0, true};
  try {
    while (sim->time() < t_end * (1 - 1e-12)) sim->step();
  } catch (const InstabilityError& e) {
    r.stable = false;
    std::printf("unstable: %s\n", e.what());
  }
  r.steps = sim->stepCount();
  const Frame f = sim->frame();
  const auto& kind = f.pointArray("Kind")->values;
  const auto& rho = f.pointArray("Density")->values;
  const auto& m = f.pointArray("Mass")->values;
  std::vector<double> ratio;
  double mass = 0.0, high = 0.0;
  for (std::size_t i = 0; i < kind.size(); ++i) {
    if (kind[i] != 0.0) continue;
    const double z = f.points[3 * i + 2];
    ratio.push_back(rho[i] / rho0);
    mass += m[i];
    if (z > 3 * D) high += m[i];
    r.zmax = std::max(r.zmax, z);
  }
  std::nth_element(ratio.begin(), ratio.begin() + ratio.size() / 2, ratio.end());
  r.median_rho = ratio[ratio.size() / 2];
  r.mass_high = high / mass;
  return r;
}

TEST(Cavitation, CoarseReferenceImpactStaysALiquid) {
  // Continuity, delta-SPH 0.1, p_cav = 2e7 Pa (rho >= 0.9946 rho0 at c0 = 800 m/s), hydrodynamics only.
  const ImpactResult r =
      coarseImpact("ysz-2d-45deg-study-numerics.toml", {parseOverride("numerics.density=continuity"),
                                                        parseOverride("numerics.density_diffusion=0.1"),
                                                        parseOverride("numerics.cavitation_pressure=2e7")});
  std::printf(
      "45 deg impact, dx 3 um, continuity + delta 0.1 + p_cav 2e7 Pa, 3 us: %s after %ld steps, "
      "median rho/rho0 %.4f, mass above 3 D %.4f, max z %.1f um\n",
      r.stable ? "stable" : "UNSTABLE", r.steps, r.median_rho, r.mass_high, r.zmax * 1e6);
  EXPECT_TRUE(r.stable);
  EXPECT_GT(r.median_rho, 0.98);
  EXPECT_LT(r.mass_high, 0.01);  // ~0: at most a splash particle or two of 316
}

}  // namespace
}  // namespace splat
