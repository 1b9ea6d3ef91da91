#pragma once
// The study's Newtonian viscous stress, Eq. 3, from SPH velocity gradients:
//   tau_i = mu_i (G + G^T - 2/3 tr(G) I),  G^ab = sum_j (m_j/rho_j) (v_j - v_i)^a (grad_i W_ij)^b,
// (the 2/3 trace factor is the study's in 2D and 3D alike), and its momentum term, Eq. 2:
//   a_i += sum_j m_j (tau_i/rho_i^2 + tau_j/rho_j^2) . grad_i W_ij   over fluid neighbours.
// The stress is computed once per step (Hydrodynamics.h) for fluid particles only and shared with the
// energy equation's viscous heating; a wall's traction is NoSlipWallTraction.h.
#include <vector>

#include "case/Case.h"
#include "physics/PairLoop.h"
#include "physics/TaitEos.h"
#include "physics/hydro/MomentumTerm.h"

namespace splat {

/// tau of every fluid particle (Eq. 3).
template <int D, class K>
void newtonianStress(const ParticleSet<D>& ps, const PairLoop<D>& loop, const K& kernel,
                     std::vector<MatD<D>>& tau) {
  using Mat = MatD<D>;
  tau.resize(ps.fluidCount());
  loop.forEachFluid([&](std::size_t i) {
    Mat G = Mat::Zero();
    const VecD<D> vi = ps.v[i];
    loop.forEachNeighbour(i, [&](const Pair<D>& p) {
      const double Vj = ps.m[p.j] / ps.rho[p.j];
      G.noalias() += (Vj * kernel.gradFactor(p.r)) * (ps.v[p.j] - vi) * p.d.transpose();
    });
    const double tr = G.trace();
    Mat t = G + G.transpose();
    t.diagonal().array() -= (2.0 / 3.0) * tr;
    tau[i] = ps.mu[i] * t;
  });
}

template <int D, class K>
class NewtonianStressViscosity : public MomentumTerm<D> {
 public:
  void configure(const Case& c, const TaitEos&, const K&) {
    this->on = c.numerics.viscosity == ViscosityModel::NewtonianStress;
  }
  void prepare(const MomentumInputs<D>& in) {
    const auto& ps = in.ps;
    tau_r2_.resize(ps.fluidCount());
    const auto& tau = *in.tau;
    forEachParticle(0, static_cast<long>(ps.fluidCount()),
                    [&](std::size_t i) { tau_r2_[i] = tau[i] * (1.0 / (ps.rho[i] * ps.rho[i])); });
  }
  SPLAT_INLINE void pair(const MomentumPair<D>& p, double&, VecD<D>& acc) const {
    if (p.wall) return;
    acc += p.mj * ((tau_r2_[p.i] + tau_r2_[p.j]) * p.gradW);
  }

 private:
  std::vector<MatD<D>> tau_r2_;  ///< tau/rho^2
};

}  // namespace splat
