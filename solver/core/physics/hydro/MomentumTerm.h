#pragma once
// What a term of the momentum equation (MomentumEquation.h) sees: one fluid particle i and one of
// its neighbours j, with the quantities most terms share computed once per pair. A term is a small
// type with
//   void configure(const Case&, const TaitEos&, const K&)  -> sets `on` (the case selects it)
//   void prepare(const MomentumInputs<D>&)                  -> per step, before the pair loop
//   void pair(const MomentumPair<D>&, double& s, VecD<D>& acc) const
//                                                           -> adds its acceleration of i by j: to
//      s, for a term of the form -m_j s grad_i W_ij (one shared vector update), or directly to acc
//   void particle(std::size_t i, VecD<D>& acc) const        -> after the pairs (optional)
// and is registered in MomentumEquation.h's term list.
#include <cstdint>
#include <vector>

#include "common/Inline.h"
#include "particles/ParticleSet.h"

namespace splat {

template <int D>
struct MomentumPair {
  std::size_t i;
  std::uint32_t j;
  bool wall;  ///< j is a wall particle
  VecD<D> d;  ///< x_ij = x_i - x_j
  double r2, r;
  double F;  ///< grad_i W_ij = F x_ij
  VecD<D> gradW;
  VecD<D> vij;  ///< v_i - v_j (a wall moves with its prescribed velocity)
  double vr;    ///< v_ij . x_ij
  VecD<D> vi;
  double rhoi, rhoj, mj, mui;
};

/// Per-step inputs of the momentum equation.
template <int D>
struct MomentumInputs {
  const ParticleSet<D>& ps;
  const std::vector<MatD<D>>* tau;  ///< Eq. 3 stress of the fluid particles (null unless computed)
};

/// Base of the terms: off unless configure() turns it on; no per-particle part.
template <int D>
struct MomentumTerm {
  bool on = false;
  SPLAT_INLINE void particle(std::size_t, VecD<D>&) const {}
};

}  // namespace splat
