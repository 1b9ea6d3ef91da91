#pragma once
// The momentum equation, Eq. 2 and its companions, as one gather pass over the fluid particles:
//   a_i = g + sum over the case's terms of their pair contributions (+ their per-particle parts).
// The terms are small types (MomentumTerm.h), each in a file named after its method; the case
// turns each on or off (configure) and the pass folds over those that are on, so one pass serves
// every combination. To add a term: write its file and add it to MomentumTerms below.
#include <array>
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
#include "physics/hydro/RiemannPressure.h"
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
    run(ps, loop, kernel, std::make_index_sequence<sizeof...(Terms)>{});
  }

 private:
  template <std::size_t... I>
  void run(ParticleSet<D>& ps, const PairLoop<D>& loop, const K& kernel, std::index_sequence<I...>) const {
    const std::array<bool, sizeof...(Terms)> on{std::get<I>(terms_).on...};  // hoisted out of the pair loop
    loop.forEachFluid([&](std::size_t i) {
      const Vec vi = ps.v[i];
      const double rhoi = ps.rho[i], mui = ps.mu[i];
      Vec acc = gravity_;
      loop.forEachNeighbour(i, [&](const Pair<D>& p) SPLAT_INLINE_LAMBDA {
        const double F = kernel.gradFactor(p.r);
        const Vec gradW = F * p.d;
        const Vec vij =
            vi - (p.wall ? ps.vwall[p.j] : ps.v[p.j]);  // physical: walls at their prescribed speed
        const MomentumPair<D> mp{i,   p.j,          p.wall, p.d,  p.r2,        p.r,       F,  gradW,
                                 vij, vij.dot(p.d), vi,     rhoi, ps.rho[p.j], ps.m[p.j], mui};
        double s = 0.0;  // the terms of the form -m_j s grad_i W_ij share one vector update
        ((on[I] ? std::get<I>(terms_).pair(mp, s, acc) : void()), ...);
        acc -= (mp.mj * s) * gradW;
      });
      ((on[I] ? std::get<I>(terms_).particle(i, acc) : void()), ...);
      ps.a[i] = acc;
    });
  }

  Vec gravity_ = Vec::Zero();
  std::tuple<Terms<D, K>...> terms_;
};

/// The registered momentum terms (order = summation order of a pair's contributions).
template <int D, class K>
using MomentumEquation =
    MomentumEquationOf<D, K, SymmetricPressure, RiemannPressure, ArtificialViscosity, ArtificialStress,
                       WallRepulsion, NoSlipWallTraction, NewtonianStressViscosity, MorrisViscosity>;

}  // namespace splat
