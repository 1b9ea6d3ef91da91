// Two-slab conduction against the erf solution (docs/validation.md): Cleary-Monaghan conduction with the
// harmonic mean of k, between two fluid slabs and between a fluid slab and a conducting substrate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ThermalScenes.h"

namespace splat::thermal {
namespace {

constexpr double kT1 = 1000.0, kT2 = 500.0, kHeight = 45e-6;

/// Max |T - T_exact| / |T1 - T2| over the particles (fluid and conducting wall) at time kTime.
double slabError(double dx, bool substrate, double kTime, double* substrate_heat = nullptr,
                 double* fluid_loss = nullptr) {
  Case c = heatOnlyCase(dx);
  const double W = 8 * dx;
  FluidBox top;
  top.min = {-0.5 * W, 0, 0};
  top.max = {0.5 * W, 0, kHeight};
  top.temperature = kT2;
  c.fluid_boxes.push_back(top);
  TwoSlabs exact{kT1, 0, 0, kT2, 0, 0};
  const Material& m = c.material;
  exact.e2 = std::sqrt(m.conductivity_liquid * m.density * m.specific_heat_liquid);
  exact.a2 = m.diffusivityLiquid();
  if (substrate) {  // a glass-like conducting substrate below: k, rho c and e differ from YSZ's
    c.substrate.enabled = true;
    c.substrate.thermal = SubstrateThermal::Conducting;
    c.substrate.temperature = kT1;
    c.substrate.length = W;
    c.substrate.thickness = kHeight;
    c.substrate.density = 2500;
    c.substrate.specific_heat = 800;
    c.substrate.conductivity = 1.0;
    exact.e1 = std::sqrt(1.0 * 2500 * 800);
    exact.a1 = 1.0 / (2500 * 800);
  } else {
    FluidBox bottom = top;
    bottom.min = {-0.5 * W, 0, -kHeight};
    bottom.max = {0.5 * W, 0, 0};
    bottom.temperature = kT1;
    c.fluid_boxes.push_back(bottom);
    exact.e1 = exact.e2;
    exact.a1 = exact.a2;
  }
  auto sim = frozenColumn(c, W);
  const double U0 = sim->diagnostics().internal_energy;
  runTo(*sim, kTime);
  const auto& ps = sim->particles();
  const auto& T = ps.fields.values(ps.fields.find("Temperature"));
  double worst = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double z = ps.x[i][1];
    if (std::abs(z) > kHeight - 6 * dx) continue;  // away from the free / adiabatic ends
    worst = std::max(worst, std::abs(T[i] - exact.at(z, kTime)) / (kT1 - kT2));
  }
  const Diagnostics d = sim->diagnostics();
  if (substrate_heat) *substrate_heat = d.substrate_heat;
  if (fluid_loss) *fluid_loss = U0 - d.internal_energy;
  return worst;
}

// At t = 10 us the diffusion length sqrt(alpha t) is only 1.6 dx at the default dx = 1.5 um: the
// regime where the discretisation shows. (At 100 us the error is 0.02 % and no longer falls with dx:
// the cubic spline's lattice error at fixed h/dx is a fixed fraction of alpha.)
// Three resolutions (issue 13, item 3): the observed order log2(e(2dx)/e(dx)) of each halving.
TEST(Conduction, TwoSlabsFollowErfSolutionAndConvergeLinearly) {
  const double e0 = slabError(3e-6, false, 10e-6);
  const double e1 = slabError(1.5e-6, false, 10e-6);
  const double e2 = slabError(0.75e-6, false, 10e-6);
  const double e100 = slabError(1.5e-6, false, 100e-6);
  std::printf(
      "two slabs: max error at 10 us %.3f %% (dx = 3 um), %.3f %% (1.5 um), %.3f %% (0.75 um); observed "
      "order %.2f, %.2f; at 100 us %.3f %%\n",
      100 * e0, 100 * e1, 100 * e2, std::log2(e0 / e1), std::log2(e1 / e2), 100 * e100);
  EXPECT_LT(e100, 0.02);
  EXPECT_LT(e1, 0.02);
  EXPECT_GE(e0 / e1, 2.0);
  EXPECT_GE(e1 / e2, 2.0);
}

TEST(Conduction, SlabOnConductingSubstrateUsesHarmonicMeanAndConservesHeat) {
  double Q = 0, loss = 0;
  const double e0 = slabError(3e-6, true, 10e-6);
  const double e1 = slabError(1.5e-6, true, 10e-6, &Q, &loss);
  const double e2 = slabError(0.75e-6, true, 10e-6);
  std::printf(
      "slab on substrate: max error at 10 us %.3f %% (3 um), %.3f %% (1.5 um), %.3f %% (0.75 um); observed "
      "order %.2f, %.2f\n",
      100 * e0, 100 * e1, 100 * e2, std::log2(e0 / e1), std::log2(e1 / e2));
  EXPECT_LT(e1, 0.02);
  EXPECT_GE(e0 / e1, 2.0);
  EXPECT_GE(e1 / e2, 2.0);
  // the heat the fluid gained is what the substrate lost (Q < 0: heat flowed out of the substrate)
  EXPECT_GT(-loss, 0.0);
  EXPECT_NEAR(Q, loss, 1e-9 * std::abs(loss));
}

// numerics.skip_idle on a conducting substrate: a wall particle whose neighbours are all walls at its
// own temperature is not updated (EnergyEquation::quiet). Its rate would be exactly 0, so the run is
// the same bit for bit; here a hot block at rest on a 240 um substrate, where after 5 us most of the
// substrate has not been reached (its T has not moved by one rounding unit).
TEST(Conduction, QuietSubstrateParticlesAreSkippedWithoutChangingTheResult) {
  const double dx = 1.5e-6;
  auto run = [&](bool skip, long* steps) {
    Case c = heatOnlyCase(dx);
    FluidBox hot;
    hot.min = {-6e-6, 0, 0};
    hot.max = {6e-6, 0, 6e-6};
    hot.temperature = 3000.0;
    c.fluid_boxes.push_back(hot);
    c.substrate.enabled = true;
    c.substrate.thermal = SubstrateThermal::Conducting;
    c.substrate.temperature = 500.0;
    c.substrate.length = 240e-6;
    c.substrate.thickness = 15e-6;
    c.numerics.skip_idle = skip;
    const CubicSpline<2> k(c.smoothingLength());
    Scene<2> scene = buildScene<2>(
        c, [&](double r) { return k.W(r); }, k.support());
    for (std::size_t i = 0; i < scene.particles.fluidCount(); ++i) scene.particles.frozen[i] = 1;
    Solver2 sim(c, std::move(scene));
    runTo(sim, 5e-6);
    *steps = sim.stepCount();
    const auto& ps = sim.particles();
    return std::make_pair(ps.fields.values(ps.fields.find("Temperature")), ps.fluidCount());
  };
  long steps_skip = 0, steps_full = 0;
  const auto [a, nf] = run(true, &steps_skip);
  const auto b = run(false, &steps_full).first;
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(steps_skip, steps_full);
  std::size_t same = 0, walls = a.size() - nf, warmed = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    same += a[i] == b[i];
    if (i >= nf) warmed += a[i] != a[nf] || a[i] != 500.0;
  }
  std::printf(
      "quiet substrate: %zu of %zu wall particles warmed after %ld steps; %zu of %zu temperatures equal\n",
      warmed, walls, steps_skip, same, a.size());
  EXPECT_EQ(same, a.size()) << "the skipped walls' rate is exactly 0: the run must not change";
  EXPECT_GT(warmed, 20u) << "the heat must have entered the substrate";
  EXPECT_LT(warmed, walls / 2) << "most of the substrate must still be quiet, or nothing was skipped";
}

}  // namespace
}  // namespace splat::thermal
