#pragma once
// Small validation scenes built directly through the scene API (no case file needed).
#include <cmath>

#include "case/Case.h"
#include "scene/SceneBuilder.h"
#include "sim/SphSolver.h"

namespace splat::testing {

/// A hydrodynamics-only case (no heat, phase or surface tension) with water-like defaults.
inline Case hydroCase(int dim, double dx, double rho0 = 1000.0, double mu = 0.0) {
  Case c;
  c.dimension = dim;
  c.physics.heat = HeatModel::None;
  c.physics.phase = PhaseModelType::None;
  c.material.density = rho0;
  c.material.viscosity = mu;
  c.material.melting_temperature = 273.15;
  c.numerics.spacing = dx;
  c.numerics.smoothing_ratio = 1.3;
  c.droplet.enabled = false;
  c.substrate.enabled = false;
  c.time.end = 1e9;
  c.time.output_interval = 1e9;
  return c;
}

/// Runs sim to time t exactly.
inline void runTo(Simulation& sim, double t) {
  sim.setStepLimit(t);
  while (sim.time() < t * (1 - 1e-12)) sim.step();
}

/// Channel between two plates z = 0 and z = L, periodic along x over `length`: fluid in between,
/// `layers` wall rows beyond each plate; the top plate moves at top_speed along x.
template <int D, class K>
Scene<D> channelScene(const Case& c, const K& kernel, double L, double length, double top_speed) {
  const double dx = c.numerics.spacing;
  SceneBuilder<D> b(dx, c.material.density, c.material.viscosity,
                    c.numerics.density == DensityModel::Summation ? [&](double r) { return kernel.W(r); }
                                                                  : std::function<double(double)>(),
                    kernel.support());
  VecD<D> lo = VecD<D>::Zero(), hi = VecD<D>::Zero();
  hi[0] = length;
  if constexpr (D == 3) hi[1] = length;
  hi[D - 1] = L;
  b.addFluidBox(lo, hi, VecD<D>::Zero(), 300.0);
  const int layers = wallLayers(kernel.support(), dx);
  VecD<D> llo = lo, lhi = hi;
  b.addSubstrate(llo, lhi, layers, 300.0);  // below z = 0
  Scene<D> s = b.build();
  // Top plate: mirror of the bottom layers above z = L, added as walls moving at top_speed.
  const std::size_t nf = s.particles.fluidCount(), n = s.particles.size();
  for (std::size_t w = nf; w < n; ++w) {
    VecD<D> x = s.particles.x[w];
    x[D - 1] = L - x[D - 1];
    VecD<D> v = VecD<D>::Zero();
    v[0] = top_speed;
    s.particles.add(ParticleKind::Wall, x, v, s.particles.m[w], c.material.density, c.material.viscosity);
    s.temperature.push_back(300.0);
  }
  return s;
}

}  // namespace splat::testing
