#pragma once
// The energy equation, seed paper Eq. 12, as a physics model:
//   du_i/dt = 1/2 sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) v_ij . grad_i W_ij          (PdV work)
//           - 1/2 sum_j m_j (tau_i/rho_i^2 + tau_j/rho_j^2) : v_ij grad_i W_ij       (viscous heating)
//           + H_i                                                                    (heat term)
// with H_i either Cleary-Monaghan conduction (physics.heat = conduction, the default) or the study's
// artificial heat (Eqs. 7-11); see HeatPairs.h for both. Walls: a fluid particle takes the whole
// work of a fluid-wall pair (the wall stores no energy). Thermal state (T, f, phase) follows from u
// through the enthalpy rule (physics/phase/EnthalpyRule.h).
//
// Substrate (and wall-box) particles:
//  - isothermal: fixed at their initial temperature and given the conductivity of the fluid particle
//    they face, so the wall continues the material at fixed T; the heat they take is accumulated
//    (Diagnostics.substrate_heat) so the energy budget closes.
//  - conducting: they carry their own u = c_sub T with rho_sub, c_sub, k_sub (volume m/rho0 of the
//    lattice) and conduct among themselves; substrate_heat = their energy gain.
//  Either way substrate.contact_resistance adds R_c in series on fluid-wall pairs. When the walls
//  are the substrate alone (no wall boxes), a fluid-wall pair is split where it crosses the plane
//  z = 0 (HeatPairs.h, interfaceConductance): an isothermal wall then holds T_sub at the surface.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "physics/PhysicsModel.h"
#include "physics/heat/HeatPairs.h"
#include "physics/heat/ThermalFields.h"
#include "physics/hydro/NoSlipWallTraction.h"
#include "physics/phase/EnthalpyRule.h"

namespace splat {

template <int D, class K>
class EnergyEquation final : public PhysicsModel<D, K> {
 public:
  using Context = ModelContext<D, K>;
  using Vec = VecD<D>;

  explicit EnergyEquation(const Case& c)
      : mat_(c.material),
        heat_(c.physics.heat),
        rule_(EnthalpyRule::of(c.material, c.physics.phase == PhaseModelType::Enthalpy)),
        conducting_(c.substrate.thermal == SubstrateThermal::Conducting),
        sub_(c.substrate),
        viscous_heating_(c.physics.viscous_heating &&
                         c.numerics.viscosity == ViscosityModel::NewtonianStress),
        no_slip_(c.substrate.condition == WallCondition::NoSlip),
        ah_alpha_(c.physics.artificial_heat_alpha),
        ah_beta_(c.physics.artificial_heat_beta),
        coef_(c.time.thermal_coefficient),
        dx_(c.numerics.spacing),
        substrate_plane_(c.substrate.enabled && c.wall_boxes.empty()),
        skip_quiet_walls_(c.numerics.skip_idle && conducting_) {}

  std::string name() const override {
    return heat_ == HeatModel::ArtificialHeat ? "heat/artificial_heat" : "heat/conduction";
  }
  bool needsWallWallPairs() const override { return conducting_; }
  const EnthalpyRule& rule() const { return rule_; }
  const ThermalFields& fields() const { return f_; }

  void initialise(Context& ctx) override {
    auto& ps = ctx.particles;
    const bool had_temperature = ps.fields.find("Temperature") >= 0;
    f_ = ThermalFields::registerIn(ps, ctx.cs.droplet.temperature);
    auto& T = ps.fields.values(f_.T);
    auto& u = ps.fields.values(f_.u);
    rho0_ = ctx.eos.rho0();
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const bool wall = i >= ps.fluidCount();
      if (wall && !had_temperature) T[i] = ctx.cs.substrate.temperature;
      u[i] = wall ? sub_.specific_heat * T[i] : rule_.energyAt(T[i]);
    }
    updateStates(ps);
    wall_energy0_ = wallEnergy(ps);
    substrate_heat_ = 0.0;
  }

  /// After every force: the work terms see the complete acceleration, and the Eq. 3 stress is the
  /// one the momentum equation used (ctx.stress).
  void afterForces(Context& ctx) override {
    if (heat_ == HeatModel::ArtificialHeat) artificialHeatQ(ctx);
    rates(ctx);
  }

