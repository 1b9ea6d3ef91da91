#pragma once
// Continuity density, drho_i/dt = sum_j m_j v_ij . grad_i W_ij (fluid and wall neighbours; walls
// move with v_wall), with the optional delta-SPH diffusion of Molteni & Colagrossi (2009), advanced
// like a position in the velocity Verlet (kick-drift-kick) step, so that the step stays
// time-reversible and second order:
//   rho_{n+1} = rho_n + dt/2 [R(x_n, v_{n+1/2}) + R(x_{n+1}, v_{n+1/2})] + dt Delta(x_n, rho_n),
// the trapezoidal rule for the change of sum_j m_j W_ij(x) along the drift x_n -> x_{n+1} at the
// drift velocity v_{n+1/2}. R is linear in v, so R(x_n, v_{n+1/2}) = R(x_n, v_n) + dt/2 R(x_n, a_n):
// both parts are summed at the end of a step on the lists of x_n (they stay valid across a re-sort
// when permuted with the particles), R(x_{n+1}, v_{n+1/2}) after the next neighbour search, before
// the EOS. (The old predictor rho* = rho_n + dt drho_n fed the forces of step n+1 a density that
// lagged the positions: 57 % energy drift in the acoustic sloshing test at CFL 0.25.)
#include <algorithm>
#include <vector>

#include "neighbour/NeighbourSearch.h"
#include "physics/HydroSettings.h"
#include "physics/TaitEos.h"

namespace splat {

/// At x_n: rate_v = R(x_n, v) + Delta (stored in ps.drho), rate_a = R(x_n, a) with a = 0 for frozen
/// fluid and for walls, diffusion = Delta (delta-SPH, fluid pairs only).
template <int D, class K>
void continuityRates(ParticleSet<D>& ps, const NeighbourSearch<D>& ns, const K& kernel, const TaitEos& eos,
                     const HydroSettings<D>& hs, std::vector<double>& rate_a, std::vector<double>& diffusion) {
  using Vec = VecD<D>;
  const long nf = static_cast<long>(ps.fluidCount());
  const auto& grid = ns.grid();
  const double h = kernel.h();
  const double eta2 = 0.01 * h * h;
  const double delta_term = 2.0 * hs.delta * h * eos.soundSpeed();
  const bool diffuse = hs.delta > 0.0;
  const std::uint32_t first_wall = static_cast<std::uint32_t>(nf);
  rate_a.assign(nf, 0.0);
  diffusion.assign(nf, 0.0);
  auto acc = [&](std::size_t j) { return j >= first_wall || ps.frozen[j] ? Vec(Vec::Zero()) : ps.a[j]; };
#pragma omp parallel for schedule(static)
  for (long i = 0; i < nf; ++i) {
    const Vec xi = ps.x[i], vi = ps.v[i], ai = acc(i);
    const double rhoi = ps.rho[i];
    double rv = 0.0, ra = 0.0, rd = 0.0;
    const std::uint32_t* nb = ns.neighbours(i);
    const int cnt = ns.count(i);
    for (int k = 0; k < cnt; ++k) {
      const std::uint32_t j = nb[k];
      const bool wall = j >= first_wall;
      const Vec d = grid.separation(xi, ps.x[j]);
      const double r2 = d.squaredNorm();
      const double F = kernel.gradFactor(std::sqrt(r2));
      const double mj = ps.m[j];
      const Vec vij = wall ? Vec(vi - ps.vwall[j]) : Vec(vi - ps.v[j]);
      rv += mj * F * vij.dot(d);
      ra += mj * F * (ai - acc(j)).dot(d);
      // Delta-SPH, Molteni & Colagrossi (2009): 2 delta h c0 sum_j (rho_i - rho_j) V_j x_ij . grad W / (r^2 + eta^2).
      if (diffuse && !wall) rd += delta_term * (rhoi - ps.rho[j]) * (mj / ps.rho[j]) * F * r2 / (r2 + eta2);
    }
    ps.drho[i] = rv + rd;
    rate_a[i] = ra;
    diffusion[i] = rd;
  }
}

/// After the drift: rho_i += half_dt R(x_{n+1}, v_{n+1/2}) (the second half of the trapezoid).
template <int D, class K>
void completeContinuityDensity(ParticleSet<D>& ps, const NeighbourSearch<D>& ns, const K& kernel, double half_dt) {
  using Vec = VecD<D>;
  const long nf = static_cast<long>(ps.fluidCount());
  const auto& grid = ns.grid();
  const std::uint32_t first_wall = static_cast<std::uint32_t>(nf);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < nf; ++i) {
    const Vec xi = ps.x[i], vi = ps.v[i];
    double rv = 0.0;
    const std::uint32_t* nb = ns.neighbours(i);
    const int cnt = ns.count(i);
    for (int k = 0; k < cnt; ++k) {
      const std::uint32_t j = nb[k];
      const Vec d = grid.separation(xi, ps.x[j]);
      const Vec vij = j >= first_wall ? Vec(vi - ps.vwall[j]) : Vec(vi - ps.v[j]);
      rv += ps.m[j] * kernel.gradFactor(d.norm()) * vij.dot(d);
    }
    ps.rho[i] += half_dt * rv;
  }
}

}  // namespace splat
