#pragma once
// Solidification by the enthalpy rule (Eq. 13), as a physics model (decisions: docs/physics-models.md).
// The energy equation keeps u and the thermal state (T, f, Phase); this model turns it into motion:
//  - solid particles (u below c_s T_m) stop and act as wall for the liquid when physics.solid_is_wall
//    (particles.frozen = 1, velocity 0: the stepper skips their hydrodynamics, their density and
//    pressure still enter the liquid's sums like those of a wall); a frozen particle that re-melts
//    is released again;
//  - an optional mushy-zone viscosity ramp mu = mu_l F^(1 - f), F = physics.mushy_viscosity_factor;
//  - the run is finished once no droplet particle is liquid or mushy (physics.stop_when_solid);
//  - not solving what has stopped moving (physics.freeze_quiescent): once the rms speed of the
//    unfrozen droplet particles (rms) stays below quiescent_speed_ratio x droplet.speed for
//    quiescent_duration, every droplet particle is frozen for the rest of the run and the stepper
//    steps at the thermal limit alone (hydrodynamicsStopped); likewise once all are solid; drops in
//    flight (no chain of neighbours to the substrate) do not count in the rms;
//  - a particle that freezes turns its kinetic energy into internal energy (u += |v|^2/2), so the
//    energy budget stays closed;
//  - ejecta (physics.freeze_ejecta): a droplet particle that leaves the box over the substrate
//    (its footprint, up to ejecta_height_ratio x d above it) is frozen where it is, retired from
//    every neighbour list (so the liquid never meets it: it is no wall) and no longer holds the
//    run open; without an ambient gas or radiation it could neither cool nor stop, so
//    stop_when_solid and the quiescence test would wait for it forever; likewise, once the quiescent
//    splat is frozen, droplet particles with no chain of neighbours to the substrate;
//  (the core's diagnostics sum the mass fractions of the three phases from the Phase field).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "common/Error.h"
#include "physics/PhysicsModel.h"
#include "physics/heat/ThermalFields.h"
#include "physics/phase/EnthalpyRule.h"
#include "scene/SubstrateSlab.h"

namespace splat {

template <int D, class K>
class EnthalpyPhase final : public PhysicsModel<D, K> {
 public:
  using Context = ModelContext<D, K>;

  explicit EnthalpyPhase(const Case& c)
      : solid_is_wall_(c.physics.solid_is_wall),
        ramp_(c.physics.mushy_viscosity_factor),
        mu_l_(c.material.viscosity),
        stop_(c.physics.stop_when_solid),
        heat_(c.physics.heat != HeatModel::None),
        quiescent_on_(c.physics.freeze_quiescent && c.droplet.enabled && c.droplet.speed > 0),
        quiet_speed_(c.physics.quiescent_speed_ratio * c.droplet.speed),
        quiet_time_(c.physics.quiescent_duration),
        eject_(c.physics.freeze_ejecta && c.substrate.enabled && c.droplet.enabled),
        half_(substrateHalfExtent(c)),
        top_(c.physics.ejecta_height_ratio * c.droplet.diameter),
        skin_(c.physics.contact_freezing == ContactFreezing::Skin) {}

  bool hydrodynamicsStopped(const Context& ctx) const override {
    if (!heat_) return false;  // without a thermal limit there would be no dt at all
    if (frozen_at_ >= 0) return true;
    for (std::size_t i = 0; i < ctx.particles.fluidCount(); ++i)
      if (!ctx.particles.frozen[i]) return false;
    return ctx.particles.fluidCount() > 0;
  }

  std::string name() const override { return "phase/enthalpy"; }

  void initialise(Context& ctx) override {
    f_ = ThermalFields::find(ctx.particles);
    ejected_ =
        ctx.particles.addField("Ejected", 0.0, 1, ArrayType::Int32);  // exported: metrics leave them out
    if (f_.phase < 0 || f_.f < 0)
      throw CaseError(ctx.cs.source_file, 0, "physics.phase",
                      "phase change needs a heat model for the particle energy; set physics.heat");
    apply(ctx, false);
  }
  void beforeForces(Context& ctx) override { apply(ctx, true); }

