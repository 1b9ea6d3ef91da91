#pragma once
// Builds the initial particles: droplets, fluid boxes, substrate and wall containers.
// Geometry is given in the solver's internal axes (2D: (x, z)); buildScene() maps the case's frame axes.
#include <functional>
#include <vector>

#include "case/Case.h"
#include "particles/ParticleSet.h"
#include "scene/SubstrateSlab.h"

namespace splat {

/// The initial particles plus what the builder knows about them.
template <int D>
struct Scene {
  ParticleSet<D> particles;
  std::vector<double> temperature;  ///< initial temperature per particle (in particle order)
  double max_speed = 0.0;           ///< largest initial speed
  /// The substrate no fluid particle may pass: buildScene() sets it from the case; a scene built
  /// here by hand has none (disabled) unless the caller sets it (substrateSlab()).
  SubstrateSlab<D> slab;
};

template <int D>
class SceneBuilder {
 public:
  using Vec = VecD<D>;

  /// rho0 and mu of the fluid; W is the kernel, used to calibrate the particle mass so that summation
  /// density (Eq. 1) gives rho0 in the bulk of each lattice (pass {} to use rho0 x volume).
  SceneBuilder(double dx, double rho0, double mu, std::function<double(double)> W, double support);

  /// Fluid on a square lattice filling [lo, hi] (first particle dx/2 inside each face).
  void addFluidBox(const Vec& lo, const Vec& hi, const Vec& velocity, double temperature);
  /// A disk (2D) or sphere (3D) of diameter d whose lowest particle sits at height `bottom`
  /// (last axis), centred at lateral position `centre`.
  void addDroplet(const Vec& centre_lateral, double bottom, double diameter, Lattice lattice,
                  const Vec& velocity, double temperature);
  /// `layers` of wall particles below the plane z = 0 over [lo, hi] on the lateral axes.
  void addSubstrate(const Vec& lateral_lo, const Vec& lateral_hi, int layers, double temperature);
  /// A container around the inner box [lo, hi]: `layers` thick below and beside it (and above if closed).
  void addWallBox(const Vec& lo, const Vec& hi, bool open_top, int layers, double temperature);

  /// Particles (fluid first, then walls) with masses, densities and ids.
  Scene<D> build() const;

  double volumePerParticle(Lattice l) const;

 private:
  struct Proto {
    Vec x, v;
    double volume, temperature;
    Lattice lattice;
  };
  double massScale(Lattice l) const;
  double dx_, rho0_, mu_;
  std::function<double(double)> W_;
  double support_;
  std::vector<Proto> fluid_, wall_;
};

/// Builds the case's scene in internal axes (2D: frame (x, z) -> (x, z)); the number of wall layers
/// covers the kernel support.
template <int D>
Scene<D> buildScene(const Case& c, std::function<double(double)> W, double support);

}  // namespace splat
