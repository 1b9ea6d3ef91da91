// Conservation without walls: a freely translating drop keeps its mass, momentum and shape (and
// moves exactly like the same drop at rest, shifted by V t: Galilean invariance); colliding drops
// keep linear momentum to round-off with every viscosity model; an inviscid acoustic sloshing
// (standing wave in a periodic box) keeps its kinetic + elastic energy within 1 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "PhysicsScenes.h"
#include "kernel/CubicSpline.h"
#include "kernel/WendlandC2.h"

namespace splat {
namespace {

using Solver = SphSolver<2, WendlandC2<2>>;

Case freeDropCase(double dx) {
  Case c = testing::hydroCase(2, dx, 1000.0, 0.0);
  c.numerics.kernel = KernelType::WendlandC2;
  c.numerics.viscosity = ViscosityModel::None;
  c.numerics.sound_speed = 20.0;
  return c;
}

Scene<2> disk(const Case& c, double D, const VecD<2>& centre, const VecD<2>& v) {
  WendlandC2<2> k(c.smoothingLength());
  SceneBuilder<2> b(
      c.numerics.spacing, c.material.density, c.material.viscosity, [k](double r) { return k.W(r); },
      k.support());
  b.addDroplet(VecD<2>(centre[0], 0.0), centre[1] - 0.5 * D, D, Lattice::Square, v, 300.0);
  return b.build();
}

VecD<2> momentum(const ParticleSet<2>& ps) {
  VecD<2> P = VecD<2>::Zero();
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) P += ps.m[i] * ps.v[i];
  return P;
}
double mass(const ParticleSet<2>& ps) {
  double m = 0.0;
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) m += ps.m[i];
  return m;
}

TEST(Conservation, TranslatingDropKeepsMassMomentumAndShape) {
  const double D = 0.02, dx = D / 30, t_end = 0.05;
  const VecD<2> V(1.0, 0.5);
  Case c = freeDropCase(dx);
  // Viscosity (Eq. 3 stress) and artificial viscosity on: for a rigid translation every term must
  // vanish, which only holds if each uses velocity differences (Galilean invariance).
  c.material.viscosity = 0.01;
  c.numerics.viscosity = ViscosityModel::NewtonianStress;
  c.numerics.artificial_viscosity_alpha = 0.1;
  Solver moving(c, disk(c, D, VecD<2>::Zero(), V));
  Solver resting(c, disk(c, D, VecD<2>::Zero(), VecD<2>::Zero()));
  const auto& pm = moving.particles();
  const auto& pr = resting.particles();
  const double m0 = mass(pm);
  const VecD<2> P0 = momentum(pm);
  std::map<std::int64_t, VecD<2>> x0;
  for (std::size_t i = 0; i < pr.fluidCount(); ++i) x0[pr.id[i]] = pr.x[i];
  testing::runTo(moving, t_end);
  testing::runTo(resting, t_end);
  // Galilean invariance: moving particle = resting particle + V t; shape: displacement at rest.
  std::map<std::int64_t, VecD<2>> xr;
  for (std::size_t i = 0; i < pr.fluidCount(); ++i) xr[pr.id[i]] = pr.x[i];
  double galilean = 0.0, shape2 = 0.0, shape_max = 0.0;
  for (std::size_t i = 0; i < pm.fluidCount(); ++i) {
    const VecD<2> rest = xr.at(pm.id[i]);
    galilean = std::max(galilean, (pm.x[i] - V * moving.time() - rest).norm());
    const double d = (rest - x0.at(pm.id[i])).norm();
    shape2 += d * d;
    shape_max = std::max(shape_max, d);
  }
  const double shape_rms = std::sqrt(shape2 / pm.fluidCount());
  const double dP = (momentum(pm) - P0).norm() / P0.norm();
  std::printf(
      "translating drop (%zu particles, %ld steps): mass change %.1e, |dP|/|P| = %.1e, "
      "Galilean deviation %.1e dx, shape change rms %.3f dx, max %.3f dx\n",
      pm.fluidCount(), moving.stepCount(), mass(pm) - m0, dP, galilean / dx, shape_rms / dx, shape_max / dx);
  EXPECT_EQ(mass(pm), m0);
  EXPECT_LT(dP, 1e-12);
  EXPECT_LT(galilean, 1e-6 * dx);
  EXPECT_LT(shape_rms, 0.1 * dx);
  EXPECT_LT(shape_max, 0.5 * dx);
}

