#pragma once
// The momentum equation, Eq. 2 and its companions, as one gather pass over the fluid particles:
//   a_i = g + sum over the case's terms of their pair contributions (+ their per-particle parts).
// The terms are small types (MomentumTerm.h), each in a file named after its method; the case
// turns each on or off (configure) and the pass folds over those that are on, so one pass serves
// every combination. To add a term: write its file and add it to MomentumTerms below.
#include <tuple>
#include <utility>

#include "case/Case.h"
#include "physics/PairLoop.h"
#include "physics/TaitEos.h"
#include "physics/hydro/ArtificialStress.h"
#include "physics/hydro/ArtificialViscosity.h"
#include "physics/hydro/MomentumTerm.h"
#include "physics/hydro/MorrisViscosity.h"
#include "physics/hydro/NewtonianStress.h"
#include "physics/hydro/NoSlipWallTraction.h"
#include "physics/hydro/SymmetricPressure.h"
#include "physics/hydro/WallRepulsion.h"

namespace splat {

template <int D, class K, template <int, class> class... Terms>
class MomentumEquationOf {
 public:
  using Vec = VecD<D>;

  void configure(const Case& c, const TaitEos& eos, const K& kernel, const Vec& gravity) {
    gravity_ = gravity;
    std::apply([&](auto&... t) { (t.configure(c, eos, kernel), ...); }, terms_);
  }
  template <template <int, class> class T>
  T<D, K>& term() {
    return std::get<T<D, K>>(terms_);
  }
  template <template <int, class> class T>
  bool isOn() const {
    return std::get<T<D, K>>(terms_).on;
  }

  /// a_i of every fluid particle.
  void evaluate(ParticleSet<D>& ps, const PairLoop<D>& loop, const K& kernel, const MomentumInputs<D>& in) {
    std::apply([&](auto&... t) { ((t.on ? t.prepare(in) : void()), ...); }, terms_);
    loop.forEachFluid([&](std::size_t i) {
      MomentumPair<D> mp;
      mp.i = i;
      mp.vi = ps.v[i];
      mp.rhoi = ps.rho[i];
      mp.mui = ps.mu[i];
      Vec acc = gravity_;
      loop.forEachNeighbour(i, [&](const Pair<D>& p) {
        mp.j = p.j;
        mp.wall = p.wall;
        mp.d = p.d;
        mp.r2 = p.r2;
        mp.r = p.r;
        mp.F = kernel.gradFactor(p.r);
        mp.gradW = mp.F * p.d;
        mp.vij = mp.vi - (p.wall ? ps.vwall[p.j] : ps.v[p.j]);  // physical: walls at their prescribed speed
        mp.vr = mp.vij.dot(p.d);
        mp.rhoj = ps.rho[p.j];
        mp.mj = ps.m[p.j];
        std::apply([&](const auto&... t) { ((t.on ? t.pair(mp, acc) : void()), ...); }, terms_);
      });
      std::apply([&](const auto&... t) { ((t.on ? t.particle(i, acc) : void()), ...); }, terms_);
      ps.a[i] = acc;
    });
  }

 private:
  Vec gravity_ = Vec::Zero();
  std::tuple<Terms<D, K>...> terms_;
};

/// The registered momentum terms (order = summation order of a pair's contributions).
template <int D, class K>
using MomentumEquation = MomentumEquationOf<D, K, SymmetricPressure, ArtificialViscosity, ArtificialStress,
                                            WallRepulsion, NoSlipWallTraction, NewtonianStressViscosity,
                                            MorrisViscosity>;

}  // namespace splat
