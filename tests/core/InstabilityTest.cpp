// Blow-up detection (StabilityGuard): a run with dt far above the CFL limit stops with the step, the
// particle and the quantity; a particle faster than 2 c0, one with a NaN density and one below the
// substrate are each named; a particle at 1.5 c0 is not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "case/CaseReader.h"
#include "kernel/WendlandC2.h"
#include "sim/SphSolver.h"

namespace splat {
namespace {

using Solver2 = SphSolver<2, WendlandC2<2>>;

Case smokeCase(const std::vector<KeyOverride>& extra = {}) {
  std::vector<KeyOverride> o = {parseOverride("physics.heat=none"), parseOverride("physics.phase=none")};
  o.insert(o.end(), extra.begin(), extra.end());
  return readCase(std::string(SPLAT_SOURCE_DIR) + "/cases/smoke-2d.toml", o);
}

TEST(Instability, FixedDtAboveCflStopsWithStepParticleAndQuantity) {
  // The same overrides as the e2e test (tests/e2e/CliTest.cpp), with the case's own thermal models.
  Case c = readCase(std::string(SPLAT_SOURCE_DIR) + "/cases/smoke-2d.toml",
                    {parseOverride("time.mode=fixed"), parseOverride("time.dt=5e-9"),
                     parseOverride("time.end=2e-6"), parseOverride("time.output_interval=5e-8")});
  auto sim = makeSimulation(c);
  const long cfl_steps = std::lround(2e-6 / 5e-9);
  try {
    while (sim->time() < 2e-6 * (1 - 1e-12)) sim->step();
    FAIL() << "no instability detected in " << sim->stepCount() << " steps";
  } catch (const InstabilityError& e) {
    std::printf("%s\n", e.what());
    EXPECT_GT(e.step(), 0);
    EXPECT_LT(e.step(), cfl_steps);
    EXPECT_GE(e.particle(), 0);
    EXPECT_FALSE(e.quantity().empty());
    EXPECT_NE(std::string(e.what()).find("unstable at step"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("reduce dt"), std::string::npos);
  }
}

TEST(Instability, AdaptiveDtRunsTheSmokeCaseWithoutAlarm) {
  Case c = smokeCase({parseOverride("time.end=3e-7")});
  Solver2 sim(c);
  while (sim.time() < 3e-7 * (1 - 1e-12)) sim.step();
  EXPECT_GT(sim.stepCount(), 10);
}

TEST(Instability, SpeedAboveTwiceSoundSpeedIsNamed) {
  Case c = smokeCase();
  Solver2 sim(c);
  auto& ps = sim.particles();
  const double c0 = sim.eos().soundSpeed();
  ps.v[5] = VecD<2>(1.5 * c0, 0.0);  // Ma 1.5: tolerated
  EXPECT_NO_THROW(sim.refresh());
  ps.v[5] = VecD<2>(0.0, -2.1 * c0);
  try {
    sim.refresh();
    FAIL() << "2.1 c0 not detected";
  } catch (const InstabilityError& e) {
    EXPECT_EQ(e.particle(), ps.id[5]);
    EXPECT_EQ(e.quantity(), "velocity");
    EXPECT_NE(std::string(e.what()).find("c0"), std::string::npos) << e.what();
  }
}

TEST(Instability, NonFiniteDensityAndPositionAreNamed) {
  Case c = smokeCase({parseOverride("numerics.density=continuity")});
  Solver2 sim(c);
  auto& ps = sim.particles();
  ps.rho[7] = std::numeric_limits<double>::quiet_NaN();
  try {
    sim.refresh();
    FAIL() << "NaN density not detected";
  } catch (const InstabilityError& e) {
    EXPECT_EQ(e.particle(), ps.id[7]);
    EXPECT_EQ(e.quantity(), "density");
  }
  ps.rho[7] = c.material.density;
  ps.x[3][0] = std::numeric_limits<double>::infinity();
  try {
    sim.refresh();
    FAIL() << "infinite position not detected";
  } catch (const InstabilityError& e) {
    EXPECT_EQ(e.particle(), ps.id[3]);
    EXPECT_EQ(e.quantity(), "position");
  }
}

TEST(Instability, ParticleBelowTheSubstrateIsNamed) {
  Case c = smokeCase();
  Solver2 sim(c);
  auto& ps = sim.particles();
  double depth = 0.0;  // the wall's lowest particle centre
  for (std::size_t w = ps.fluidCount(); w < ps.size(); ++w) depth = std::max(depth, -ps.x[w][1]);
  ps.x[2] = VecD<2>(0.0, -depth - c.numerics.spacing);
  try {
    sim.refresh();
    FAIL() << "particle below the substrate not detected";
  } catch (const InstabilityError& e) {
    EXPECT_EQ(e.particle(), ps.id[2]);
    EXPECT_EQ(e.quantity(), "position");
    EXPECT_NE(std::string(e.what()).find("substrate"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace splat
