// A still water column under gravity in a wall box (Adami walls, continuity + delta-SPH) stays at
// rest and keeps the hydrostatic pressure p = rho0 g (H - z). Fails if gravity, the pressure term or
// the wall pressure extrapolation (Adami Eq. 27, its g . x term) has a wrong sign or factor.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "PhysicsScenes.h"
#include "kernel/WendlandC2.h"

namespace splat {
namespace {

TEST(Hydrostatic, StillWaterColumnStaysAtRestWithHydrostaticPressure) {
  const double H = 0.1, Wd = 0.1, dx = H / 25, g = 9.81, rho0 = 1000.0;
  Case c = testing::hydroCase(2, dx, rho0, 0.0);
  c.numerics.kernel = KernelType::WendlandC2;
  c.numerics.density = DensityModel::Continuity;
  c.numerics.density_diffusion = 0.1;
  c.numerics.viscosity = ViscosityModel::None;
  c.numerics.artificial_viscosity_alpha = 0.02;
  c.physics.gravity = {0.0, 0.0, -g};
  WendlandC2<2> k(c.smoothingLength());
  SceneBuilder<2> b(dx, rho0, 0.0, {}, k.support());
  b.addFluidBox(VecD<2>(0, 0), VecD<2>(Wd, H), VecD<2>::Zero(), 300.0);
  b.addWallBox(VecD<2>(0, 0), VecD<2>(Wd, 1.2 * H), true, wallLayers(k.support(), dx), 300.0);
  SphSolver<2, WendlandC2<2>> sim(c, b.build());
  auto& ps = sim.particles();
  // Start from the hydrostatic density (inverse Tait EOS), so that only discretisation errors move it.
  for (std::size_t i = 0; i < ps.fluidCount(); ++i)
    ps.rho[i] = sim.eos().density(rho0 * g * (H - ps.x[i][1]));
  sim.refresh();
  const double vref = std::sqrt(g * H);
  double vmax = 0.0, vlate = 0.0;  // over the run, and over its second half (after the start transient)
  const double t_end = 1.0;        // ~10 sqrt(H/g) and ~140 acoustic crossings H/c0
  sim.setStepLimit(t_end);
  while (sim.time() < t_end * (1 - 1e-12)) {
    sim.step();
    for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
      vmax = std::max(vmax, ps.v[i].norm());
      if (sim.time() > 0.5 * t_end) vlate = std::max(vlate, ps.v[i].norm());
    }
  }
  // Pressure against rho0 g (H - z): relative error of the bottom rows and rms over the column.
  double e2 = 0.0, r2 = 0.0, pb = 0.0, pb_exact = 0.0, zmax = 0.0;
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) zmax = std::max(zmax, ps.x[i][1]);
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    const double exact = rho0 * g * (H - ps.x[i][1]);
    e2 += std::pow(ps.p[i] - exact, 2);
    r2 += exact * exact;
    if (ps.x[i][1] < 2 * dx) {
      pb += ps.p[i];
      pb_exact += exact;
    }
  }
  const double rms = std::sqrt(e2 / r2), bottom = pb / pb_exact - 1.0;
  std::printf(
      "still column: max |v| = %.2e sqrt(gH) over the run, %.2e sqrt(gH) in its second half; pressure rms "
      "error %.2f %%, bottom rows "
      "%+.2f %%; top particle at z = %.4f m (H - dx/2 = %.4f); %ld steps\n",
      vmax / vref, vlate / vref, 100 * rms, 100 * bottom, zmax, H - 0.5 * dx, sim.stepCount());
  EXPECT_LT(vmax, 0.05 * vref);
  EXPECT_LT(vlate, 0.02 * vref);
  EXPECT_LT(rms, 0.05);
  EXPECT_LT(std::abs(bottom), 0.05);
  EXPECT_NEAR(zmax, H - 0.5 * dx, 0.5 * dx);
}

}  // namespace
}  // namespace splat
