#pragma once
// Wall particles after Adami, Hu & Adams (2012), Eqs. 22-27: pressure extrapolated from the fluid
// with the hydrostatic correction, density from the inverse EOS, and a ghost velocity for the
// viscous terms (no-slip: 2 v_wall - v~; free-slip: v~), v~ the kernel average of the fluid velocity.
#include "neighbour/NeighbourSearch.h"
#include "physics/HydroSettings.h"
#include "physics/TaitEos.h"

namespace splat {

template <int D, class K>
void extrapolateToWalls(ParticleSet<D>& ps, const NeighbourSearch<D>& ns, const K& kernel, const TaitEos& eos,
                        const HydroSettings<D>& hs) {
  const long nf = static_cast<long>(ps.fluidCount());
  const long n = static_cast<long>(ps.size());
  const auto& grid = ns.grid();
  using Vec = VecD<D>;
#pragma omp parallel for schedule(static)
  for (long w = nf; w < n; ++w) {
    const Vec xw = ps.x[w];
    double sw = 0.0, sp = 0.0;
    Vec srx = Vec::Zero(), sv = Vec::Zero();
    const std::uint32_t* nb = ns.neighbours(w);
    const int cnt = ns.count(w);
    for (int k = 0; k < cnt; ++k) {
      const std::uint32_t f = nb[k];
      if (f >= static_cast<std::uint32_t>(nf)) continue;  // wall-wall pairs (when listed) do not count
      const Vec d = grid.separation(xw, ps.x[f]);         // x_w - x_f
      const double W = kernel.W(d.norm());
      sw += W;
      sp += ps.p[f] * W;
      srx += (ps.rho[f] * W) * d;
      sv += W * ps.v[f];
    }
    if (sw > 0.0) {
      // Adami Eq. 27 with a fixed wall (a_w = 0): p_w = (sum p_f W + g . sum rho_f x_wf W) / sum W.
      ps.p[w] = (sp + hs.gravity.dot(srx)) / sw;
      ps.rho[w] = eos.density(ps.p[w]);
      const Vec vt = sv / sw;
      ps.v[w] = hs.no_slip ? Vec(2.0 * ps.vwall[w] - vt) : vt;
    } else {
      ps.p[w] = eos.background();
      ps.rho[w] = eos.rho0();
      ps.v[w] = ps.vwall[w];
    }
  }
}

}  // namespace splat
