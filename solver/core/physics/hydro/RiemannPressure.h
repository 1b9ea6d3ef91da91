#pragma once
// The pressure term of Zhang, Hu & Adams (2017, JCP 340:439): each pair solves the linearised
// acoustic Riemann problem along its line, left state i, right state j, e = x_ji/r:
//   P* = (z_j p_i + z_i p_j)/(z_i + z_j) + z_i z_j/(z_i + z_j) u beta,   z = rho c0,
//   u = (v_i - v_j).e = -v_ij.x_ij/r (> 0 when the pair approaches),
//   beta = min(eta max(u, 0)/c0, 1), eta = 3 (the low-dissipation limiter: dissipation only under
//   compression, and at most the full acoustic jump), and
//   a_i -= sum_j m_j 2 P*/(rho_i rho_j) grad_i W_ij.
// Without the jump and at equal densities this is the symmetric form (p_i + p_j)/rho^2 of Eq. 2;
// the jump replaces artificial viscosity. Symmetric in i and j, so momentum is conserved. Walls:
// the wall particle's extrapolated pressure (AdamiWalls.h) with the same tension floor as
// SymmetricPressure.h (numerics.wall_tension) and no jump: SPHinXsys takes a wall's jump along the
// wall normal, which wall particles here do not carry, and along the pair line a film sliding at
// 60 m/s over a no-slip wall reads its slip as compression (SlidingFilm: mean speed -76 % at 20 us
// with the jump on wall pairs). numerics.pressure_term = "riemann".
#include <algorithm>
#include <vector>

#include "case/Case.h"
#include "physics/TaitEos.h"
#include "physics/hydro/MomentumTerm.h"

namespace splat {

template <int D, class K>
class RiemannPressure : public MomentumTerm<D> {
 public:
  static constexpr double kLimiter = 3.0;  ///< eta of the limiter (Zhang, Hu & Adams 2017)

  void configure(const Case& c, const TaitEos& eos, const K&) {
    this->on = c.numerics.pressure_term == PressureTerm::Riemann;
    c0_ = eos.soundSpeed();
    wall_push_only_ = !c.numerics.wall_tension;
  }
  void prepare(const MomentumInputs<D>& in) { p_ = &in.ps.p; }
  SPLAT_INLINE void pair(const MomentumPair<D>& q, double& s, VecD<D>&) const {
    double pi = (*p_)[q.i], pj = (*p_)[q.j];
    if (q.wall && wall_push_only_) {
      pi = std::max(pi, 0.0);
      pj = std::max(pj, 0.0);
    }
    const double u = q.wall || !(q.r > 0.0) ? 0.0 : -q.vr / q.r;  // walls: no jump (see the header)
    const double beta = std::min(kLimiter * std::max(u, 0.0) / c0_, 1.0);
    const double zsum = q.rhoi + q.rhoj;  // c0 common to both: z = rho c0
    const double pstar = (q.rhoj * pi + q.rhoi * pj) / zsum + q.rhoi * q.rhoj / zsum * c0_ * u * beta;
    s += 2.0 * pstar / (q.rhoi * q.rhoj);
  }

 private:
  double c0_ = 0.0;
  bool wall_push_only_ = true;  ///< a fluid-wall pair counts negative pressures as 0
  const std::vector<double>* p_ = nullptr;
};

}  // namespace splat