struct CollisionCase {
  ViscosityModel viscosity;
  DensityModel density;
  const char* name;
  ShiftingModel shifting = ShiftingModel::None;
};
class Collision : public ::testing::TestWithParam<CollisionCase> {};

TEST_P(Collision, CollidingDropsKeepLinearMomentumToRoundOff) {
  // Two drops of unequal size hit off-centre: pressure, viscosity, artificial viscosity and stress,
  // delta-SPH all act; every pair force must be antisymmetric.
  const CollisionCase cc = GetParam();
  const double D = 0.02, dx = D / 16;
  Case c = freeDropCase(dx);
  c.material.viscosity = 0.5;  // Pa s: Re ~ 40, viscosity matters
  c.numerics.viscosity = cc.viscosity;
  c.numerics.density = cc.density;
  c.numerics.density_diffusion = cc.density == DensityModel::Continuity ? 0.1 : 0.0;
  c.numerics.artificial_viscosity_alpha = 0.05;
  c.numerics.artificial_stress = 0.2;
  c.numerics.shifting = cc.shifting;  // the transport velocity's extra stress A is a pair force too
  WendlandC2<2> k(c.smoothingLength());
  SceneBuilder<2> b(dx, c.material.density, c.material.viscosity,
                    cc.density == DensityModel::Summation
                        ? std::function<double(double)>([k](double r) { return k.W(r); })
                        : std::function<double(double)>(),
                    k.support());
  b.addDroplet(VecD<2>(-0.6 * D, 0.0), -0.5 * D, D, Lattice::Square, VecD<2>(1.0, 0.0), 300.0);
  b.addDroplet(VecD<2>(0.5 * D, 0.0), -0.2 * D, 0.7 * D, Lattice::Hexagonal, VecD<2>(-1.5, 0.1), 300.0);
  Solver sim(c, b.build());
  const auto& ps = sim.particles();
  double scale = 0.0;
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) scale += ps.m[i] * ps.v[i].norm();
  const VecD<2> P0 = momentum(ps);
  testing::runTo(sim, 0.02);
  const double dP = (momentum(ps) - P0).norm() / scale;
  double vmax = 0.0;
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) vmax = std::max(vmax, ps.v[i].norm());
  std::printf("%s: |dP| / sum m|v| = %.1e after %ld steps (max speed %.2f m/s)\n", cc.name, dP,
              sim.stepCount(), vmax);
  EXPECT_LT(dP, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    Models, Collision,
    ::testing::Values(
        CollisionCase{ViscosityModel::NewtonianStress, DensityModel::Summation, "StressSummation"},
        CollisionCase{ViscosityModel::Morris, DensityModel::Summation, "MorrisSummation"},
        CollisionCase{ViscosityModel::NewtonianStress, DensityModel::Continuity, "StressContinuity"},
        CollisionCase{ViscosityModel::Morris, DensityModel::Continuity, "MorrisContinuityTransportVelocity",
                      ShiftingModel::TransportVelocity}),
    [](const auto& info) { return std::string(info.param.name); });

