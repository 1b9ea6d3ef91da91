// Freezing at the contact, below one particle spacing (issue 11, deliverable 4; docs/validation.md,
// "Freezing at the contact"): a YSZ liquid layer at 3000 K sliding at 40 m/s over a no-slip 500 K
// isothermal substrate at the reference resolution dx = 1.5 um, with the coherent-film numerics
// (CoherentNumerics.h: Wendland C2 at h = 2 dx). Periodic along x, 20 um deep. The Neumann front
// s = 2 lambda sqrt(alpha_s t) is 1.20, 2.07, 3.79 um at 1, 3, 10 us: 0.8, 1.4 and 2.5 spacings. The
// frozen thickness is the solid volume per wall length: sum (1 - f) V / W over the particles plus the
// frozen skin on the substrate (physics/phase/FrozenSkin.h).
// Both contact-freezing closures must follow it within 10 %, and close the energy budget (|E - E0| below
// 1 % of the heat the substrate took). The skin must also keep the solid where it formed: the moving
// solid, sum (1 - f) m |v| / (solid mass x U), below 0.1 at every sample; the particle closure carries
// its solid along (above 0.3 at 1 us, the front inside the first row), as the impact's lamella tip does
// (docs/physics-models.md, "Freezing at the contact").
// Measured (one thread, 2026-12-16), frozen thickness vs Neumann at 1/3/10 us: particle -3.2/-2.9/-1.3 %,
// skin (anchored at a particle's worth of solid, the default) +1.5/-1.7/-0.1 %; moving solid particle
// 0.59/0.14/0.07, skin 0.060/0.002/0.007 (at half a particle: -1.2/-2.2/-0.8 %, 0.000/0.001/0.006); energy
// 1.0-1.4e-3 of the substrate heat. 18 s each.
// The DISABLED_ survey adds the study's cubic spline at h = dx on a column at rest (+25 % at 1 us: the
// first row freezes whole) and the Wendland column at rest.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../core/CoherentNumerics.h"
#include "../core/KernelDispatch.h"
#include "ThermalScenes.h"
#include "physics/phase/EnthalpyRule.h"

