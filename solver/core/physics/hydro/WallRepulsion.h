#pragma once
// Safety nets against wall crossing, both Monaghan's (1994) boundary force with exponents 12 and 4
// and strength D = (0.1 c0)^2 (the design speed squared):
//  - pair form, fluid-wall pairs closer than r0 = 0.75 dx: a_i += D [(r0/r)^12 - (r0/r)^4] x_ij / r^2.
//    A resting or compressed fluid row sits >= 0.98 dx from the first wall row, so it acts only on a
//    particle about to cross (an impact jet tip with ~0 pressure that the Adami wall pressure alone
//    does not stop);
//  - plane form, the substrate z = 0: a fast particle can slip between two wall particles, where the
//    nearest is 0.71 dx (2D) / 0.87 dx (3D) away at z = 0; over the substrate, z < r0 = 0.4 dx gives
//    a_z += D [(r0/z)^12 - (r0/z)^4] / z. A row at rest or compressed by 10 % sits at z >= 0.45 dx.
#include <algorithm>
#include <cmath>

#include "case/Case.h"
#include "physics/TaitEos.h"
#include "physics/hydro/MomentumTerm.h"
#include "scene/SubstrateSlab.h"

namespace splat {

template <int D, class K>
class WallRepulsion : public MomentumTerm<D> {
 public:
  void configure(const Case& c, const TaitEos& eos, const K&) {
    this->on = true;  // a safety net: always on, silent unless a particle is about to cross
    const double dx = c.numerics.spacing;
    r0_ = 0.75 * dx;
    plane_r0_ = 0.4 * dx;
    strength_ = 0.01 * eos.soundSpeed() * eos.soundSpeed();
  }
  void setSubstrate(const SubstrateSlab<D>& slab) { slab_ = slab; }
  void prepare(const MomentumInputs<D>& in) { x_ = in.ps.x.data(); }
  SPLAT_INLINE void pair(const MomentumPair<D>& p, double&, VecD<D>& acc) const {
    if (!p.wall || !(p.r < r0_)) return;
    const double q2 = r0_ * r0_ / p.r2, q4 = q2 * q2;
    acc += (strength_ * (q4 * q4 * q4 - q4) / p.r2) * p.d;
  }
  SPLAT_INLINE void particle(std::size_t i, VecD<D>& acc) const {
    if (!slab_.enabled) return;
    const auto& x = x_[i];
    if (!(x[D - 1] < plane_r0_) || x[D - 1] < -slab_.depth) return;
    for (int a = 0; a < D - 1; ++a)
      if (std::abs(x[a]) > slab_.half_extent[a]) return;
    const double z = std::max(x[D - 1], 0.05 * plane_r0_);  // a particle already at z <= 0 is pushed hardest
    const double q = plane_r0_ / z, q4 = q * q * q * q;
    acc[D - 1] += strength_ * (q4 * q4 * q4 - q4) / z;
  }

 private:
  double r0_ = 0, plane_r0_ = 0, strength_ = 0;
  SubstrateSlab<D> slab_;
  const VecD<D>* x_ = nullptr;
};

}  // namespace splat
