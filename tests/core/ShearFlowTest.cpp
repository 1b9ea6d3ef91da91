// Poiseuille and Couette start-up between plates against the series solutions of Morris, Fox &
// Zhu (1997), Eqs. 20-21, for both viscosity models (the study's stress Eq. 3, and Morris).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "PhysicsScenes.h"
#include "kernel/WendlandC2.h"

namespace splat {
namespace {

using testing::channelScene;
using testing::hydroCase;
using testing::runTo;

constexpr double kL = 1e-3;      // plate distance, m
constexpr double kNu = 1e-6;     // m^2/s
constexpr double kF = 1e-4;      // body force, m/s^2
constexpr double kV0 = 1.25e-5;  // top plate speed (Couette) = Poiseuille centre speed F L^2/(8 nu)

double poiseuille(double z, double t) {
  double v = kF / (2 * kNu) * z * (kL - z);
  for (int n = 0; n < 200; ++n) {
    const double k = 2 * n + 1;
    v -= 4 * kF * kL * kL / (kNu * std::pow(kPi, 3) * k * k * k) * std::sin(kPi * z * k / kL) *
         std::exp(-k * k * kPi * kPi * kNu * t / (kL * kL));
  }
  return v;
}

double couette(double z, double t) {
  double v = kV0 * z / kL;
  for (int n = 1; n < 400; ++n)
    v += 2 * kV0 / (n * kPi) * (n % 2 ? -1.0 : 1.0) * std::sin(n * kPi * z / kL) *
         std::exp(-kNu * n * n * kPi * kPi * t / (kL * kL));
  return v;
}

struct ShearCase {
  ViscosityModel viscosity;
  bool couette;
  const char* name;
  double tolerance;  ///< L2 bound
};

// 5 % for both models (docs/validation.md). A wrong viscosity factor of 2 gives ~50 %; the old wall closure
// of the stress model (tau_wall = tau_i) drove a 2dx zig-zag that Eq. 3 cannot damp: 13.4 %.
constexpr double kMorrisTolerance = 0.05;
constexpr double kStressTolerance = 0.05;

class ShearFlow : public ::testing::TestWithParam<ShearCase> {};

TEST_P(ShearFlow, StartUpMatchesSeriesSolution) {
  const ShearCase sc = GetParam();
  const double dx = kL / 20;
  Case c = hydroCase(2, dx, 1000.0, kNu * 1000.0);
  c.numerics.viscosity = sc.viscosity;
  c.numerics.kernel = KernelType::WendlandC2;
  c.numerics.smoothing_ratio = 1.5;  // h/dx = 1.3 under-resolves the Laplacian: Morris +5.4 % in the bulk
  c.numerics.sound_speed = 0.02;     // Ma ~ 1e-3; CFL and viscous limits comparable
  c.numerics.reorder_interval = 20;
  if (!sc.couette) c.physics.gravity = {kF, 0.0, 0.0};
  WendlandC2<2> k(c.smoothingLength());
  const double length = 10 * dx;
  auto scene = channelScene<2>(c, k, kL, length, sc.couette ? kV0 : 0.0);
  SphSolver<2, WendlandC2<2>> sim(c, std::move(scene),
                                  [&](CellGrid<2>& g) { g.setPeriodic(0, 0.0, length); });
  const auto& ps = sim.particles();
  for (double t : {0.05, 0.2, 1.0}) {
    runTo(sim, t);
    double e2 = 0.0, r2 = 0.0, vz = 0.0;
    for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
      const double z = ps.x[i][1];
      const double exact = sc.couette ? couette(z, t) : poiseuille(z, t);
      e2 += std::pow(ps.v[i][0] - exact, 2);
      r2 += exact * exact;
      vz = std::max(vz, std::abs(ps.v[i][1]));
    }
    const double l2 = std::sqrt(e2 / r2);
    std::printf("%s t = %.2f s: L2 error %.2f %%, max |v_z| / V0 = %.1e (%ld steps)\n", sc.name, t, 100 * l2,
                vz / kV0, sim.stepCount());
    EXPECT_LT(l2, sc.tolerance) << sc.name << " t = " << t;
    EXPECT_LT(vz, 0.05 * kV0);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Viscosity, ShearFlow,
    ::testing::Values(ShearCase{ViscosityModel::NewtonianStress, false, "PoiseuilleStress", kStressTolerance},
                      ShearCase{ViscosityModel::Morris, false, "PoiseuilleMorris", kMorrisTolerance},
                      ShearCase{ViscosityModel::NewtonianStress, true, "CouetteStress", kStressTolerance},
                      ShearCase{ViscosityModel::Morris, true, "CouetteMorris", kMorrisTolerance}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace splat
