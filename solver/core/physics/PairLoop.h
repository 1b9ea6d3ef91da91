#pragma once
// The one loop that runs every particle and pair interaction of the core (density, continuity
// rates, momentum terms, walls, heat, surface tension): it owns the parallel loop over particles,
// its schedule and the walk over a particle's neighbours in their canonical order (ascending
// index, NeighbourSearch.h). Physics is written as the body it runs, per particle and per pair:
//
//   const PairLoop<D> loop(ps, search);
//   loop.forEachFluid([&](std::size_t i) {
//     double rho = ps.m[i] * w0;
//     loop.forEachNeighbour(i, [&](const Pair<D>& p) { rho += ps.m[p.j] * kernel.W(p.r); });
//     ps.rho[i] = rho;
//   });
//
// Bodies write only to particle i (gather form), so the result does not depend on the schedule
// or the thread count. A GPU or distributed back end replaces this class, not the bodies.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "common/Inline.h"
#include "neighbour/NeighbourSearch.h"
#include "particles/ParticleSet.h"

namespace splat {

/// body(i) for i in [first, last), shared out over the threads in equal blocks: the per-particle
/// loops of the core (kicks, drift, EOS, reductions). PairLoop adds the neighbour walk.
template <class Body>
void forEachParticle(long first, long last, Body&& body) {
#pragma omp parallel for schedule(static)
  for (long i = first; i < last; ++i) body(static_cast<std::size_t>(i));
}
/// The largest f(i) over [first, last) (or `init` if none is larger).
template <class F>
double maxOverParticles(long first, long last, F&& f, double init = 0.0) {
  double m = init;
#pragma omp parallel for schedule(static) reduction(max : m)
  for (long i = first; i < last; ++i) m = std::max(m, f(static_cast<std::size_t>(i)));
  return m;
}
/// Several maxima in one pass: f(i) returns std::array<double, N>; each component's largest value
/// (or 0 if none is larger).
template <int N, class F>
std::array<double, N> maxesOverParticles(long first, long last, F&& f) {
  double m[N] = {};
#pragma omp parallel for schedule(static) reduction(max : m[:N])
  for (long i = first; i < last; ++i) {
    const std::array<double, N> v = f(static_cast<std::size_t>(i));
    for (int c = 0; c < N; ++c) m[c] = std::max(m[c], v[c]);
  }
  std::array<double, N> out;
  for (int c = 0; c < N; ++c) out[c] = m[c];
  return out;
}
/// The sum of f(i) over [first, last).
template <class F>
double sumOverParticles(long first, long last, F&& f) {
  double s = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : s)
  for (long i = first; i < last; ++i) s += f(static_cast<std::size_t>(i));
  return s;
}

/// One neighbour j of particle i, with what nearly every interaction needs, computed once.
template <int D>
struct Pair {
  std::uint32_t j;  ///< neighbour index
  bool wall;        ///< j is a wall particle
  VecD<D> d;        ///< x_i - x_j (minimum image on periodic axes)
  double r2;        ///< |d|^2
  double r;         ///< |d|
};

template <int D>
class PairLoop {
 public:
  PairLoop(const ParticleSet<D>& ps, const NeighbourSearch<D>& ns)
      : ps_(ps), ns_(ns), nf_(static_cast<long>(ps.fluidCount())), n_(static_cast<long>(ps.size())) {}

  long fluidCount() const { return nf_; }
  long size() const { return n_; }
  bool isWall(std::size_t j) const { return static_cast<long>(j) >= nf_; }

  /// body(i) for every fluid particle.
  template <class Body>
  void forEachFluid(Body&& body) const {
    forEach(0, nf_, body);
  }
  /// body(w) for every wall particle.
  template <class Body>
  void forEachWall(Body&& body) const {
    forEach(nf_, n_, body);
  }
  /// body(i) for i in [first, last). Fluid and wall particles cost differently (a wall's list
  /// holds only fluid neighbours), so a range that spans both is shared out dynamically.
  template <class Body>
  void forEach(long first, long last, Body&& body) const {
    if (first < nf_ && last > nf_) {
#pragma omp parallel for schedule(dynamic, 64)
      for (long i = first; i < last; ++i) body(static_cast<std::size_t>(i));
    } else {
      forEachParticle(first, last, body);
    }
  }
  /// The largest value of f(i) over the fluid particles (0 if none is larger).
  template <class F>
  double maxOverFluid(F&& f) const {
    return maxOverParticles(0, nf_, f);
  }

  /// body(pair) for every neighbour of i, in ascending index (fluid neighbours first).
  template <class Body>
  SPLAT_INLINE void forEachNeighbour(std::size_t i, Body&& body) const {
    const std::uint32_t* nb = ns_.neighbours(i);
    const int cnt = ns_.count(i);
    const auto& grid = ns_.grid();
    const VecD<D> xi = ps_.x[i];
    for (int k = 0; k < cnt; ++k) {
      const std::uint32_t j = nb[k];
      Pair<D> p{j, static_cast<long>(j) >= nf_, grid.separation(xi, ps_.x[j]), 0.0, 0.0};
      p.r2 = p.d.squaredNorm();
      p.r = std::sqrt(p.r2);
      body(static_cast<const Pair<D>&>(p));
    }
  }
  /// Whether pred(j) holds for some neighbour index j of i (stops at the first; no geometry).
  template <class Pred>
  bool anyNeighbourIndex(std::size_t i, Pred&& pred) const {
    const std::uint32_t* nb = ns_.neighbours(i);
    const int cnt = ns_.count(i);
    for (int k = 0; k < cnt; ++k)
      if (pred(nb[k])) return true;
    return false;
  }
  /// body(j) for every neighbour index of i (no geometry: graph walks).
  template <class Body>
  void forEachNeighbourIndex(std::size_t i, Body&& body) const {
    const std::uint32_t* nb = ns_.neighbours(i);
    const int cnt = ns_.count(i);
    for (int k = 0; k < cnt; ++k) body(nb[k]);
  }

 private:
  const ParticleSet<D>& ps_;
  const NeighbourSearch<D>& ns_;
  long nf_, n_;
};

}  // namespace splat