  /// The solid share of the particles finished() waits for (not ejected).
  double endProgress(const Context& ctx) const override {
    if (!stop_) return 0.0;
    const auto& ph = ctx.particles.fields.values(f_.phase);
    const auto& ej = ctx.particles.fields.values(ejected_);
    std::size_t solid = 0, counted = 0;
    for (std::size_t i = 0; i < ctx.particles.fluidCount(); ++i) {
      if (ej[i] != 0.0) continue;
      ++counted;
      solid += ph[i] == static_cast<double>(Phase::Solid);
    }
    return counted ? static_cast<double>(solid) / static_cast<double>(counted) : 1.0;
  }

  void saveState(StateArchive& a, const std::string& prefix) const override {
    a.putDoubles(prefix + "quiet_from_frozen_at", std::vector<double>{quiet_from_, frozen_at_});
  }
  void loadState(const StateArchive& a, const std::string& prefix) override {
    double v[2];
    a.doublesInto(prefix + "quiet_from_frozen_at", v, 2);
    quiet_from_ = v[0], frozen_at_ = v[1];
  }

  bool finished(const Context& ctx) const override {
    if (!stop_) return false;
    const auto& ph = ctx.particles.fields.values(f_.phase);
    const auto& ej = ctx.particles.fields.values(ejected_);
    for (std::size_t i = 0; i < ctx.particles.fluidCount(); ++i)
      if (ph[i] != static_cast<double>(Phase::Solid) && ej[i] == 0.0) return false;
    return ctx.particles.fluidCount() > 0;
  }

 private:
  /// `neighbours`: the neighbour lists are built (not yet in initialise).
  void apply(Context& ctx, bool neighbours) {
    auto& ps = ctx.particles;
    const auto& ph = ps.fields.values(f_.phase);
    const auto& fl = ps.fields.values(f_.f);
    auto& u = ps.fields.values(f_.u);
    auto& ej = ps.fields.values(ejected_);
    const long nf = static_cast<long>(ps.fluidCount());
    const bool ramp = ramp_ > 1.0;
    if (quiescent_on_ && frozen_at_ < 0 && neighbours) {  // its tests walk the neighbour lists
      watchQuiescence(ctx);
      if (frozen_at_ >= 0 && eject_) markDetached(ctx);
    }
    const bool all = frozen_at_ >= 0;
    if (skin_ && anchored_ < 0) anchored_ = ps.fields.find("Anchored");  // FrozenSkin.h registers it after us
    const double* anc = anchored_ >= 0 ? ps.fields.values(anchored_).data() : nullptr;
    forEachParticle(0, nf, [&](std::size_t i) {
      // A particle the frozen skin anchored holds still while mushy (FrozenSkin.h).
      const bool solid = ph[i] == static_cast<double>(Phase::Solid) || (anc && anc[i] != 0.0);
      if (eject_ && ej[i] == 0.0 && outsideBox(ps.x[i])) ej[i] = 1.0;
      if (ej[i] != 0.0) ps.retired[i] = 1;  // a bookkeeping rule: it must not act on the flow
      if (ej[i] != 0.0 || all || (solid_is_wall_ && solid)) {
        if (!ps.frozen[i]) {
          u[i] += 0.5 * ps.v[i].squaredNorm();  // its kinetic energy stays in the budget as heat
          ps.v[i].setZero();
          ps.frozen[i] = 1;
        }
      } else if (solid_is_wall_) {
        ps.frozen[i] = 0;  // re-melted
      }
      if (ramp) ps.mu[i] = mu_l_ * std::pow(ramp_, 1.0 - fl[i]);
    });
  }

