#pragma once
// delta+-SPH particle shifting (Sun, Colagrossi, Marrone & Zhang 2017, CMAME 315:25, Eq. 9) with the
// free-surface detection of Marrone et al. (2010): the particles drift with the flow and are then
// moved by a small Fickian shift that keeps their distribution regular (no voids, no clumps, no
// tensile pairing), made tangential near the free surface so that the surface does not inflate.
//   dr_i = -C (2h)^2 (|v|max dt / h) sum_j [1 + R (W_ij/W(dx))^n] grad_i W_ij V_j,  R = 0.2, n = 4,
// C = numerics.shifting_coefficient (1: the paper's CFL Ma), |dr_i| <= numerics.shifting_limit dx.
// The free surface (FreeSurfaceRegion.h): in the surface region of Sun et al. 2017 (lambda_i < 0.75, or a
// surface particle, lambda_j < 0.4, within the support) the shift is projected on the surface, (I - n n)
// dr_i; in the bulk the full shift.
// A truncated support reads as a concentration deficit, so a full shift there pushes particles out
// and inflates the liquid (TrixiParticles PR #1195); the region of one support keeps the surface.
// A flat surface row reads lambda ~ 0.5 (tangential by lambda < 0.75; ParticleShiftingTest.cpp);
// counting it as a surface particle (threshold 0.55, so the whole support below a flat surface
// shifts tangentially) measured worse on the VOF impacts (docs/physics-models.md, "Coherent film").
// The shift is quasi-Lagrangian: density and
// velocity are carried unchanged (the paper's choice; no ALE correction terms).
// Stages: beforeForces (fresh neighbour lists at x_{n+1}) computes lambda, n and the shift direction;
// the next step's afterDrift applies it after the drift, as the drift's own correction (the order of
// DualSPHysics: the shift of step n comes from the force loop of step n). The indicator is the field
// "SurfaceIndicator" (exported: the free surface in ParaView; the tensile control reads it).
#include <algorithm>
#include <cmath>
#include <string>

#include "physics/PairLoop.h"
#include "physics/PhysicsModel.h"
#include "physics/hydro/FreeSurfaceRegion.h"

namespace splat {

template <int D, class K>
class ParticleShifting final : public PhysicsModel<D, K> {
 public:
  using Vec = VecD<D>;
  using Context = ModelContext<D, K>;
  static constexpr double kSurface = kFreeSurfaceLambda;  ///< lambda below: a free-surface particle
  static constexpr double kBulk = kBulkLambda;            ///< lambda from: the bulk (full shift)

  explicit ParticleShifting(const Case& c)
      : coefficient_(c.numerics.shifting_coefficient),
        limit_(c.numerics.shifting_limit * c.numerics.spacing),
        dx_(c.numerics.spacing),
        h_(c.smoothingLength()) {}

  std::string name() const override { return "hydro/delta_plus_shifting"; }

  void initialise(Context& ctx) override {
    auto& ps = ctx.particles;
    lambda_ = ps.addField("SurfaceIndicator", 1.0, 1, ArrayType::Float64, true);
    direction_ = ps.addField("ShiftDirection", 0.0, D, ArrayType::Float64, false);
    normal_ = ps.addField("SurfaceNormal", 0.0, D, ArrayType::Float64, false);
    w_dx_ = ctx.kernel.W(dx_);
  }

  void beforeForces(Context& ctx) override {
    auto& ps = ctx.particles;
    const PairLoop<D> loop(ps, ctx.search);
    const auto& kernel = ctx.kernel;
    auto& lambda = ps.fields.values(lambda_);
    auto& dir = ps.fields.values(direction_);
    auto& nrm = ps.fields.values(normal_);
    const double inv_wdx = 1.0 / w_dx_;
    // The raw shift direction: sum_j [1 + R (W_ij/W(dx))^4] grad_i W_ij V_j (its scale in afterDrift).
    surfaceAwareDirection<D>(ps, loop, kernel, lambda, nrm, dir,
                             [&](std::size_t, const Pair<D>& p, const Vec& gv) {
                               const double w = kernel.W(p.r) * inv_wdx, w2 = w * w;
                               return Vec((1.0 + 0.2 * w2 * w2) * gv);
                             });
  }

  void afterDrift(Context& ctx) override {
    auto& ps = ctx.particles;
    const long nf = static_cast<long>(ps.fluidCount());
    const double vmax =
        std::sqrt(maxOverParticles(0, nf, [&](std::size_t i) { return ps.v[i].squaredNorm(); }));
    const double scale = -coefficient_ * 4.0 * h_ * vmax * ctx.dt;  // -C (2h)^2 |v|max dt / h
    const auto& dir = ps.fields.values(direction_);
    const auto& grid = ctx.search.grid();
    forEachParticle(0, nf, [&](std::size_t i) {
      if (ps.frozen[i]) return;
      Vec dr;
      for (int a = 0; a < D; ++a) dr[a] = scale * dir[D * i + a];
      const double len = dr.norm();
      if (len > limit_) dr *= limit_ / len;
      ps.x[i] += dr;
      if (grid.anyPeriodic()) grid.wrap(ps.x[i]);
    });
  }

 private:
  double coefficient_, limit_, dx_, h_;
  double w_dx_ = 1.0;
  int lambda_ = -1, direction_ = -1, normal_ = -1;
};

}  // namespace splat
