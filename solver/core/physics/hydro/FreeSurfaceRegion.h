#pragma once
// The free-surface region of Marrone et al. (2010) / Sun et al. (2017), shared by the two particle-
// regularising corrections (delta+-SPH shifting, ParticleShifting.h; the transport velocity,
// TransportVelocity.h): both push a particle down its concentration gradient, which at a truncated
// support points out of the liquid, so near the surface only the tangential part is kept.
//   lambda_i, the smallest eigenvalue of B_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij (1 in the bulk,
//   ~0.5 at a flat surface, less at corners and for isolated particles; wall particles count as
//   neighbours, so the substrate is no surface);
//   n_i, the normalised -sum_j grad_i W_ij V_j (outward);
//   the surface region: lambda_i < 0.75, or a surface particle (lambda_j < 0.4) within the support.
#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

#include "physics/PairLoop.h"

namespace splat {

constexpr double kFreeSurfaceLambda = 0.4;  ///< lambda below: a free-surface particle
constexpr double kBulkLambda = 0.75;        ///< lambda from: the bulk (the full correction)

/// Smallest eigenvalue of a symmetric 2x2 or 3x3 matrix (the symmetric part of B).
template <int D>
double smallestEigenvalue(const MatD<D>& b) {
  const MatD<D> s = 0.5 * (b + b.transpose());
  if constexpr (D == 2) {
    const double m = 0.5 * (s(0, 0) + s(1, 1));
    const double q = 0.5 * (s(0, 0) - s(1, 1));
    return m - std::sqrt(q * q + s(0, 1) * s(0, 1));
  } else {
    Eigen::SelfAdjointEigenSolver<MatD<D>> es(s, Eigen::EigenvaluesOnly);
    return es.eigenvalues()[0];
  }
}

/// Fills lambda (1 per particle), the outward normal and a correction direction (D per particle):
/// raw(i, pair, grad_i W_ij V_j) summed over the neighbours, then made tangential in the surface region.
template <int D, class K, class Raw>
void surfaceAwareDirection(const ParticleSet<D>& ps, const PairLoop<D>& loop, const K& kernel,
                           std::vector<double>& lambda, std::vector<double>& nrm, std::vector<double>& dir,
                           Raw&& raw) {
  using Vec = VecD<D>;
  // Pass 1: lambda, the outward normal and the raw direction.
  loop.forEachFluid([&](std::size_t i) {
    MatD<D> b = MatD<D>::Zero();
    Vec grad = Vec::Zero(), sum = Vec::Zero();
    loop.forEachNeighbour(i, [&](const Pair<D>& p) {
      const double vj = ps.m[p.j] / ps.rho[p.j];
      const Vec g = (kernel.gradFactor(p.r) * vj) * p.d;  // grad_i W_ij V_j
      b -= p.d * g.transpose();                           // (x_j - x_i) (x) grad_i W_ij V_j
      grad += g;
      sum += raw(i, p, g);
    });
    lambda[i] = smallestEigenvalue<D>(b);
    const Vec n = grad.squaredNorm() > 0.0 ? Vec(-grad.normalized()) : Vec::Zero();
    for (int a = 0; a < D; ++a) {
      dir[D * i + a] = sum[a];
      nrm[D * i + a] = n[a];
    }
  });
  // Pass 2: in the surface region only the tangential part.
  loop.forEachFluid([&](std::size_t i) {
    bool near = lambda[i] < kBulkLambda;
    if (!near)
      loop.forEachNeighbourIndex(i, [&](std::uint32_t j) {
        if (!loop.isWall(j) && lambda[j] < kFreeSurfaceLambda) near = true;
      });
    if (!near) return;
    Vec d, n;
    for (int a = 0; a < D; ++a) {
      d[a] = dir[D * i + a];
      n[a] = nrm[D * i + a];
    }
    d -= n * n.dot(d);
    for (int a = 0; a < D; ++a) dir[D * i + a] = d[a];
  });
}

}  // namespace splat
