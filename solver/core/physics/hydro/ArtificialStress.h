#pragma once
// Monaghan's artificial stress (Monaghan 2000, isotropic form) against the tensile instability:
//   a_i -= m_j (R_i + R_j) f_ij^4 grad_i W_ij,  R = eps |p|/rho^2 for p < 0 (else 0),  f_ij = W(r)/W(dx).
#include <vector>

#include "case/Case.h"
#include "physics/PairLoop.h"
#include "physics/TaitEos.h"
#include "physics/hydro/MomentumTerm.h"

namespace splat {

template <int D, class K>
class ArtificialStress : public MomentumTerm<D> {
 public:
  void configure(const Case& c, const TaitEos&, const K& kernel) {
    eps_ = c.numerics.artificial_stress;
    this->on = eps_ > 0.0;
    kernel_ = kernel;
    inv_wdx_ = this->on ? 1.0 / kernel.W(c.numerics.spacing) : 0.0;
  }
  void prepare(const MomentumInputs<D>& in) {
    const auto& ps = in.ps;
    R_.resize(ps.size());
    forEachParticle(0, static_cast<long>(ps.size()), [&](std::size_t j) {
      R_[j] = ps.p[j] < 0.0 ? -eps_ * ps.p[j] / (ps.rho[j] * ps.rho[j]) : 0.0;
    });
  }
  SPLAT_INLINE void pair(const MomentumPair<D>& p, double& s, VecD<D>&) const {
    const double f = kernel_.W(p.r) * inv_wdx_;
    const double f2 = f * f;
    s += (R_[p.i] + R_[p.j]) * f2 * f2;
  }

 private:
  double eps_ = 0, inv_wdx_ = 0;
  K kernel_{1.0};
  std::vector<double> R_;
};

}  // namespace splat