  void kick(Context& ctx, double dt_part) override {
    auto& ps = ctx.particles;
    auto& u = ps.fields.values(f_.u);
    const auto& du = ps.fields.values(f_.dudt);
    const auto& qw = ps.fields.values(f_.wall_heat);
    const long n = static_cast<long>(conducting_ ? ps.size() : ps.fluidCount());
    const long nf = static_cast<long>(ps.fluidCount());
    forEachParticle(0, n, [&](std::size_t i) { u[i] += du[i] * dt_part; });
    if (!conducting_)
      substrate_heat_ += sumOverParticles(0, nf, [&](std::size_t i) { return ps.m[i] * qw[i] * dt_part; });
    updateStates(ps);
  }

  DtLimit dtLimit(const Context& ctx) const override {
    const auto& ps = ctx.particles;
    const auto& u = ps.fields.values(f_.u);
    const auto& fl = ps.fields.values(f_.f);
    const double h = ctx.kernel.h();
    double worst = 0.0;  // max k/(rho c)
    const long nf = static_cast<long>(ps.fluidCount());
    for (long i = 0; i < nf; ++i) {
      const double k = heat_ == HeatModel::ArtificialHeat ? 0.5 * rule_.specificHeat(u[i]) * 2.0 * qmax_
                                                          : conductivityAt(mat_, fl[i]);
      worst = std::max(worst, k / (ps.rho[i] * rule_.specificHeat(u[i])));
    }
    if (conducting_ && ps.wallCount() > 0)
      worst = std::max(worst, sub_.conductivity / (sub_.density * sub_.specific_heat));
    if (worst <= 0.0) return {"thermal", std::numeric_limits<double>::infinity()};
    return {"thermal", coef_ * h * h / worst};
  }

  void diagnostics(const Context& ctx, Diagnostics& d) const override {
    // The core sums kinetic and internal energy (InternalEnergy) and total = kinetic + internal + this.
    d.substrate_heat += substrateHeat(ctx.particles);
  }

  void saveState(StateArchive& a, const std::string& prefix) const override {
    // qmax_: the artificial heat's dt limit reads it before the next step recomputes it.
    a.putDoubles(prefix + "qmax_wall0_substrate", std::vector<double>{qmax_, wall_energy0_, substrate_heat_});
  }
  void loadState(const StateArchive& a, const std::string& prefix) override {
    double v[3];
    a.doublesInto(prefix + "qmax_wall0_substrate", v, 3);
    qmax_ = v[0], wall_energy0_ = v[1], substrate_heat_ = v[2];
  }

  /// Heat taken by the substrate since initialise, J (per unit depth in 2D).
  double substrateHeat(const ParticleSet<D>& ps) const {
    return conducting_ ? wallEnergy(ps) - wall_energy0_ : substrate_heat_;
  }

 private:
  /// Thermal mass rho_sub V of a conducting wall particle, V = m/rho0 (its lattice volume).
  double wallThermalMass(const ParticleSet<D>& ps, std::size_t j) const {
    return sub_.density * ps.m[j] / rho0_;
  }

  double wallEnergy(const ParticleSet<D>& ps) const {
    if (!conducting_) return 0.0;
    const auto& u = ps.fields.values(f_.u);
    double e = 0.0;
    for (std::size_t j = ps.fluidCount(); j < ps.size(); ++j) e += wallThermalMass(ps, j) * u[j];
    return e;
  }

  void updateStates(ParticleSet<D>& ps) {
    const auto& u = ps.fields.values(f_.u);
    const long nf = static_cast<long>(ps.fluidCount());
    forEachParticle(0, nf, [&](std::size_t i) { f_.setState(ps, i, rule_.state(u[i])); });
    if (conducting_)
      for (std::size_t j = ps.fluidCount(); j < ps.size(); ++j)
        f_.setState(ps, j, {u[j] / sub_.specific_heat, 0.0, Phase::Solid});
  }

