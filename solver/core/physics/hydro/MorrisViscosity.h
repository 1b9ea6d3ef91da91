#pragma once
// Laminar viscosity of Morris, Fox & Zhu (1997), Eq. 8, between fluid particles:
//   a_i += sum_j m_j (mu_i + mu_j) x_ij . grad_i W_ij / (rho_i rho_j (r^2 + eta^2)) v_ij,  eta = 0.1 h.
#include "case/Case.h"
#include "physics/TaitEos.h"
#include "physics/hydro/MomentumTerm.h"

namespace splat {

template <int D, class K>
class MorrisViscosity : public MomentumTerm<D> {
 public:
  void configure(const Case& c, const TaitEos&, const K& kernel) {
    this->on = c.numerics.viscosity == ViscosityModel::Morris;
    eta2_ = 0.01 * kernel.h() * kernel.h();
  }
  void prepare(const MomentumInputs<D>& in) { mu_ = in.ps.mu.data(); }
  SPLAT_INLINE void pair(const MomentumPair<D>& p, double&, VecD<D>& acc) const {
    if (p.wall) return;
    acc += (p.mj * (p.mui + mu_[p.j]) * p.F * p.r2 / ((p.r2 + eta2_) * p.rhoi * p.rhoj)) * p.vij;
  }

 private:
  double eta2_ = 0;
  const double* mu_ = nullptr;
};

}  // namespace splat