// Fluid filling a doubly periodic box (no walls, no free surface, no viscosity, no artificial
// viscosity) starts on its lattice with v_x = U sin(2 pi x / L): the flow piles up into compression
// and sloshes kinetic energy into elastic energy and back. E = sum_i m_i (|v_i|^2/2 + e(rho_i^EOS))
// (e the Tait elastic energy of the density the EOS actually sees: max(rho, rho0) with summation,
// SphSolverImpl.h) is conserved by the semi-discrete equations, so its drift measures the stepper.
// Returns the worst relative drift over two acoustic periods; kmin_over_E0 the lowest kinetic share.
double acousticSloshingDrift(DensityModel density, double& kmin_over_E0, long& steps) {
  const double L = 0.05, dx = L / 25, c0 = 2.0, U = 0.05 * c0;
  Case c = freeDropCase(dx);
  c.numerics.sound_speed = c0;
  c.numerics.density = density;
  const bool summation = density == DensityModel::Summation;
  WendlandC2<2> k(c.smoothingLength());
  SceneBuilder<2> b(
      dx, c.material.density, 0.0, [k](double r) { return k.W(r); }, k.support());
  b.addFluidBox(VecD<2>(0, 0), VecD<2>(L, L), VecD<2>::Zero(), 300.0);
  Solver sim(c, b.build(), [&](CellGrid<2>& g) {
    g.setPeriodic(0, 0.0, L);
    g.setPeriodic(1, 0.0, L);
  });
  auto& ps = sim.particles();
  for (std::size_t i = 0; i < ps.fluidCount(); ++i)
    ps.v[i] = VecD<2>(U * std::sin(2 * kPi * ps.x[i][0] / L), 0.0);
  sim.refresh();
  const double rho0 = c.material.density;
  auto energy = [&](double& kin) {
    kin = 0.0;
    double el = 0.0;
    for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
      kin += 0.5 * ps.m[i] * ps.v[i].squaredNorm();
      el += ps.m[i] * sim.eos().elasticEnergy(summation ? std::max(ps.rho[i], rho0) : ps.rho[i]);
    }
    return kin + el;
  };
  double k0 = 0.0;
  const double E0 = energy(k0);
  const double period = L / c0;
  double worst = 0.0, kmin = k0;
  for (int n = 1; n <= 80; ++n) {  // two acoustic periods
    testing::runTo(sim, period * n / 40.0);
    double kin = 0.0;
    worst = std::max(worst, std::abs(energy(kin) - E0) / E0);
    kmin = std::min(kmin, kin);
  }
  kmin_over_E0 = kmin / E0;
  steps = sim.stepCount();
  std::printf(
      "acoustic sloshing (%s): E0 = %.4e J/m, worst drift %.3f %% over %ld steps; kinetic energy fell "
      "to %.0f %% of E0 (the rest was elastic)\n",
      summation ? "summation" : "continuity", E0, 100 * worst, steps, 100 * kmin_over_E0);
  return worst;
}

TEST(Conservation, InviscidAcousticSloshingKeepsEnergy) {
  // Summation density (Eq. 1) is a function of the positions and kick-drift-kick is symplectic, so
  // E stays within O(dt^2). A pressure force with a wrong factor k conserves k e + |v|^2/2 instead and fails.
  double kmin = 0.0;
  long steps = 0;
  EXPECT_LT(acousticSloshingDrift(DensityModel::Summation, kmin, steps), 0.01);
  EXPECT_LT(kmin, 0.8);  // the energy really sloshed into compression
}

TEST(Conservation, InviscidAcousticSloshingKeepsEnergyWithContinuityDensity) {
  // Continuity density advanced like a position in the velocity Verlet step (trapezoid at the drift
  // velocity, ContinuityDensity.h): time-reversible, second order. The old predictor-corrector
  // (rho* = rho_n + dt drho_n for the forces) drifted 57 % here at CFL 0.25.
  double kmin = 0.0;
  long steps = 0;
  EXPECT_LT(acousticSloshingDrift(DensityModel::Continuity, kmin, steps), 0.002);
  EXPECT_LT(kmin, 0.8);
}

}  // namespace
}  // namespace splat
