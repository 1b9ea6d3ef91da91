#pragma once
// Tartakovsky & Meakin (2005) pairwise surface-tension force (PairForces.h), the calibrated
// alternative to the study's LJ force: a_i += (1/m_i) sum_j s_ij cos(3 pi r/(2R)) x_ij/r, r < R,
// with s_ij = s between fluid particles and adhesion x s between fluid and wall (substrate.adhesion
// sets the wetting). Momentum-conserving between fluid particles.
// Its mechanical pressure correction, the field "PairVirialPressure" (kPairVirialPressureField, not
// exported): the pair force's own virial (Irving-Kirkwood) p_vir,i = rho_i/(2 D m_i) sum_j F_ij . x_ij.
// The force puts a lattice pressure into the EOS pressure that its virial cancels, so the
// mechanical pressure p + p_vir carries the capillary jump (the calibration, solver/app/Calibration.h).
#include <cmath>
#include <string>

#include "physics/PhysicsModel.h"
#include "physics/surface/PairForces.h"
#include "physics/surface/SurfaceStrength.h"

namespace splat {

template <int D, class K>
class PairwiseCosine final : public PhysicsModel<D, K> {
 public:
  using Context = ModelContext<D, K>;
  using Vec = VecD<D>;

  explicit PairwiseCosine(const Case& c)
      : range_(c.physics.lj_cutoff_ratio * c.smoothingLength()),
        adhesion_(c.substrate.adhesion),
        coef_(c.time.capillary_coefficient),
        rho0_(c.material.density),
        h_(c.smoothingLength()) {
    if (range_ > 2.0 * c.smoothingLength() * (1.0 + 1e-12))
      throw CaseError(c.source_file, 0, "physics.lj_cutoff_ratio",
                      "the pair force range must lie within the kernel support (at most 2)");
    st_ = resolveSurfaceStrength(c, cosineContinuumSigma(D, range_, c.numerics.spacing));
  }

  std::string name() const override { return "surface/pairwise_cosine"; }

  void initialise(Context& ctx) override {
    const bool exported = false;  // a diagnostic of the calibration, not part of the frame contract
    virial_ = ctx.particles.addField(kPairVirialPressureField, 0.0, 1, ArrayType::Float64, exported);
  }

  void addForces(Context& ctx) override {
    auto& ps = ctx.particles;
    const PairLoop<D> loop(ps, ctx.search);
    const double s = st_.strength, R = range_, R2 = R * R;
    auto& virial = ps.fields.values(virial_);
    loop.forEachFluid([&](std::size_t i) {
      Vec f = Vec::Zero();
      double vir = 0.0;  // sum_j F_ij . x_ij
      loop.forEachNeighbour(i, [&](const Pair<D>& p) {
        if (p.r2 >= R2) return;
        const double sij = p.wall ? adhesion_ * s : s;
        const double F = sij * cosinePairForce(p.r, R);
        f += (F / p.r) * p.d;
        vir += F * p.r;
      });
      ps.a[i] += f / ps.m[i];
      virial[i] = vir * (ps.rho[i] / (2.0 * D * ps.m[i]));
    });
  }

  DtLimit dtLimit(const Context& ctx) const override {
    if (!(st_.sigma > 0) || allFluidFrozen(ctx.particles))
      return {"capillary", std::numeric_limits<double>::infinity()};
    return {"capillary", capillaryDtLimit(coef_, rho0_, h_, st_.sigma)};
  }

 private:
  double range_, adhesion_, coef_, rho0_, h_;
  SurfaceStrength st_;
  int virial_ = -1;  ///< field index of kPairVirialPressureField
};

}  // namespace splat
