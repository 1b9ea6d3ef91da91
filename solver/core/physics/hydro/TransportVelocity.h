#pragma once
// The transport-velocity formulation (Adami, Hu & Adams 2013, JCP 241:292, Eqs. 7, 10, 13), with the
// free-surface region of delta+-SPH (FreeSurfaceRegion.h). A particle is carried by
//   v~_i = v_i + dt/2 g_i,  g_i = -(p_b / m_i) sum_j (V_i^2 + V_j^2) grad_i W_ij      (Eq. 13)
// -- a uniform background pressure p_b pushing every particle down its concentration gradient, so
// the distribution stays regular -- and the momentum it is carried with enters through the extra stress
//   a_i += (1/m_i) sum_j (V_i^2 + V_j^2) 1/2 (A_i + A_j) . grad_i W_ij,  A = rho v (x) (v~ - v)  (Eq. 10).
// The paper's flows have no free surface; at a free surface the truncated support reads as a deficit
// and p_b would pull the surface in (or, for this sign, push it out), so in the surface region only
// the tangential part of g is kept, as for the delta+ shift. p_b = numerics.transport_pressure (0: the
// paper's p_b = rho0 c0^2). Wall particles are neighbours with A = 0. Density and energy are carried
// unchanged (quasi-Lagrangian, as the delta+ shift; the divergence of A's partner in the continuity
// equation is left out). |dt^2/2 g_i| <= numerics.shifting_limit dx per step.
// Stages: beforeForces (neighbour lists at x_{n+1}) computes g; addForces adds the A term to the
// momentum equation's a; the next step's afterDrift moves the particle by dt^2/2 g.
#include <cmath>
#include <string>
#include <vector>

#include "physics/PairLoop.h"
#include "physics/PhysicsModel.h"
#include "physics/hydro/FreeSurfaceRegion.h"

namespace splat {

template <int D, class K>
class TransportVelocity final : public PhysicsModel<D, K> {
 public:
  using Vec = VecD<D>;
  using Context = ModelContext<D, K>;

  explicit TransportVelocity(const Case& c)
      : pb_(c.numerics.transport_pressure), limit_(c.numerics.shifting_limit * c.numerics.spacing) {}

  std::string name() const override { return "hydro/transport_velocity"; }

  void initialise(Context& ctx) override {
    auto& ps = ctx.particles;
    if (pb_ <= 0.0) pb_ = ctx.eos.rho0() * ctx.eos.soundSpeed() * ctx.eos.soundSpeed();
    lambda_ = ps.addField("SurfaceIndicator", 1.0, 1, ArrayType::Float64, true);
    accel_ = ps.addField("TransportAcceleration", 0.0, D, ArrayType::Float64, false);
    normal_ = ps.addField("SurfaceNormal", 0.0, D, ArrayType::Float64, false);
  }

  /// The background pressure in use (Pa).
  double backgroundPressure() const { return pb_; }

  void beforeForces(Context& ctx) override {
    auto& ps = ctx.particles;
    const PairLoop<D> loop(ps, ctx.search);
    auto& g = ps.fields.values(accel_);
    surfaceAwareDirection<D>(ps, loop, ctx.kernel, ps.fields.values(lambda_), ps.fields.values(normal_), g,
                             [&](std::size_t i, const Pair<D>& p, const Vec&) {
                               const double vi = ps.m[i] / ps.rho[i], vj = ps.m[p.j] / ps.rho[p.j];
                               return Vec((vi * vi + vj * vj) * ctx.kernel.gradFactor(p.r) * p.d);
                             });
    forEachParticle(0, static_cast<long>(ps.fluidCount()), [&](std::size_t i) {
      const double s = -pb_ / ps.m[i];
      for (int a = 0; a < D; ++a) g[D * i + a] *= s;
    });
  }

  void addForces(Context& ctx) override {
    if (ctx.dt <= 0.0) return;  // no transport correction before the first step
    auto& ps = ctx.particles;
    const long nf = static_cast<long>(ps.fluidCount());
    A_.resize(static_cast<std::size_t>(nf));
    forEachParticle(0, nf, [&](std::size_t i) {
      A_[i] = ps.frozen[i] ? MatD<D>::Zero()
                           : MatD<D>(ps.rho[i] * ps.v[i] * correction(ps, i, ctx.dt).transpose());
    });
    const PairLoop<D> loop(ps, ctx.search);
    loop.forEachFluid([&](std::size_t i) {
      const double vi = ps.m[i] / ps.rho[i];
      Vec acc = Vec::Zero();
      loop.forEachNeighbour(i, [&](const Pair<D>& p) {
        const double vj = ps.m[p.j] / ps.rho[p.j];
        const MatD<D> a = p.wall ? A_[i] : MatD<D>(A_[i] + A_[p.j]);
        acc += (0.5 * (vi * vi + vj * vj) * ctx.kernel.gradFactor(p.r)) * (a * p.d);
      });
      ps.a[i] += acc / ps.m[i];
    });
  }

  void afterDrift(Context& ctx) override {
    auto& ps = ctx.particles;
    const auto& grid = ctx.search.grid();
    forEachParticle(0, static_cast<long>(ps.fluidCount()), [&](std::size_t i) {
      if (ps.frozen[i]) return;
      ps.x[i] += ctx.dt * correction(ps, i, ctx.dt);
      if (grid.anyPeriodic()) grid.wrap(ps.x[i]);
    });
  }

 private:
  /// v~_i - v_i = dt/2 g_i, limited so that dt (v~ - v) stays within the shifting limit.
  Vec correction(const ParticleSet<D>& ps, std::size_t i, double dt) const {
    const auto& g = ps.fields.values(accel_);
    Vec dv;
    for (int a = 0; a < D; ++a) dv[a] = 0.5 * dt * g[D * i + a];
    const double len = dt * dv.norm();
    return len > limit_ ? Vec(dv * (limit_ / len)) : dv;
  }

  double pb_, limit_;
  int lambda_ = -1, accel_ = -1, normal_ = -1;
  std::vector<MatD<D>> A_;
};

}  // namespace splat
