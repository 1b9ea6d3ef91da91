// The quiescent freeze (physics.freeze_quiescent, physics/phase/EnthalpyPhase.h) is bookkeeping for the
// cost: once the splat has stopped moving, only heat moves, at the thermal step. It must not move the
// solidification time (issue 13, item 5). A small 2D splat: a 20 um YSZ droplet at 3000 K and 10 m/s,
// normal onto a 2800 K substrate (slow freezing, so the splat is at rest long before it is solid), the
// reference case's numerics at dx = 2 um, run to complete solidification with and without the freeze.
#include <gtest/gtest.h>

#include <cstdio>

#include "case/CaseReader.h"
#include "sim/Simulation.h"

namespace splat {
namespace {

struct Solidification {
  double time = 0.0;  ///< s, when the deposit was all solid (the run's end)
  long steps = 0;
  long thermal_steps = 0;  ///< steps governed by the thermal limit (after the freeze)
  bool finished = false;
};

Solidification solidify(bool freeze_quiescent) {
  const std::string root = SPLAT_SOURCE_DIR;
  const Case c = readCase(
      root + "/cases/ysz-2d-45deg.toml",
      {numberOverride("droplet.diameter", 20e-6), numberOverride("droplet.speed", 10.0),
       numberOverride("droplet.impact_angle", 0.0), numberOverride("substrate.temperature", 2800.0),
       numberOverride("substrate.length", 200e-6), numberOverride("numerics.spacing", 2e-6),
       // c0 = 10 V = 100 m/s: the case's tension limit scaled with c0^2 (rho >= 0.995 rho0 as at 800 m/s)
       numberOverride("numerics.cavitation_pressure", 2e7 * (100.0 / 800.0) * (100.0 / 800.0)),
       numberOverride("time.end", 1e-3),
       parseOverride(std::string("physics.freeze_quiescent=") + (freeze_quiescent ? "true" : "false"))});
  auto sim = makeSimulation(c);
  while (!sim->finished() && sim->time() < c.time.end * (1 - 1e-12)) sim->step();
  Solidification s;
  s.time = sim->time();
  s.steps = sim->stepCount();
  s.finished = sim->finished();
  const auto g = sim->dtStatistics().governing;
  s.thermal_steps = g.count("thermal") ? g.at("thermal") : 0;
  std::printf("freeze_quiescent %d: solid at %.2f us after %ld steps (%ld thermal-limited)\n",
              freeze_quiescent, 1e6 * s.time, s.steps, s.thermal_steps);
  return s;
}

TEST(QuiescentFreeze, ConductionOnlyContinuationKeepsTheSolidificationTime) {
  const Solidification full = solidify(false), frozen = solidify(true);
  ASSERT_TRUE(full.finished && frozen.finished);
  // The freeze happened and paid: most of the frozen run is conduction at the thermal step.
  EXPECT_EQ(full.thermal_steps, 0);
  EXPECT_GT(frozen.thermal_steps, 0);
  EXPECT_LT(frozen.steps, full.steps / 2);
  // The same solidification time within 7 %. Measured 2026-12-17: 120.2 us in 12,161 steps without the
  // freeze, 125.9 us in 1,734 steps with it (+4.7 %; 126.0 us at a 4x finer thermal step, so the
  // difference is the freeze, not the step): at the freeze (rms speed < 2 % of V for 2 us, here after
  // about 16 us: 1,690 CFL steps of about 9.5 ns) the splat still creeps outwards and thins, which the full
  // run lets it do.
  EXPECT_NEAR(frozen.time / full.time, 1.0, 0.07);
}

}  // namespace
}  // namespace splat
