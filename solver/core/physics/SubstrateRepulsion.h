#pragma once
// The substrate plane z = 0 as a last barrier. Adami wall pressure stops a fluid that presses on the
// wall, but a fast particle with ~0 pressure (the tip of a 300 m/s impact jet) can slip between two
// wall particles, where the nearest one is 0.71 dx (2D) / 0.87 dx (3D) away at z = 0. Fluid
// particles over the substrate with z < r0 = 0.4 dx get a_z += D [(r0/z)^12 - (r0/z)^4] / z
// (Monaghan 1994's boundary force on the distance to the plane), D = (0.1 c0)^2, the design speed
// squared. A fluid row at rest or compressed by 10 % sits at z >= 0.45 dx and feels nothing.
#include <algorithm>
#include <cmath>

#include "particles/ParticleSet.h"
#include "scene/SubstrateSlab.h"

namespace splat {

template <int D>
void substrateRepulsion(ParticleSet<D>& ps, const SubstrateSlab<D>& slab, double dx, double c0) {
  if (!slab.enabled) return;
  const long nf = static_cast<long>(ps.fluidCount());
  const double r0 = 0.4 * dx, Dc = 0.01 * c0 * c0, zfloor = 0.05 * r0;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < nf; ++i) {
    const auto& x = ps.x[i];
    if (!(x[D - 1] < r0) || x[D - 1] < -slab.depth) continue;
    bool over = true;
    for (int a = 0; a < D - 1; ++a) over = over && std::abs(x[a]) <= slab.half_extent[a];
    if (!over) continue;
    const double z = std::max(x[D - 1], zfloor);  // a particle already at z <= 0 is pushed hardest
    const double q = r0 / z, q4 = q * q * q * q;
    ps.a[i][D - 1] += Dc * (q4 * q4 * q4 - q4) / z;
  }
}

}  // namespace splat
