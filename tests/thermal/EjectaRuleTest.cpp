// The ejecta rule (physics.freeze_ejecta, physics/phase/EnthalpyPhase.h) is bookkeeping: it ends the
// run once the droplet has left the box over the substrate, and must not act on the flow. A droplet at
// 89 deg from the normal (cases/smoke-2d.toml, dx = 1.5 um) glides along the substrate at 80 m/s and
// off its end. Until 2026-12-16 the particles the rule froze at the box's edge were walls for the rest:
// the droplet hit them, bounced back at up to 267 m/s and lost half its kinetic energy in 0.25 us
// (reported as a splash). Retired from the neighbour lists, they act on nothing: the droplet glides off
// at 80 m/s, as with the rule off, and the run ends when the last particle has left the box.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "case/CaseReader.h"
#include "sim/Simulation.h"

namespace splat {
namespace {

struct Glide {
  double max_speed = 0.0;   ///< largest fluid speed over the run, m/s
  double ke_at_half = 0.0;  ///< kinetic energy at 0.75 us (before the droplet reaches the end) / initial
  double end = 0.0;         ///< time the run ended, s
  bool finished = false;
};

Glide glide(bool freeze_ejecta) {
  const std::string root = SPLAT_SOURCE_DIR;
  Case c =
      readCase(root + "/cases/smoke-2d.toml",
               {numberOverride("droplet.impact_angle", 89.0), numberOverride("numerics.spacing", 1.5e-6),
                numberOverride("time.end", 3e-6),
                parseOverride(std::string("physics.freeze_ejecta=") + (freeze_ejecta ? "true" : "false"))});
  auto sim = makeSimulation(c);
  Glide g;
  const double ke0 = sim->diagnostics().kinetic_energy;
  for (int k = 1; k <= 60 && !sim->finished(); ++k) {
    const double t = 0.05e-6 * k;
    sim->setStepLimit(t);
    while (sim->time() < t * (1 - 1e-12) && !sim->finished()) sim->step();
    const Diagnostics d = sim->diagnostics();
    g.max_speed = std::max(g.max_speed, d.max_speed);
    if (k == 15) g.ke_at_half = d.kinetic_energy / ke0;
  }
  g.end = sim->time();
  g.finished = sim->finished();
  std::printf("freeze_ejecta %d: max speed %.1f m/s, KE(0.75 us)/KE0 %.4f, ended at %.3f us (finished %d)\n",
              freeze_ejecta, g.max_speed, g.ke_at_half, 1e6 * g.end, g.finished);
  return g;
}

TEST(EjectaRule, FrozenEjectaDoNotActOnTheFlow) {
  const Glide with = glide(true), without = glide(false);
  // Without the rule the droplet glides on at its speed (surface tension and viscosity keep it
  // within a few per cent); with it, the same: no particle faster than the droplet (old: 267 m/s).
  EXPECT_LT(without.max_speed, 1.05 * 80.0);
  EXPECT_LT(with.max_speed, 1.05 * 80.0);
  EXPECT_NEAR(with.ke_at_half, without.ke_at_half, 1e-3);  // before the end: no rule has acted
  // The rule's purpose: the run ends once the droplet has left the box, instead of at time.end.
  EXPECT_TRUE(with.finished);
  EXPECT_LT(with.end, 2e-6);
}

}  // namespace
}  // namespace splat
