#pragma once
// The study's Newtonian viscous stress, Eq. 3, per fluid particle:
//   tau_i = -sum_j V_j mu_i (v_ij grad_i W^T + grad_i W v_ij^T) + 2/3 (sum_j V_j mu_i v_ij . grad_i W) I,
// V_j = m_j/rho_j, i.e. tau = mu (grad v + grad v^T) - 2/3 mu (div v) I. Wall neighbours enter with
// their ghost velocity (particles.v of a wall). Used by the energy equation's viscous heating.
#include <vector>

#include "neighbour/NeighbourSearch.h"
#include "particles/ParticleSet.h"

namespace splat {

template <int D, class K>
void viscousStress(const ParticleSet<D>& ps, const NeighbourSearch<D>& ns, const K& kernel,
                   std::vector<MatD<D>>& tau) {
  using Vec = VecD<D>;
  using Mat = MatD<D>;
  const long nf = static_cast<long>(ps.fluidCount());
  tau.resize(ps.size());
  const auto& grid = ns.grid();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < nf; ++i) {
    Mat g = Mat::Zero();
    double div = 0.0;
    const std::uint32_t* nb = ns.neighbours(i);
    const int cnt = ns.count(i);
    for (int k = 0; k < cnt; ++k) {
      const std::uint32_t j = nb[k];
      const Vec d = grid.separation(ps.x[i], ps.x[j]);
      const Vec gradW = kernel.gradFactor(d.norm()) * d;
      const Vec vij = ps.v[i] - ps.v[j];
      const double Vj = ps.m[j] / ps.rho[j];
      g -= Vj * vij * gradW.transpose();
      div -= Vj * vij.dot(gradW);
    }
    tau[i] = ps.mu[i] * (g + g.transpose() - (2.0 / 3.0) * div * Mat::Identity());
  }
}

}  // namespace splat
