#pragma once
// The study's pressure term, Eq. 2: a_i -= sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij.
// A wall only pushes: in a fluid-wall pair negative pressures count as 0, so that tension (a
// free-surface deficit, a rebounding drop) never pulls fluid into the substrate; adhesion is the
// surface-tension models' job.
#include <algorithm>
#include <vector>

#include "case/Case.h"
#include "physics/PairLoop.h"
#include "physics/TaitEos.h"
#include "physics/hydro/MomentumTerm.h"

namespace splat {

template <int D, class K>
class SymmetricPressure : public MomentumTerm<D> {
 public:
  void configure(const Case& c, const TaitEos&, const K&) {
    this->on = c.numerics.pressure_term == PressureTerm::Symmetric;
  }
  void prepare(const MomentumInputs<D>& in) {
    const auto& ps = in.ps;
    pr2_.resize(ps.size());  // once per particle, not per pair
    forEachParticle(0, static_cast<long>(ps.size()),
                    [&](std::size_t j) { pr2_[j] = ps.p[j] / (ps.rho[j] * ps.rho[j]); });
  }
  SPLAT_INLINE void pair(const MomentumPair<D>& p, double& s, VecD<D>&) const {
    s += p.wall ? std::max(pr2_[p.i], 0.0) + std::max(pr2_[p.j], 0.0) : pr2_[p.i] + pr2_[p.j];
  }

 private:
  std::vector<double> pr2_;  ///< p/rho^2
};

}  // namespace splat