namespace splat::thermal {
namespace {

constexpr double kDx = 1.5e-6, kHeight = 20e-6, kTwall = 500.0, kTliquid = 3000.0, kSpeed = 40.0;
constexpr double kWidth = 12 * kDx;  // three kernel supports at h = 2 dx

struct FrontRun {
  double s[3] = {0, 0, 0};       ///< frozen thickness at 1, 3, 10 us, m
  double exact[3] = {0, 0, 0};   ///< Neumann front, m
  double moving[3] = {0, 0, 0};  ///< solid mass flux / (solid mass x kSpeed)
  double budget = 0.0;           ///< worst |E - E0| / substrate heat
  double frozen_p = 0.0;         ///< worst max|p| of the frozen particles / max|p| of the moving ones
};

/// A liquid box [x0, x1] x [0, height] at kTliquid moving at `speed` along x, on an isothermal kTwall
/// substrate of `length`.
void addLiquidOnColdWall(Case& c, double x0, double x1, double height, double speed, double length) {
  FluidBox box;
  box.min = {x0, 0, 0};
  box.max = {x1, 0, height};
  box.temperature = kTliquid;
  box.velocity = {speed, 0, 0};
  c.fluid_boxes.push_back(box);
  c.substrate.enabled = true;
  c.substrate.thermal = SubstrateThermal::Isothermal;
  c.substrate.temperature = kTwall;
  c.substrate.length = length;
}

FrontRun frontRun(Case c, bool hold, double speed, int samples = 3) {
  addLiquidOnColdWall(c, -0.5 * kWidth, 0.5 * kWidth, kHeight, speed, kWidth);
  const Neumann exact{c.material, kTwall, kTliquid};
  return splat::testing::withCaseKernel<2>(c, [&](auto k) {
    using K = decltype(k);
    Scene<2> s = buildScene<2>(
        c, [&](double r) { return k.W(r); }, k.support());
    if (hold)
      for (std::size_t i = 0; i < s.particles.fluidCount(); ++i) s.particles.frozen[i] = 1;
    SphSolver<2, K> sim(c, std::move(s),
                        [&](CellGrid<2>& g) { g.setPeriodic(0, -0.5 * kWidth, 0.5 * kWidth); });
    const auto& ps = sim.particles();
    const double E0 = sim.diagnostics().total_energy;
    FrontRun r;
    const double times[3] = {1e-6, 3e-6, 10e-6};
    for (int n = 0; n < samples; ++n) {
      runTo(sim, times[n]);
      const auto& f = ps.fields.values(ps.fields.find("LiquidFraction"));
      double solid = 0.0, solid_mass = 0.0, flux = 0.0;
      for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
        solid += (1.0 - f[i]) * ps.m[i] / c.material.density;
        solid_mass += (1.0 - f[i]) * ps.m[i];
        flux += (1.0 - f[i]) * ps.m[i] * ps.v[i].norm();
      }
      const int skin = ps.fields.find("FrozenSkin");
      if (skin >= 0)
        for (std::size_t j = ps.fluidCount(); j < ps.size(); ++j) {
          solid += ps.fields.values(skin)[j] * kDx;
          solid_mass += ps.fields.values(skin)[j] * kDx * c.material.density;
        }
      r.s[n] = solid / kWidth;
      r.exact[n] = exact.front(times[n]);
      r.moving[n] = speed > 0 && solid_mass > 0 ? flux / (solid_mass * speed) : 0.0;
      double pf = 0.0, pl = 0.0;  // largest |p| of the frozen and of the moving particles
      for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
        double& worst = ps.frozen[i] ? pf : pl;
        worst = std::max(worst, std::abs(ps.p[i]));
      }
      if (pl > 0) r.frozen_p = std::max(r.frozen_p, pf / pl);
      const Diagnostics d = sim.diagnostics();
      r.budget = std::max(r.budget, std::abs(d.total_energy - E0) / d.substrate_heat);
      std::printf(
          "  t = %4.1f us: frozen %.3f um, Neumann %.3f um (%+.1f %%), moving solid %.3f, energy %.2e of the "
          "substrate heat\n",
          1e6 * times[n], 1e6 * r.s[n], 1e6 * r.exact[n], 100 * (r.s[n] / r.exact[n] - 1), r.moving[n],
          std::abs(d.total_energy - E0) / d.substrate_heat);
    }
    return r;
  });
}

/// The sliding layer's case: heat and the enthalpy rule, the coherent-film hydrodynamics, c0 = 800 m/s.
Case slidingCase(ContactFreezing closure) {
  Case c = heatOnlyCase(kDx);
  c.physics.phase = PhaseModelType::Enthalpy;
  c.physics.solid_is_wall = true;
  c.physics.solid_pressure = SolidPressure::Extrapolated;
  c.physics.contact_freezing = closure;
  c.numerics.sound_speed = 800;
  splat::testing::useCoherentFilmNumerics(c);
  c.substrate.condition = WallCondition::NoSlip;
  return c;
}

TEST(ContactFreezing, SlidingLayerFollowsNeumannWithParticleClosure) {
  const FrontRun r = frontRun(slidingCase(ContactFreezing::Particle), false, kSpeed);
  for (int n = 0; n < 3; ++n) EXPECT_NEAR(r.s[n] / r.exact[n], 1.0, 0.10) << "sample " << n;
  EXPECT_GT(r.moving[0], 0.30) << "the particle closure's solid slides with the particles that formed it";
  EXPECT_LE(r.frozen_p, 1.0 + 1e-12)
      << "solid_pressure = extrapolated: a frozen particle's p is a mean of the liquid's";
  EXPECT_LT(r.budget, 0.01);
}

