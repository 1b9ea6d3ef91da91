#pragma once
// The study's Lennard-Jones surface tension, Eqs. 4-5: the potential field
//   phi_i = sum_{j, r < r_c} 4 eps [(s_r/r)^12 - (s_r/r)^6],  s_r = lj_sigma_ratio dx, r_c = lj_cutoff_ratio
//   h,
// and the force f_i = -grad phi_i, here in the symmetric (momentum-conserving) SPH form
//   f_i = -sum_j (V_i phi_i + V_j phi_j) grad_i W_ij,  V = m/rho,  a_i = f_i/m_i.
// Wall neighbours enter phi_i with the factor substrate.adhesion and take phi_j = phi_i.
// epsilon is given directly or derived from material.surface_tension through the calibration
// (docs/physics-models.md: the potential is strongly repulsive at nearest neighbours, minimum at 1.12 s_r).
#include <cmath>
#include <string>
#include <vector>

#include "physics/PhysicsModel.h"
#include "physics/surface/PairForces.h"
#include "physics/surface/SurfaceStrength.h"

namespace splat {

template <int D, class K>
class LennardJones final : public PhysicsModel<D, K> {
 public:
  using Context = ModelContext<D, K>;
  using Vec = VecD<D>;

  explicit LennardJones(const Case& c)
      : sigma_r_(c.physics.lj_sigma_ratio * c.numerics.spacing),
        cutoff_(c.physics.lj_cutoff_ratio * c.smoothingLength()),
        adhesion_(c.substrate.adhesion),
        coef_(c.time.capillary_coefficient),
        rho0_(c.material.density),
        h_(c.smoothingLength()),
        st_(resolveSurfaceStrength(c, 0.0)) {}

  std::string name() const override { return "surface/lennard_jones"; }

  void addForces(Context& ctx) override {
    auto& ps = ctx.particles;
    const PairLoop<D> loop(ps, ctx.search);
    const double eps = st_.strength, rc2 = cutoff_ * cutoff_;
    phi_.assign(ps.fluidCount(), 0.0);
    // The potential field phi_i (Eq. 4), then the symmetric force (Eq. 5 form).
    loop.forEachFluid([&](std::size_t i) {
      double phi = 0.0;
      loop.forEachNeighbour(i, [&](const Pair<D>& p) {
        if (p.r2 >= rc2) return;
        const double e = ljPotential(p.r, sigma_r_, eps);
        phi += p.wall ? adhesion_ * e : e;
      });
      phi_[i] = phi;
    });
    loop.forEachFluid([&](std::size_t i) {
      const double Vphi_i = ps.m[i] / ps.rho[i] * phi_[i];
      Vec f = Vec::Zero();
      loop.forEachNeighbour(i, [&](const Pair<D>& p) {
        const Vec gradW = ctx.kernel.gradFactor(p.r) * p.d;
        const double Vj = ps.m[p.j] / ps.rho[p.j];
        const double w = p.wall ? adhesion_ * (Vphi_i + Vj * phi_[i]) : Vphi_i + Vj * phi_[p.j];
        f -= w * gradW;
      });
      ps.a[i] += f / ps.m[i];
    });
  }

  DtLimit dtLimit(const Context& ctx) const override {
    if (!(st_.sigma > 0) || allFluidFrozen(ctx.particles))
      return {"capillary", std::numeric_limits<double>::infinity()};
    return {"capillary", capillaryDtLimit(coef_, rho0_, h_, st_.sigma)};
  }

 private:
  double sigma_r_, cutoff_, adhesion_, coef_, rho0_, h_;
  SurfaceStrength st_;
  std::vector<double> phi_;
};

}  // namespace splat
