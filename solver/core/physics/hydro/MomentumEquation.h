#pragma once
// The momentum equation, Eq. 2 and its companions, as one gather pass over the fluid particles:
//   a_i = g + sum over the case's terms of their pair contributions (+ their per-particle parts).
// The terms are small types (MomentumTerm.h), each in a file named after its method; the case
// turns each on or off (configure) and the pass folds over those that are on, so one pass serves
// every combination; the combinations of the shipped cases are compiled on their own (CompiledTermSets).
// To add a term: write its file and add it to MomentumEquation below.
#include <array>
#include <tuple>
#include <type_traits>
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

/// A set of momentum terms, by name (MomentumEquation.h compiles its pass for the sets below).
template <template <int, class> class... Ts>
struct TermSet {};

/// The term sets of the shipped cases. When the case turns on exactly one of these sets, the pass
/// runs a copy compiled for it, with no per-pair flag and no work for the terms that are off; any
/// other combination runs the flagged pass, measured ~20 % slower (docs/performance.md, "A term
/// that is off"). Add a set here when a case family becomes common.
using CompiledTermSets = std::tuple<
    // the dam breaks (cases/bench, cases/validation): pressure, artificial viscosity
    TermSet<SymmetricPressure, ArtificialViscosity, WallRepulsion>,
    // the coherent film (cases/ysz-*-45deg.toml and the validation impacts): Morris viscosity, no slip
    TermSet<SymmetricPressure, WallRepulsion, NoSlipWallTraction, MorrisViscosity>,
    // the study's numerics (model = "as_published"): the Eq. 3 stress, no slip
    TermSet<SymmetricPressure, WallRepulsion, NoSlipWallTraction, NewtonianStressViscosity>>;

template <int D, class K, template <int, class> class... Terms>
class MomentumEquationOf {
 public:
  using Vec = VecD<D>;

  void configure(const Case& c, const TaitEos& eos, const K& kernel, const Vec& gravity) {
    gravity_ = gravity;
    skip_idle_ = c.numerics.skip_idle;
    std::apply([&](auto&... t) { (t.configure(c, eos, kernel), ...); }, terms_);
    compiled_set_ = compiledSet();  // the terms' flags are set here and only here
  }
  template <template <int, class> class T>
  T<D, K>& term() {
    return std::get<T<D, K>>(terms_);
  }
  template <template <int, class> class T>
  bool isOn() const {
    return std::get<T<D, K>>(terms_).on;
  }
  /// Whether the terms that are on form one of the CompiledTermSets (the pass without flags).
  bool compiled() const { return compiled_set_ >= 0; }

  /// a_i of every fluid particle; 0 for a frozen one when numerics.skip_idle (the kicks and the
  /// drift pass it by, and no rate reads it: its work terms and continuity rates take a = 0).
  void evaluate(ParticleSet<D>& ps, const PairLoop<D>& loop, const K& kernel, const MomentumInputs<D>& in) {
    prepare(in);
    if (compiled_set_ < 0)
      return run<kFlagged>(ps, loop, kernel, std::make_index_sequence<sizeof...(Terms)>{});
    forEachSet([&](auto tag, int k) {
      if (k == compiled_set_)
        run<decltype(tag)::mask>(ps, loop, kernel, std::make_index_sequence<sizeof...(Terms)>{});
    });
  }
  /// The flagged pass whatever terms are on (tests and benchmarks compare the two).
  void evaluateFlagged(ParticleSet<D>& ps, const PairLoop<D>& loop, const K& kernel,
                       const MomentumInputs<D>& in) {
    prepare(in);
    run<kFlagged>(ps, loop, kernel, std::make_index_sequence<sizeof...(Terms)>{});
  }

 private:
  static constexpr unsigned kFlagged = ~0u;  ///< the pass that reads each term's flag per pair

  void prepare(const MomentumInputs<D>& in) {
    std::apply([&](auto&... t) { ((t.on ? t.prepare(in) : void()), ...); }, terms_);
  }

  /// Position of term T in Terms (sizeof...(Terms): absent).
  template <template <int, class> class T>
  static constexpr unsigned indexOf() {
    constexpr bool same[] = {std::is_same_v<T<D, K>, Terms<D, K>>..., false};
    for (unsigned k = 0; k < sizeof...(Terms); ++k)
      if (same[k]) return k;
    return sizeof...(Terms);
  }
  /// The bits of a term set (0 when one of its terms is not registered here).
  template <template <int, class> class... Ts>
  static constexpr unsigned maskOf(TermSet<Ts...>) {
    constexpr unsigned idx[] = {indexOf<Ts>()..., 0u};
    unsigned m = 0;
    for (std::size_t k = 0; k < sizeof...(Ts); ++k) {
      if (idx[k] >= sizeof...(Terms)) return 0;
      m |= 1u << idx[k];
    }
    return m;
  }
  template <unsigned M>
  struct MaskTag {
    static constexpr unsigned mask = M;
  };
  /// f(MaskTag<mask of set k>, k) for each compiled set that applies here.
  template <class F>
  static void forEachSet(F&& f) {
    forEachSetOf(f, CompiledTermSets{}, std::make_index_sequence<std::tuple_size_v<CompiledTermSets>>{});
  }
  template <class F, class... Sets, std::size_t... S>
  static void forEachSetOf(F& f, std::tuple<Sets...>, std::index_sequence<S...>) {
    ((maskOf(Sets{}) != 0 ? f(MaskTag<maskOf(Sets{})>{}, static_cast<int>(S)) : void()), ...);
  }
  unsigned onMask() const {
    unsigned m = 0, k = 0;
    std::apply([&](const auto&... t) { ((m |= (t.on ? 1u : 0u) << k++), ...); }, terms_);
    return m;
  }
  int compiledSet() const {
    const unsigned on = onMask();
    int found = -1;
    forEachSet([&](auto tag, int k) {
      if (found < 0 && decltype(tag)::mask == on) found = k;
    });
    return found;
  }

  template <unsigned Mask, std::size_t... I>
  void run(ParticleSet<D>& ps, const PairLoop<D>& loop, const K& kernel, std::index_sequence<I...>) const {
    // Term I runs when compiled in (Mask) and, in the flagged pass only, when on.
    constexpr std::array<bool, sizeof...(Terms)> in{(Mask == kFlagged || ((Mask >> I) & 1u) != 0)...};
    const std::array<bool, sizeof...(Terms)> on{(Mask != kFlagged || std::get<I>(terms_).on)...};
    loop.forEachFluid([&](std::size_t i) {
      if (skip_idle_ && ps.frozen[i]) {
        ps.a[i].setZero();
        return;
      }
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
        (((in[I] && on[I]) ? std::get<I>(terms_).pair(mp, s, acc) : void()), ...);
        acc -= (mp.mj * s) * gradW;
      });
      (((in[I] && on[I]) ? std::get<I>(terms_).particle(i, acc) : void()), ...);
      ps.a[i] = acc;
    });
  }

  Vec gravity_ = Vec::Zero();
  bool skip_idle_ = true;
  int compiled_set_ = -1;  ///< the CompiledTermSets entry the case's terms form (-1: the flagged pass)
  std::tuple<Terms<D, K>...> terms_;
};

/// The registered momentum terms (order = summation order of a pair's contributions).
template <int D, class K>
using MomentumEquation =
    MomentumEquationOf<D, K, SymmetricPressure, RiemannPressure, ArtificialViscosity, ArtificialStress,
                       WallRepulsion, NoSlipWallTraction, NewtonianStressViscosity, MorrisViscosity>;

}  // namespace splat