// numerics.skip_idle (the default) leaves the frozen particles out of the momentum and density
// loops: their acceleration is never used and their density is the wall extrapolation's. Only the
// shift's particle volumes V_j = m_j / rho_j of frozen neighbours can tell (the density a frozen
// particle would have integrated for one step before the extrapolation replaces it), so the front
// must agree with the full computation to a fraction of a percent. Measured 2026-12-18: the same
// front (1.216 and 2.040 um at 1 and 3 us) and moving solid (0.060, 0.002) to all printed digits.
TEST(ContactFreezing, FrozenParticlesLeaveTheLoopsWithoutMovingTheFront) {
  Case skip = slidingCase(ContactFreezing::Skin), full = skip;
  full.numerics.skip_idle = false;
  const FrontRun a = frontRun(skip, false, kSpeed, 2), b = frontRun(full, false, kSpeed, 2);
  for (int n = 0; n < 2; ++n) {
    EXPECT_GT(a.s[n], 0.5 * a.exact[n]) << "sample " << n << ": there must be frozen particles to skip";
    EXPECT_NEAR(a.s[n] / b.s[n], 1.0, 0.002) << "sample " << n;
    EXPECT_NEAR(a.moving[n], b.moving[n], 0.01) << "sample " << n;
  }
}

TEST(ContactFreezing, SlidingLayerFollowsNeumannWithSkinThatStays) {
  const FrontRun r = frontRun(slidingCase(ContactFreezing::Skin), false, kSpeed);
  for (int n = 0; n < 3; ++n) {
    EXPECT_NEAR(r.s[n] / r.exact[n], 1.0, 0.10) << "sample " << n;
    EXPECT_LT(r.moving[n], 0.10) << "sample " << n << ": the solid must stay where it formed";
  }
  EXPECT_LT(r.budget, 0.01);
}

// A film one particle thick sliding over a long cold substrate (issue 11, the 3D net's finding;
// physics/phase/SkinLedger.h): each particle banks its deficit over the many cells it passes, so no cell
// fills to a particle's worth. Without the ledger the particles stayed at the liquidus while the skins'
// solid grew past the film's mass (measured before it, 2026-12-22: the skins held 1.64 times the film's
// mass at 2 us and 2.05 at 5 us, when 7 of the 8 particles were solid, and the diagnostics' solid fraction
// was capped at 1 from 2 us; with it: skins 0.78 at 1 us, every particle solid from 2 us, skins 0). The
// Neumann front passes
// the film's 1.5 um at 1.6 us, so by 5 us it must be solid, and at every sample the skins may hold no
// more solid than the particles that gave it have liquid.
TEST(ContactFreezing, ThinFilmBanksNoMoreSolidThanItsMass) {
  Case c = slidingCase(ContactFreezing::Skin);
  addLiquidOnColdWall(c, -150e-6, -150e-6 + 8 * kDx, kDx, kSpeed, 400e-6);  // 8 particles, one row
  splat::testing::withCaseKernel<2>(c, [&](auto k) {
    using K = decltype(k);
    Scene<2> scene = buildScene<2>(
        c, [&](double r) { return k.W(r); }, k.support());
    SphSolver<2, K> sim(c, std::move(scene));
    const auto& ps = sim.particles();
    ASSERT_EQ(ps.fluidCount(), 8u);
    const int skin = ps.fields.find("FrozenSkin"), phase = ps.fields.find("Phase");
    ASSERT_GE(skin, 0);
    for (double t : {1e-6, 2e-6, 3e-6, 4e-6, 5e-6}) {
      runTo(sim, t);
      double skin_mass = 0.0, unfrozen_mass = 0.0, solid_mass = 0.0, mass = 0.0;
      for (std::size_t j = ps.fluidCount(); j < ps.size(); ++j)
        skin_mass += ps.fields.values(skin)[j] * kDx * c.material.density;
      for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
        mass += ps.m[i];
        if (ps.fields.values(phase)[i] == static_cast<double>(Phase::Solid))
          solid_mass += ps.m[i];
        else
          unfrozen_mass += ps.m[i];
      }
      const Diagnostics d = sim.diagnostics();
      std::printf("  t = %.0f us: solid particles %.3f of the film, skins %.3f, diagnostics' solid %.3f\n",
                  1e6 * t, solid_mass / mass, skin_mass / mass, d.solid_fraction);
      EXPECT_LE(skin_mass, unfrozen_mass + 1e-9 * mass)
          << "t = " << t << ": the skins hold more than was liquid";
      // 1e-3: the exported skin is the one the forces saw, half a step before the diagnostics
      EXPECT_NEAR(d.solid_fraction, (solid_mass + skin_mass) / mass, 1e-3) << "t = " << t;
    }
    for (std::size_t i = 0; i < ps.fluidCount(); ++i)
      EXPECT_EQ(ps.fields.values(phase)[i], static_cast<double>(Phase::Solid))
          << "particle " << i << " at 5 us";
  });
}

