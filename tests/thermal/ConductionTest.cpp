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

}  // namespace
}  // namespace splat::thermal
