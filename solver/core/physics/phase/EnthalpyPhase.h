#pragma once
// Solidification by the enthalpy rule (Eq. 13, physics card items 3 and 5), as a physics model.
// The energy equation keeps u and the thermal state (T, f, Phase); this model turns it into motion:
//  - solid particles (u below c_s T_m) stop and act as wall for the liquid when physics.solid_is_wall
//    (particles.frozen = 1, velocity 0: the stepper skips their hydrodynamics, their density and
//    pressure still enter the liquid's sums like those of a wall); a frozen particle that re-melts
//    is released again;
//  - an optional mushy-zone viscosity ramp mu = mu_l F^(1 - f), F = physics.mushy_viscosity_factor;
//  - the run is finished once no droplet particle is liquid or mushy (physics.stop_when_solid);
//  - not solving what has stopped moving (physics.freeze_quiescent): once the largest speed of the
//    unfrozen droplet particles stays below quiescent_speed_ratio x droplet.speed for
//    quiescent_duration, every droplet particle is frozen for the rest of the run and the stepper
//    steps at the thermal limit alone (hydrodynamicsStopped); likewise once all are solid;
//  - a particle that freezes turns its kinetic energy into internal energy (u += |v|^2/2), so the
//    energy budget stays closed;
//  (the core's diagnostics sum the mass fractions of the three phases from the Phase field).
#include <algorithm>
#include <cmath>
#include <string>

#include "common/Error.h"
#include "physics/PhysicsModel.h"
#include "physics/heat/ThermalFields.h"
#include "physics/phase/EnthalpyRule.h"

namespace splat {

template <int D, class K>
class EnthalpyPhase final : public PhysicsModel<D, K> {
 public:
  using Context = ModelContext<D, K>;

  explicit EnthalpyPhase(const Case& c)
      : solid_is_wall_(c.physics.solid_is_wall), ramp_(c.physics.mushy_viscosity_factor),
        mu_l_(c.material.viscosity), stop_(c.physics.stop_when_solid),
        heat_(c.physics.heat != HeatModel::None),
        quiescent_on_(c.physics.freeze_quiescent && c.droplet.enabled && c.droplet.speed > 0),
        quiet_speed_(c.physics.quiescent_speed_ratio * c.droplet.speed),
        quiet_time_(c.physics.quiescent_duration) {}

  /// Time at which the quiescent splat was frozen (negative: not yet).
  double frozenSince() const { return frozen_at_; }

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
    if (f_.phase < 0 || f_.f < 0)
      throw CaseError(ctx.cs.source_file, 0, "physics.phase",
                      "phase change needs a heat model for the particle energy; set physics.heat");
    apply(ctx);
  }
  void beforeForces(Context& ctx) override { apply(ctx); }

  bool finished(const Context& ctx) const override {
    if (!stop_) return false;
    const auto& ph = ctx.particles.fields.values(f_.phase);
    for (std::size_t i = 0; i < ctx.particles.fluidCount(); ++i)
      if (ph[i] != static_cast<double>(Phase::Solid)) return false;
    return ctx.particles.fluidCount() > 0;
  }

 private:
  void apply(Context& ctx) {
    auto& ps = ctx.particles;
    const auto& ph = ps.fields.values(f_.phase);
    const auto& fl = ps.fields.values(f_.f);
    auto& u = ps.fields.values(f_.u);
    const long nf = static_cast<long>(ps.fluidCount());
    const bool ramp = ramp_ > 1.0;
    if (quiescent_on_ && frozen_at_ < 0) watchQuiescence(ctx);
    const bool all = frozen_at_ >= 0;
#pragma omp parallel for schedule(static)
    for (long i = 0; i < nf; ++i) {
      const bool solid = ph[i] == static_cast<double>(Phase::Solid);
      if (all || (solid_is_wall_ && solid)) {
        if (!ps.frozen[i]) {
          u[i] += 0.5 * ps.v[i].squaredNorm();  // its kinetic energy stays in the budget as heat
          ps.v[i].setZero();
          ps.frozen[i] = 1;
        }
      } else if (solid_is_wall_) {
        ps.frozen[i] = 0;  // re-melted
      }
      if (ramp) ps.mu[i] = mu_l_ * std::pow(ramp_, 1.0 - fl[i]);
    }
  }

  /// Starts the quiescence clock when the unfrozen droplet particles are all slow; freezes on expiry.
  void watchQuiescence(const Context& ctx) {
    const auto& ps = ctx.particles;
    double vmax2 = 0.0;
    for (std::size_t i = 0; i < ps.fluidCount(); ++i)
      if (!ps.frozen[i]) vmax2 = std::max(vmax2, ps.v[i].squaredNorm());
    if (vmax2 >= quiet_speed_ * quiet_speed_) {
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
  ThermalFields f_;
};

}  // namespace splat
