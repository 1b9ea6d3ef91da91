#pragma once
// The two sets of axes: frame axes (case files, frames, diagnostics: x, y, z with z up; a 2D run
// lies in the x-z plane) and the solver's internal axes (D components, the last one up: 2D (x, z),
// 3D (x, y, z)). These two functions are the only place that maps between them.
#include <array>

#include "particles/ParticleSet.h"

namespace splat {

/// Frame axes -> internal axes (2D: (x, y, z) -> (x, z); y is dropped).
template <int D>
VecD<D> toInternal(const std::array<double, 3>& f) {
  VecD<D> v;
  if constexpr (D == 2)
    v << f[0], f[2];
  else
    v << f[0], f[1], f[2];
  return v;
}

/// Internal axes -> frame axes, written to out[0..2] (2D: (x, z) -> (x, 0, z)).
template <int D>
void toFrame(const VecD<D>& v, double* out) {
  if constexpr (D == 2) {
    out[0] = v[0];
    out[1] = 0.0;
    out[2] = v[1];
  } else {
    out[0] = v[0];
    out[1] = v[1];
    out[2] = v[2];
  }
}

}  // namespace splat
