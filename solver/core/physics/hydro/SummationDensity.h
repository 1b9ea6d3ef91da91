#pragma once
// Summation density, Eq. 1: rho_i = sum_j m_j W_ij over fluid and wall neighbours and i itself,
// with its free-surface treatment: within a support of a free surface Eq. 1 misses the empty side
// and gives rho < rho0 with no compression; the Tait EOS would turn that geometric deficit into a
// tension of up to -B = -rho0 c0^2/7 that makes a drop at rest explode and pulls it into walls, so
// the EOS sees max(rho, rho0) (and numerics.cavitation_pressure changes nothing: p >= p_b already).
#include <algorithm>

#include "physics/hydro/DensityFormulation.h"

namespace splat {

template <int D, class K>
class SummationDensity final : public DensityFormulation<D, K> {
 public:
  std::string name() const override { return "density/summation"; }
  void afterSearch(ParticleSet<D>& ps, const PairLoop<D>& loop, const K& kernel, double) override {
    const double w0 = kernel.W(0.0);
    loop.forEachFluid([&](std::size_t i) {
      if (this->skipped(ps, i)) return;
      double rho = ps.m[i] * w0;
      loop.forEachNeighbour(i, [&](const Pair<D>& p) { rho += ps.m[p.j] * kernel.W(p.r); });
      ps.rho[i] = rho;
    });
  }
  void pressures(ParticleSet<D>& ps, const TaitEos& eos) const override {
    const double rho0 = eos.rho0();
    forEachParticle(0, static_cast<long>(ps.fluidCount()),
                    [&](std::size_t i) { ps.p[i] = eos.pressure(std::max(ps.rho[i], rho0)); });
  }
};

}  // namespace splat
