// The quiescent freeze (physics.freeze_quiescent, physics/phase/EnthalpyPhase.h) is bookkeeping for the
// cost: once the splat has stopped moving, only heat moves, at the thermal step. It must not move the
// solidification time (issue 13, item 5). A small 2D splat: a 20 um YSZ droplet at 3000 K and 10 m/s,
// normal onto a 2800 K substrate (slow freezing, so the splat is at rest long before it is solid), the
// reference case's numerics at dx = 1 um (314 particles), run to complete solidification with and
// without the freeze. At dx = 2 um (80 particles) the full run's end is that of its last 2-6 liquid
// particles, which a detail of the wall pressure beside frozen particles moved by 10 % (104.8 against
// 116.5 us, 2026-12-18: the frozen particles' pressure extrapolated before or after the walls'); at 1 um
// the same change moves it by 0.1 %.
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
       numberOverride("substrate.length", 200e-6), numberOverride("numerics.spacing", 1e-6),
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
  // The same solidification time within 5 %. Measured 2026-12-18 (this test, two threads): 183.9 us in
  // 36,964 steps without the freeze, 180.0 us in 3,636 steps with it (270 thermal-limited): -2.1 %.
  // (`splatsph run` on one thread: 181.0 and 178.0 us; the code before that day: 181.2 and 178.0 us.) At the
  // freeze (rms speed < 2 % of V for 2 us) the splat still creeps at up to ~0.3 m/s, which the full run lets
  // it do.
  EXPECT_NEAR(frozen.time / full.time, 1.0, 0.05);
}

}  // namespace
}  // namespace splat
