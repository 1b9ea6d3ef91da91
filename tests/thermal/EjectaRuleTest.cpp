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
#include "kernel/WendlandC2.h"
#include "scene/SceneBuilder.h"
#include "scene/SubstrateSlab.h"
#include "sim/Simulation.h"
#include "sim/SphSolver.h"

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

/// A puddle at rest on the substrate and a small drop in flight above it at `drop_speed` along x; the
/// reference case's material and numerics at dx = 2.5 um on a 150 um substrate, its droplet speed (80 m/s)
/// setting the quiescent speed (1.6 m/s).
struct PuddleAndDrop {
  bool frozen = false;   ///< the quiescent freeze has happened
  int drop_ejected = 0;  ///< drop particles marked Ejected
  int puddle_ejected = 0;
  int drop_particles = 0;
};

constexpr std::int64_t kPuddleParticles = 72;  // 24 x 3 at dx = 2.5 um

PuddleAndDrop puddleAndDrop(double drop_speed, double drop_bottom) {
  const std::string root = SPLAT_SOURCE_DIR;
  const Case c = readCase(root + "/cases/ysz-2d-45deg.toml", {numberOverride("numerics.spacing", 2.5e-6),
                                                              numberOverride("substrate.length", 150e-6)});
  const double dx = c.numerics.spacing;
  const WendlandC2<2> k(c.smoothingLength());
  SceneBuilder<2> b(dx, c.material.density, c.material.viscosity, {}, k.support());
  b.addFluidBox(VecD<2>(-30e-6, 0.0), VecD<2>(30e-6, 7.5e-6), VecD<2>::Zero(), 3000.0);  // 72 particles
  b.addDroplet(VecD<2>(-40e-6, 0.0), drop_bottom, 10e-6, Lattice::Square, VecD<2>(drop_speed, 0.0), 3000.0);
  const SubstrateSlab<2> slab = substrateSlab<2>(c, k.support());
  b.addSubstrate(VecD<2>(-0.5 * c.substrate.length, 0.0), VecD<2>(0.5 * c.substrate.length, 0.0), slab.layers,
                 c.substrate.temperature);
  Scene<2> scene = b.build();
  scene.slab = slab;
  SphSolver<2, WendlandC2<2>> sim(c, std::move(scene));
  const auto& ps = sim.particles();
  sim.setStepLimit(6e-6);  // the drop needs ~14 us to leave the 150 um box at 8 m/s
  while (sim.time() < 6e-6 * (1 - 1e-12) && !sim.finished()) sim.step();
  PuddleAndDrop r;
  const auto& ej = ps.fields.values(ps.fields.find("Ejected"));
  r.frozen = true;
  double zmax_puddle = 0.0;
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    r.frozen = r.frozen && ps.frozen[i];
    const bool drop = ps.id[i] >= kPuddleParticles;  // the builder numbers the puddle first
    if (!drop) zmax_puddle = std::max(zmax_puddle, ps.x[i][1]);
    r.drop_particles += drop;
    (drop ? r.drop_ejected : r.puddle_ejected) += ej[i] != 0.0;
  }
  std::printf(
      "drop at %.0f m/s from z = %.1f um: frozen %d at %.2f us, drop %d particles, %d ejected; puddle %d "
      "ejected, top %.1f um\n",
      drop_speed, 1e6 * drop_bottom, r.frozen, 1e6 * sim.time(), r.drop_particles, r.drop_ejected,
      r.puddle_ejected, 1e6 * zmax_puddle);
  return r;
}

TEST(EjectaRule, ADropInFlightDoesNotHoldTheQuiescentFreezeOpen) {
  // The drop alone keeps the rms speed of the unfrozen particles at ~3 m/s, above the quiescent 1.6 m/s;
  // it has no chain of neighbours to the substrate, so it does not count: the puddle freezes after its
  // 2 us of quiescence, and the drop is marked Ejected at the freeze (it could never cool or stop).
  const PuddleAndDrop flying = puddleAndDrop(8.0, 25e-6);
  EXPECT_TRUE(flying.frozen);
  EXPECT_GT(flying.drop_particles, 5);
  EXPECT_EQ(flying.drop_ejected, flying.drop_particles);
  EXPECT_EQ(flying.puddle_ejected, 0);
  // The same drop resting in the puddle's reach is part of the deposit: it holds the freeze open while it
  // moves.
  const PuddleAndDrop touching = puddleAndDrop(8.0, 7.5e-6);
  EXPECT_FALSE(touching.frozen);
  EXPECT_EQ(touching.puddle_ejected + touching.drop_ejected, 0);
}

}  // namespace
}  // namespace splat
