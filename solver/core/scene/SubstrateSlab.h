#pragma once
// The substrate as geometry: the rows of wall particles below the plane z = 0 that buildScene()
// places for [substrate]. One place computes its extent and depth; the scene builder, the
// stability guard (sim/StabilityGuard.h), the plane repulsion (physics/hydro/WallRepulsion.h) and
// the ejecta box (physics/phase/EnthalpyPhase.h) all take it from here.
#include <algorithm>
#include <array>
#include <cmath>

#include "case/Case.h"
#include "particles/ParticleSet.h"

namespace splat {

/// The substrate slab a fluid particle must never pass: z in [-depth, 0] over |x_a| <= half_extent[a].
template <int D>
struct SubstrateSlab {
  bool enabled = false;
  int layers = 0;                         ///< rows of wall particles below z = 0
  double depth = 0.0;                     ///< wall thickness below z = 0 (layers x dx), m
  VecD<D> half_extent = VecD<D>::Zero();  ///< lateral half sizes (last component unused), m
};

/// Wall layers needed to cover the kernel support: ceil(support/dx).
inline int wallLayers(double support, double dx) { return static_cast<int>(std::ceil(support / dx - 1e-9)); }

/// Lateral half sizes of the case's substrate, {x, y}: substrate.length/2 and substrate.width/2
/// (y is used in 3D only), each 6 d / 2 when unset (0).
inline std::array<double, 2> substrateHalfExtent(const Case& c) {
  const double d = c.droplet.diameter;
  return {0.5 * (c.substrate.length > 0 ? c.substrate.length : 6 * d),
          0.5 * (c.substrate.width > 0 ? c.substrate.width : 6 * d)};
}

/// The case's substrate slab (disabled when substrate.enabled is false): max(kernel-support layers,
/// substrate.thickness/dx) rows of spacing dx below z = 0 over substrateHalfExtent().
template <int D>
SubstrateSlab<D> substrateSlab(const Case& c, double support) {
  SubstrateSlab<D> s;
  if (!c.substrate.enabled) return s;
  const double dx = c.numerics.spacing;
  s.enabled = true;
  s.layers = std::max(wallLayers(support, dx), static_cast<int>(std::lround(c.substrate.thickness / dx)));
  s.depth = s.layers * dx;
  const std::array<double, 2> half = substrateHalfExtent(c);
  for (int a = 0; a < D - 1; ++a) s.half_extent[a] = half[a];
  return s;
}

}  // namespace splat