// A spreading lamella (issue 11; FrozenSkin.h, handOver): a sheet 4 particles thick on the cold wall,
// stretched by vx = U (x - x0) / L from 0 at its rear to U = 40 m/s at its tip. Its tip's first row passes
// over more cells than it has particles, so it banks its own mass's worth of solid first, while the
// skin under it is young: at 2 us the Neumann front is 1.7 um under the rear, which rested there from
// t = 0, and thinner under the tip, against a sheet 6 um thick, so no particle of the tip may be solid.
// Solid in a cell comes from the liquid over it: the tip hands its shares to the rows now over its old
// cells. Measured (2026-12-22), tip particles (the front 5 columns, 20) frozen at 1.5 / 2 us: 0 / 0, and
// 4 / 6 with the hand-over switched off, which froze the 2D reference case's lamella tip at 2 us.
TEST(ContactFreezing, LamellaTipHandsItsSolidToTheLiquidBehind) {
  Case c = slidingCase(ContactFreezing::Skin);
  const double x0 = -150e-6, length = 40 * kDx;
  addLiquidOnColdWall(c, x0, x0 + length, 4 * kDx, kSpeed, 400e-6);
  splat::testing::withCaseKernel<2>(c, [&](auto k) {
    using K = decltype(k);
    Scene<2> scene = buildScene<2>(
        c, [&](double r) { return k.W(r); }, k.support());
    auto& p0 = scene.particles;
    std::vector<char> tip(p0.fluidCount());
    for (std::size_t i = 0; i < p0.fluidCount(); ++i) {
      p0.v[i][0] = kSpeed * (p0.x[i][0] - x0) / length;
      tip[static_cast<std::size_t>(p0.id[i])] = p0.x[i][0] > x0 + length - 5 * kDx;
    }
    SphSolver<2, K> sim(c, std::move(scene));
    const auto& ps = sim.particles();
    const int skin = ps.fields.find("FrozenSkin");
    ASSERT_GE(skin, 0);
    for (double t : {1.5e-6, 2e-6}) {
      runTo(sim, t);
      int tip_frozen = 0, tips = 0;
      double skin_mass = 0.0, unfrozen_mass = 0.0;
      for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
        if (!ps.frozen[i]) unfrozen_mass += ps.m[i];
        if (!tip[static_cast<std::size_t>(ps.id[i])]) continue;
        ++tips;
        tip_frozen += ps.frozen[i] ? 1 : 0;
      }
      for (std::size_t j = ps.fluidCount(); j < ps.size(); ++j)
        skin_mass += ps.fields.values(skin)[j] * kDx * c.material.density;
      std::printf("  t = %.1f us: %d of the %d tip particles frozen; skins %.3g of the unfrozen mass\n",
                  1e6 * t, tip_frozen, tips, skin_mass / unfrozen_mass);
      EXPECT_EQ(tip_frozen, 0) << "t = " << t << ": the tip froze where the skin is young";
      EXPECT_LE(skin_mass, unfrozen_mass) << "t = " << t;
    }
  });
}

TEST(ContactFreezing, DISABLED_Survey) {
  for (int kern = 0; kern < 2; ++kern) {
    Case c = heatOnlyCase(kDx);
    c.physics.phase = PhaseModelType::Enthalpy;
    if (kern == 1) {
      c.numerics.kernel = KernelType::WendlandC2;
      c.numerics.smoothing_ratio = 2.0;
    }
    std::printf("%s h/dx %.1f, column at rest\n", kern ? "wendland_c2" : "cubic_spline",
                c.numerics.smoothing_ratio);
    frontRun(c, true, 0.0);
  }
  for (auto slip : {WallCondition::NoSlip, WallCondition::FreeSlip}) {
    Case c = slidingCase(ContactFreezing::Particle);
    c.substrate.condition = slip;
    std::printf("sliding, particle closure, %s\n", slip == WallCondition::NoSlip ? "no slip" : "free slip");
    frontRun(c, false, kSpeed);
  }
}

}  // namespace
}  // namespace splat::thermal