  /// |div v| -> q_i of Eq. 7 for every fluid particle (walls mirror the fluid particle they face).
  void artificialHeatQ(const Context& ctx) {
    const auto& ps = ctx.particles;
    const PairLoop<D> loop(ps, ctx.search);
    q_.assign(ps.size(), 0.0);
    const double h = ctx.kernel.h(), c0 = ctx.eos.soundSpeed();
    loop.forEachFluid([&](std::size_t i) {
      double div = 0.0;
      loop.forEachNeighbour(i, [&](const Pair<D>& p) {
        const Vec vij = ps.v[i] - (p.wall ? ps.vwall[p.j] : ps.v[p.j]);
        div -= ps.m[p.j] / ps.rho[p.j] * ctx.kernel.gradFactor(p.r) * vij.dot(p.d);
      });
      q_[i] = splat::artificialHeatQ(ah_alpha_, ah_beta_, h, ps.rho[i], c0, div);
    });
    qmax_ = loop.maxOverFluid([&](std::size_t i) { return q_[i]; });
  }

  /// du/dt of every fluid particle (and conducting wall particle), and the heat rate into isothermal walls.
  void rates(Context& ctx) {
    auto& ps = ctx.particles;
    const auto& T = ps.fields.values(f_.T);
    const auto& u = ps.fields.values(f_.u);
    const auto& fl = ps.fields.values(f_.f);
    auto& du = ps.fields.values(f_.dudt);
    auto& qw = ps.fields.values(f_.wall_heat);
    const long nf = static_cast<long>(ps.fluidCount());
    const long n = static_cast<long>(ps.size());
    const PairLoop<D> loop(ps, ctx.search);
    const auto& kernel = ctx.kernel;
    static const std::vector<MatD<D>> no_stress;
    const std::vector<MatD<D>>& tau = ctx.stress ? *ctx.stress : no_stress;
    const double eta2 = 0.01 * kernel.h() * kernel.h();
    const bool artificial = heat_ == HeatModel::ArtificialHeat;
    const bool conduction = heat_ == HeatModel::Conduction;
    const double Rc = sub_.contact_resistance;
    const long last = conducting_ ? n : nf;
    // The work terms use the velocity at the end of the step, v_n+1 = v_n+1/2 + dt/2 a_n+1 (the core's
    // accelerations are known here): with the half-step velocity the PdV work lags the pressure force
    // by half a step, and in the stiff water-hammer phase that drifts the energy budget by percent.
    vend_.resize(nf);
    const double half = 0.5 * ctx.dt;
    forEachParticle(0, nf, [&](std::size_t i) {
      vend_[i] = ps.frozen[i] ? Vec(Vec::Zero()) : Vec(ps.v[i] + half * ps.a[i]);
    });
    loop.forEach(0, last, [&](std::size_t i) {
      const bool iwall = loop.isWall(i);
      const Vec xi = ps.x[i];
      if (iwall && skip_quiet_walls_ && quiet(loop, T, i)) {
        du[i] = 0.0;
        return;
      }
      // Thermal properties of i: fluid (rule, k(f)) or conducting substrate.
      const double rhoi = iwall ? sub_.density : ps.rho[i];
      const double ki = iwall ? sub_.conductivity : conductivityAt(mat_, fl[i]);
      const double cpi = iwall ? sub_.specific_heat : rule_.specificHeat(u[i]);
      const double Ti = T[i];
      const double Pi = iwall ? 0.0 : ps.p[i] / (rhoi * rhoi);
      double rate = 0.0, to_wall = 0.0;
      loop.forEachNeighbour(i, [&](const Pair<D>& p) {
        const std::uint32_t j = p.j;
        const bool jwall = p.wall;
        const Vec& d = p.d;
        const double r2 = p.r2, r = p.r;
        const double F = kernel.gradFactor(r);
        // Heat term.
        const bool interface = iwall != jwall;
        double kj, rhoj, mj, cpj;
        if (jwall) {
          kj = conducting_ ? sub_.conductivity : ki;
          rhoj = conducting_ ? sub_.density : rhoi;
          mj = conducting_ ? wallThermalMass(ps, j) : rhoi * ps.m[j] / rho0_;
          cpj = conducting_ ? sub_.specific_heat : cpi;
        } else {
          kj = conductivityAt(mat_, fl[j]);
          rhoj = ps.rho[j];
          mj = ps.m[j];
          cpj = rule_.specificHeat(u[j]);
        }
        double C = 0.0;
        if (conduction) {
          if (interface && substrate_plane_) {
            // The pair crosses the substrate plane z = 0 at fraction z_f/(z_f - z_w) from the fluid side.
            const double zf = std::max(iwall ? ps.x[j][D - 1] : xi[D - 1], 0.5 * dx_);
            const double zw = std::min(iwall ? xi[D - 1] : ps.x[j][D - 1], 0.0);
            const double frac = zf / (zf - zw);
            const double kf = iwall ? kj : ki, kw = conducting_ ? (iwall ? ki : kj) : 0.0;
            C = interfaceConductance(kf, kw, r, frac, Rc);
          } else {
            C = pairConductance(ki, kj, r, interface ? Rc : 0.0);
          }
        } else if (artificial) {
          if (iwall && jwall) {
            C = pairConductance(ki, kj, r, 0.0);  // inside a conducting substrate: physical conduction
          } else {
            // A wall mirrors the q of the fluid particle it faces, so the pair stays antisymmetric.
            const double qi = iwall ? q_[j] : q_[i];
            const double qj = jwall ? qi : q_[j];
            C = artificialHeatConductance(cpi, cpj, qi, qj);
            if (interface && Rc > 0.0 && C > 0.0) C = 2.0 * r / (2.0 * r / C + Rc);
          }
        }
        const double heat = heatPairFactor(mj, rhoi, rhoj, C, F, r2, eta2) * (Ti - T[j]);
        rate += heat;
        if (jwall && !iwall && !conducting_) to_wall -= heat;
        if (iwall) return;
        // Mechanical work (fluid i only): PdV and viscous heating, Eq. 12.
        const Vec gradW = F * d;
        const double share = jwall ? 1.0 : 0.5;
        const Vec vij = vend_[i] - (jwall ? ps.vwall[j] : vend_[j]);
        const double rj = ps.rho[j];
        rate += share * ps.m[j] * (Pi + ps.p[j] / (rj * rj)) * vij.dot(gradW);
        if (viscous_heating_ && jwall) {
          // The wall's no-slip traction (hydro/NoSlipWallTraction.h): its work on the fluid,
          // -a_w . (v_i - v_wall), all goes to i.
          if (no_slip_)
            rate -= noSlipWallAcceleration(ps.m[j], ps.mu[i], F, r2, eta2, rhoi, rj, Vec(ps.v[i] - ps.v[j]))
                        .dot(vij);
        } else if (viscous_heating_) {
          const MatD<D> S = tau[i] / (rhoi * rhoi) + tau[j] / (rj * rj);
          rate -= share * ps.m[j] * vij.dot(S * gradW);
        }
      });
      du[i] = rate;
      if (!iwall) qw[i] = to_wall;
    });
  }

