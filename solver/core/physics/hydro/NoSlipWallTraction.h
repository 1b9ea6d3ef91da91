#pragma once
// The no-slip wall's viscous traction, for both viscosity models: the Morris pair form with the
// Adami ghost velocity (Adami, Hu & Adams 2012, Eqs. 23-24) and the fluid's mu on both sides (a
// wall has no stress of its own):
//   a_i += m_j 2 mu_i x_ij . grad_i W_ij / ((r^2 + eta^2) rho_i rho_j) (v_i - v_ghost,j).
// Eq. 3's tau is a two-pass gradient that cannot see a 2 dx zig-zag, so closing the wall with
// tau_j = tau_i would drive one (docs/validation.md, shear flows). The energy equation turns this
// traction's work into heat with the same function.
#include "case/Case.h"
#include "physics/TaitEos.h"
#include "physics/hydro/MomentumTerm.h"

namespace splat {

/// Acceleration of fluid particle i by no-slip wall particle j (vg = v_i - v_ghost,j).
template <class Vec>
SPLAT_INLINE Vec noSlipWallAcceleration(double mj, double mui, double F, double r2, double eta2, double rhoi,
                                        double rhoj, const Vec& vg) {
  return (mj * 2.0 * mui * F * r2 / ((r2 + eta2) * rhoi * rhoj)) * vg;
}

template <int D, class K>
class NoSlipWallTraction : public MomentumTerm<D> {
 public:
  void configure(const Case& c, const TaitEos&, const K& kernel) {
    this->on = c.substrate.condition == WallCondition::NoSlip && c.numerics.viscosity != ViscosityModel::None;
    eta2_ = 0.01 * kernel.h() * kernel.h();
  }
  void prepare(const MomentumInputs<D>& in) { v_ = in.ps.v.data(); }
  SPLAT_INLINE void pair(const MomentumPair<D>& p, double&, VecD<D>& acc) const {
    if (!p.wall) return;
    acc += noSlipWallAcceleration(p.mj, p.mui, p.F, p.r2, eta2_, p.rhoi, p.rhoj, VecD<D>(p.vi - v_[p.j]));
  }

 private:
  double eta2_ = 0;
  const VecD<D>* v_ = nullptr;  ///< walls: the ghost velocity (AdamiWalls.h)
};

}  // namespace splat