  bool outsideBox(const VecD<D>& x) const {
    for (int a = 0; a < D - 1; ++a)
      if (std::abs(x[a]) > half_[a]) return true;
    return x[D - 1] > top_;
  }

  /// Droplet particles (not ejected) with a chain of neighbours (kernel support) to the substrate.
  std::vector<std::uint8_t> connectedToSubstrate(const Context& ctx) const {
    const auto& ps = ctx.particles;
    const auto& ej = ps.fields.values(ejected_);
    const std::size_t nf = ps.fluidCount();
    const PairLoop<D> loop(ps, ctx.search);
    std::vector<std::uint8_t> reached(nf, 0);
    std::vector<std::size_t> queue;
    for (std::size_t i = 0; i < nf; ++i) {
      if (ej[i] != 0.0) continue;
      if (loop.anyNeighbourIndex(i, [&](std::uint32_t j) { return loop.isWall(j); })) {
        reached[i] = 1;
        queue.push_back(i);
      }
    }
    for (std::size_t q = 0; q < queue.size(); ++q)
      loop.forEachNeighbourIndex(queue[q], [&](std::uint32_t j) {
        if (j < nf && !reached[j] && ej[j] == 0.0) {
          reached[j] = 1;
          queue.push_back(j);
        }
      });
    return reached;
  }

  /// When the splat is frozen for good: droplet particles with no chain of neighbours to the
  /// substrate can never conduct their heat away; they count as ejecta.
  void markDetached(Context& ctx) {
    auto& ej = ctx.particles.fields.values(ejected_);
    const auto reached = connectedToSubstrate(ctx);
    for (std::size_t i = 0; i < reached.size(); ++i)
      if (!reached[i]) ej[i] = 1.0;
  }

  /// Starts the quiescence clock when the unfrozen droplet particles are slow (their rms speed:
  /// a few slow strays must not hold the splat open); freezes on expiry. Drops still in flight
  /// inside the ejecta box (no chain of neighbours to the substrate) do not hold it open either:
  /// without an ambient gas they neither cool nor stop, and a slow one would keep the splat's
  /// whole flow running until it lands or leaves the box (the 2D reference case: 17 drops at up
  /// to 6.5 m/s held it from 70 us on). They are looked for only once the rms is within 10x the
  /// quiescent speed (one neighbour pass a step, late in the run).
  void watchQuiescence(const Context& ctx) {
    const auto& ps = ctx.particles;
    auto rms2 = [&](const std::uint8_t* only) {
      double mv2 = 0.0, m = 0.0;
      for (std::size_t i = 0; i < ps.fluidCount(); ++i)
        if (!ps.frozen[i] && (!only || only[i])) {
          mv2 += ps.m[i] * ps.v[i].squaredNorm();
          m += ps.m[i];
        }
      return m > 0 ? mv2 / m : 0.0;
    };
    const double q2 = quiet_speed_ * quiet_speed_;
    double r2 = rms2(nullptr);
    if (r2 >= q2 && r2 < 100.0 * q2 && eject_) r2 = rms2(connectedToSubstrate(ctx).data());
    if (r2 >= q2) {
      quiet_from_ = -1.0;
      return;
    }
    if (quiet_from_ < 0) quiet_from_ = ctx.time;
    if (ctx.time - quiet_from_ >= quiet_time_) frozen_at_ = ctx.time;
  }

  bool solid_is_wall_;
  double ramp_, mu_l_;
  bool stop_, heat_, quiescent_on_;
  double quiet_speed_, quiet_time_;
  double quiet_from_ = -1.0, frozen_at_ = -1.0;
  bool eject_;
  std::array<double, 2> half_;  ///< the substrate's lateral half sizes (scene/SubstrateSlab.h)
  double top_;
  int ejected_ = -1;
  bool skin_;          ///< the frozen skin runs (FrozenSkin.h): its anchored particles hold still
  int anchored_ = -1;  ///< FrozenSkin.h's anchored flag
  ThermalFields f_;
};

}  // namespace splat
