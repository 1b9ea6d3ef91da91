#pragma once
// Wall particles after Adami, Hu & Adams (2012), Eqs. 22-27: pressure extrapolated from the fluid
// with the hydrostatic correction, density from the inverse EOS, and a ghost velocity for the
// viscous terms (no-slip: 2 v_wall - v~; free-slip: v~), v~ the kernel average of the fluid velocity.
#include "case/Case.h"
#include "physics/PairLoop.h"
#include "physics/TaitEos.h"

namespace splat {

template <int D, class K>
class AdamiWalls {
 public:
  using Vec = VecD<D>;
  AdamiWalls(const Case& c, const Vec& gravity)
      : no_slip_(c.substrate.condition == WallCondition::NoSlip), gravity_(gravity) {}

  void extrapolate(ParticleSet<D>& ps, const PairLoop<D>& loop, const K& kernel, const TaitEos& eos) const {
    loop.forEachWall([&](std::size_t w) {
      double sw = 0.0, sp = 0.0;
      Vec srx = Vec::Zero(), sv = Vec::Zero();
      loop.forEachNeighbour(w, [&](const Pair<D>& p) {
        if (p.wall) return;              // wall-wall pairs (when listed) do not count
        const double W = kernel.W(p.r);  // p.d = x_w - x_f
        sw += W;
        sp += ps.p[p.j] * W;
        srx += (ps.rho[p.j] * W) * p.d;
        sv += W * ps.v[p.j];
      });
      if (sw > 0.0) {
        // Eq. 27 with a fixed wall (a_w = 0): p_w = (sum p_f W + g . sum rho_f x_wf W) / sum W.
        ps.p[w] = (sp + gravity_.dot(srx)) / sw;
        ps.rho[w] = eos.density(ps.p[w]);
        const Vec vt = sv / sw;
        ps.v[w] = no_slip_ ? Vec(2.0 * ps.vwall[w] - vt) : vt;
      } else {
        ps.p[w] = eos.background();
        ps.rho[w] = eos.rho0();
        ps.v[w] = ps.vwall[w];
      }
    });
  }

  /// Frozen fluid particles (solid acting as wall, physics.solid_pressure = "extrapolated"): their
  /// pressure from the moving fluid around them as for a wall (Eq. 27 without the hydrostatic term),
  /// density from the inverse EOS. Their own continuity density would integrate the shear of the liquid
  /// sliding over them as compression: measured up to 1e8 Pa in a frozen row under a 45 deg lamella,
  /// against +-2e6 Pa in the sliding film, enough to lift the film off.
  void extrapolateFrozen(ParticleSet<D>& ps, const PairLoop<D>& loop, const K& kernel,
                         const TaitEos& eos) const {
    loop.forEachFluid([&](std::size_t i) {
      if (!ps.frozen[i]) return;
      double sw = 0.0, sp = 0.0;
      loop.forEachNeighbour(i, [&](const Pair<D>& p) {
        if (p.wall || ps.frozen[p.j]) return;
        const double W = kernel.W(p.r);
        sw += W;
        sp += ps.p[p.j] * W;
      });
      ps.p[i] = sw > 0.0 ? sp / sw : eos.background();
      ps.rho[i] = eos.density(ps.p[i]);
    });
  }

 private:
  bool no_slip_;
  Vec gravity_;
};

}  // namespace splat
