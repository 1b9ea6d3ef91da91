#pragma once
// Solidification by the enthalpy rule (Eq. 13, physics card items 3 and 5), as a physics model.
// The energy equation keeps u and the thermal state (T, f, Phase); this model turns it into motion:
//  - solid particles (u below c_s T_m) stop and act as wall for the liquid when physics.solid_is_wall
//    (particles.frozen = 1, velocity 0: the stepper skips their hydrodynamics, their density and
//    pressure still enter the liquid's sums like those of a wall); a frozen particle that re-melts
//    is released again;
//  - an optional mushy-zone viscosity ramp mu = mu_l F^(1 - f), F = physics.mushy_viscosity_factor;
//  - the run is finished once no droplet particle is liquid or mushy (physics.stop_when_solid);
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
        mu_l_(c.material.viscosity), stop_(c.physics.stop_when_solid) {}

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
    const long nf = static_cast<long>(ps.fluidCount());
    const bool ramp = ramp_ > 1.0;
#pragma omp parallel for schedule(static)
    for (long i = 0; i < nf; ++i) {
      const bool solid = ph[i] == static_cast<double>(Phase::Solid);
      if (solid_is_wall_) {
        if (solid) {
          ps.frozen[i] = 1;
          ps.v[i].setZero();
        } else {
          ps.frozen[i] = 0;
        }
      }
      if (ramp) ps.mu[i] = mu_l_ * std::pow(ramp_, 1.0 - fl[i]);
    }
  }

  bool solid_is_wall_;
  double ramp_, mu_l_;
  bool stop_;
  ThermalFields f_;
};

}  // namespace splat