  /// A conducting wall particle whose neighbours are all walls at its own temperature (numerics.skip_idle):
  /// every pair's T_i - T_j is 0, so its rate is exactly 0 (the substrate away from the splat, before
  /// the heat reaches it). One pass over its neighbour indices, no pair geometry.
  static bool quiet(const PairLoop<D>& loop, const std::vector<double>& T, std::size_t w) {
    return !loop.anyNeighbourIndex(w, [&](std::uint32_t j) { return !loop.isWall(j) || T[j] != T[w]; });
  }

  Material mat_;
  HeatModel heat_;
  EnthalpyRule rule_;
  bool conducting_;
  SubstrateSpec sub_;
  bool viscous_heating_;
  bool no_slip_;  ///< walls apply a viscous traction (and its heating)
  double ah_alpha_, ah_beta_, coef_, dx_;
  bool substrate_plane_;   ///< every wall particle is substrate below z = 0 (interface-aware pairs)
  bool skip_quiet_walls_;  ///< numerics.skip_idle on a conducting substrate
  double rho0_ = 1.0;
  ThermalFields f_;
  std::vector<Vec> vend_;  ///< fluid velocities at the end of the step (work terms)
  std::vector<double> q_;
  double qmax_ = 0.0;
  double wall_energy0_ = 0.0, substrate_heat_ = 0.0;
};

}  // namespace splat
