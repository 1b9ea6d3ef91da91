#pragma once
// Summation density, Eq. 1: rho_i = sum_j m_j W_ij over fluid and wall neighbours and i itself.
#include "neighbour/NeighbourSearch.h"

namespace splat {

template <int D, class K>
void summationDensity(ParticleSet<D>& ps, const NeighbourSearch<D>& ns, const K& kernel) {
  const long nf = static_cast<long>(ps.fluidCount());
  const double w0 = kernel.W(0.0);
  const auto& grid = ns.grid();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < nf; ++i) {
    const auto xi = ps.x[i];
    double rho = ps.m[i] * w0;
    const std::uint32_t* nb = ns.neighbours(i);
    const int n = ns.count(i);
    for (int k = 0; k < n; ++k) {
      const std::uint32_t j = nb[k];
      rho += ps.m[j] * kernel.W(grid.separation(xi, ps.x[j]).norm());
    }
    ps.rho[i] = rho;
  }
}

}  // namespace splat
