// Energy budget over a whole impact (Eq. 12): kinetic + internal + heat taken by the substrate is
// conserved. A coarse 2D YSZ droplet (the reference scene at dx = 3 um) hits the 500 K isothermal
// substrate at 80 m/s, 45 degrees, and spreads while it conducts heat into the substrate.
#include <gtest/gtest.h>

#include <cstdio>

#include "case/CaseReader.h"
#include "sim/Simulation.h"

namespace splat {
namespace {

TEST(EnergyBudget, ImpactConservesKineticInternalAndSubstrateHeat) {
  Case c = readCase(std::string(SPLAT_SOURCE_DIR) + "/cases/ysz-2d-45deg-study-numerics.toml");
  c.numerics.spacing = 3e-6;
  c.physics.surface_tension = SurfaceTensionModel::None;  // its surface energy is not in the budget
  c.physics.freeze_quiescent = false;
  auto sim = makeSimulation(c);
  const Diagnostics d0 = sim->diagnostics();
  double worst = 0.0, worst_ke = 0.0;
  Diagnostics d;
  for (double t = 1e-6; t <= 8e-6 + 1e-12; t += 1e-6) {
    sim->setStepLimit(t);
    while (sim->time() < t * (1 - 1e-12)) sim->step();
    d = sim->diagnostics();
    const double dE = d.total_energy - d0.total_energy;
    worst = std::max(worst, std::abs(dE) / d0.total_energy);
    worst_ke = std::max(worst_ke, std::abs(dE) / d0.kinetic_energy);
  }
  std::printf(
      "energy budget over 8 us: KE %.4g -> %.4g J/m, substrate heat %.4g J/m, solid %.1f %%;\n"
      "  worst |dE|/E0 = %.2e, worst |dE|/KE0 = %.2e (%d steps)\n",
      d0.kinetic_energy, d.kinetic_energy, d.substrate_heat, 100 * d.solid_fraction, worst, worst_ke,
      static_cast<int>(sim->stepCount()));
  EXPECT_GT(d.substrate_heat, 10 * d0.kinetic_energy);  // the droplet did touch and heat the substrate
  // ... and started to freeze, so that released latent heat is in the budget: at least one of the
  // ~316 droplet particles is solid (0.9-1.3 % seen, i.e. 3-4 particles, depending on the thread count).
  EXPECT_GT(d.solid_fraction, 0.003);
  EXPECT_LT(worst, 0.01);
  // Stricter than 1 % of the total: the change measured against the kinetic energy alone.
  EXPECT_LT(worst_ke, 0.02);
}

}  // namespace
}  // namespace splat
