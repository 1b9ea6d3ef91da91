#pragma once
// The substrate's slab of wall particles: z in [-depth, 0] over |x_a| <= half_extent[a] (internal
// axes). No fluid particle may pass it (StabilityGuard.h); the plane repulsion acts over it.
#include "particles/ParticleSet.h"

namespace splat {

template <int D>
struct SubstrateSlab {
  bool enabled = false;
  double depth = 0.0;                     ///< wall thickness below z = 0, m
  VecD<D> half_extent = VecD<D>::Zero();  ///< lateral half sizes (last component unused), m
};

}  // namespace splat
