#pragma once
// Monaghan's artificial viscosity (Monaghan 1992): for approaching pairs (v_ij . x_ij < 0)
//   a_i -= m_j (-alpha c0 mu_ij + beta mu_ij^2) / rho_bar grad_i W_ij,  mu_ij = h v_ij.x_ij/(r^2 + eta^2).
#include "case/Case.h"
#include "physics/TaitEos.h"
#include "physics/hydro/MomentumTerm.h"

namespace splat {

template <int D, class K>
class ArtificialViscosity : public MomentumTerm<D> {
 public:
  void configure(const Case& c, const TaitEos& eos, const K& kernel) {
    alpha_ = c.numerics.artificial_viscosity_alpha;
    beta_ = c.numerics.artificial_viscosity_beta;
    this->on = alpha_ > 0.0 || beta_ > 0.0;
    c0_ = eos.soundSpeed();
    h_ = kernel.h();
    eta2_ = 0.01 * h_ * h_;
  }
  void prepare(const MomentumInputs<D>&) {}
  SPLAT_INLINE void pair(const MomentumPair<D>& p, double& s, VecD<D>&) const {
    if (!(p.vr < 0.0)) return;
    const double muij = h_ * p.vr / (p.r2 + eta2_);
    s += (-alpha_ * c0_ * muij + beta_ * muij * muij) / (0.5 * (p.rhoi + p.rhoj));
  }

 private:
  double alpha_ = 0, beta_ = 0, c0_ = 0, h_ = 0, eta2_ = 0;
};

}  // namespace splat
