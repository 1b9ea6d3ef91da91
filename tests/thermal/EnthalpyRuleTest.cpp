// The enthalpy phase rule (Eq. 13 with two specific heats): exact round trips and latent heat.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/phase/EnthalpyRule.h"

namespace splat {
namespace {

const Material ysz;  // Table 1 defaults

TEST(EnthalpyRule, RoundTripEnergyStateEnergyIsExact) {
  const EnthalpyRule rule = EnthalpyRule::of(ysz);
  const double us = rule.solidusEnergy(), ul = rule.liquidusEnergy();
  for (int k = 0; k <= 4000; ++k) {
    const double u = 0.5 * us + (ul + 0.5 * us - 0.5 * us) * k / 4000.0;  // solid, mushy and liquid
    const ThermalState s = rule.state(u);
    const double back = rule.energy(s.temperature, s.liquid_fraction);
    EXPECT_NEAR(back, u, 4e-16 * u) << "u = " << u;
  }
  // and (T, f) -> u -> (T, f) in each phase
  for (double T : {300.0, 2000.0, 2949.0, 2951.0, 3500.0}) {
    const ThermalState s = rule.state(rule.energyAt(T));
    EXPECT_NEAR(s.temperature, T, 1e-12 * T);
  }
  for (double f : {0.0, 0.25, 0.5, 1.0}) {
    const ThermalState s = rule.state(rule.energy(ysz.melting_temperature, f));
    EXPECT_DOUBLE_EQ(s.temperature, ysz.melting_temperature);
    EXPECT_NEAR(s.liquid_fraction, f, 1e-12);
  }
}

TEST(EnthalpyRule, PhasesFollowEq13WithTwoSpecificHeats) {
  const EnthalpyRule rule = EnthalpyRule::of(ysz);
  EXPECT_DOUBLE_EQ(rule.solidusEnergy(), 580.0 * 2950.0);
  EXPECT_DOUBLE_EQ(rule.liquidusEnergy(), 580.0 * 2950.0 + 7.07e5);
  EXPECT_EQ(rule.state(580.0 * 2900.0).phase, Phase::Solid);
  EXPECT_EQ(rule.state(580.0 * 2950.0 + 1.0).phase, Phase::Mushy);
  EXPECT_EQ(rule.state(580.0 * 2950.0 + 7.07e5 + 1.0).phase, Phase::Liquid);
  // liquid branch uses c_l, not c_s: 3000 K liquid = c_s T_m + L + c_l 50
  EXPECT_DOUBLE_EQ(rule.energyAt(3000.0), 580.0 * 2950.0 + 7.07e5 + 713.0 * 50.0);
  EXPECT_NEAR(rule.temperature(rule.liquidusEnergy() + 713.0 * 10.0), 2960.0, 1e-9);
  EXPECT_NEAR(rule.temperature(580.0 * 1000.0), 1000.0, 1e-9);
  // no phase change: u = c_l T everywhere
  const EnthalpyRule single = EnthalpyRule::of(ysz, false);
  EXPECT_DOUBLE_EQ(single.energyAt(1000.0), 713.0e3);
  EXPECT_EQ(single.state(1.0).phase, Phase::Liquid);
}

// A particle cooled at a constant rate q through T_m: the heat removed between T_m + dT (liquid)
// and T_m - dT (solid) is exactly L + (c_l + c_s) dT, and the temperature stays at T_m for exactly
// L/q (the plateau), with f falling linearly from 1 to 0.
TEST(EnthalpyRule, ParticleCooledThroughMeltingReleasesExactlyL) {
  const EnthalpyRule rule = EnthalpyRule::of(ysz);
  const double dT = 20.0, q = 1.0e9;  // W/kg
  const double u0 = rule.energyAt(ysz.melting_temperature + dT);
  const double u1 = rule.energyAt(ysz.melting_temperature - dT);
  EXPECT_NEAR(u0 - u1, ysz.latent_heat + (713.0 + 580.0) * dT, 1e-9);
  // explicit cooling with a step that does not divide the plateau evenly
  const double dt = 1.0e-6 / 7.0;
  double u = u0, t = 0.0, plateau = 0.0, f_prev = 1.0;
  bool monotone = true;
  while (rule.temperature(u) > ysz.melting_temperature - dT) {
    const ThermalState s = rule.state(u);
    if (s.phase == Phase::Mushy) plateau += dt;
    if (s.liquid_fraction > f_prev + 1e-15) monotone = false;
    f_prev = s.liquid_fraction;
    u -= q * dt;
    t += dt;
  }
  EXPECT_TRUE(monotone);
  EXPECT_NEAR(plateau, ysz.latent_heat / q, 2 * dt);
  EXPECT_NEAR(q * t, u0 - rule.energyAt(rule.temperature(u)) + 0.0 * t, q * dt);  // energy removed = u0 - u
}

TEST(EnthalpyRule, ConductivityRampsLinearlyWithLiquidFraction) {
  EXPECT_DOUBLE_EQ(conductivityAt(ysz, 0.0), 2.0);
  EXPECT_DOUBLE_EQ(conductivityAt(ysz, 1.0), 2.32);
  EXPECT_DOUBLE_EQ(conductivityAt(ysz, 0.5), 2.16);
}

}  // namespace
}  // namespace splat
