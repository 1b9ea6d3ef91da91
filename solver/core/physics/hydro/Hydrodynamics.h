#pragma once
// The hydrodynamic core of a step, assembled from the case's models: a density formulation
// (SummationDensity.h or ContinuityDensity.h, with its EOS treatment), the Adami walls
// (AdamiWalls.h), the study's viscous stress when selected (NewtonianStress.h, once per step) and the
// momentum equation's terms (MomentumEquation.h). The stepper (sim/SphSolverImpl.h) calls its stages.
#include <memory>
#include <vector>

#include "case/Case.h"
#include "physics/PairLoop.h"
#include "physics/TaitEos.h"
#include "physics/hydro/AdamiWalls.h"
#include "physics/hydro/ContinuityDensity.h"
#include "physics/hydro/DensityFormulation.h"
#include "physics/hydro/MomentumEquation.h"
#include "physics/hydro/NewtonianStress.h"
#include "physics/hydro/SummationDensity.h"
#include "scene/SubstrateSlab.h"

namespace splat {

template <int D, class K>
std::unique_ptr<DensityFormulation<D, K>> makeDensityFormulation(const Case& c) {
  std::unique_ptr<DensityFormulation<D, K>> f;
  if (c.numerics.density == DensityModel::Continuity)
    f = std::make_unique<ContinuityDensity<D, K>>(c);
  else
    f = std::make_unique<SummationDensity<D, K>>();
  f->skipFrozen(c.numerics.skip_idle && c.physics.solid_pressure == SolidPressure::Extrapolated);
  return f;
}

template <int D, class K>
class Hydrodynamics {
 public:
  using Vec = VecD<D>;

  Hydrodynamics(const Case& c, const TaitEos& eos, const K& kernel, const Vec& gravity,
                const SubstrateSlab<D>& slab)
      : density_(makeDensityFormulation<D, K>(c)),
        walls_(c, gravity),
        stress_(c.numerics.viscosity == ViscosityModel::NewtonianStress),
        frozen_as_wall_(c.physics.solid_pressure == SolidPressure::Extrapolated) {
    momentum_.configure(c, eos, kernel, gravity);
    momentum_.template term<WallRepulsion>().setSubstrate(slab);
  }

  DensityFormulation<D, K>& density() { return *density_; }
  /// Eq. 3 stress of the fluid particles at the current state, or null when the case does not use it.
  const std::vector<MatD<D>>* stress() const { return stress_ ? &tau_ : nullptr; }

  void initialise(ParticleSet<D>& ps, const TaitEos& eos) { density_->initialise(ps, eos); }
  void beforeDrift(ParticleSet<D>& ps, double dt) { density_->beforeDrift(ps, dt); }
  /// Density and pressure at the new positions (half_dt: see DensityFormulation::afterSearch).
  void densityAndPressure(ParticleSet<D>& ps, const PairLoop<D>& loop, const K& kernel, const TaitEos& eos,
                          double half_dt) {
    density_->afterSearch(ps, loop, kernel, half_dt);
    density_->pressures(ps, eos);
  }
  /// Walls, stress and momentum: ps.a of every fluid particle (the models add theirs after).
  void forces(ParticleSet<D>& ps, const PairLoop<D>& loop, const K& kernel, const TaitEos& eos) {
    // Frozen particles first: the walls beside them then read the wall pressure a frozen particle
    // has this step (numerics.skip_idle does not compute the density it would otherwise carry).
    if (frozen_as_wall_) walls_.extrapolateFrozen(ps, loop, kernel, eos);
    walls_.extrapolate(ps, loop, kernel, eos);
    if (stress_) newtonianStress(ps, loop, kernel, tau_);
    momentum_.evaluate(ps, loop, kernel, MomentumInputs<D>{ps, stress()});
  }
  void afterStep(ParticleSet<D>& ps, const PairLoop<D>& loop, const K& kernel, const TaitEos& eos) {
    density_->afterStep(ps, loop, kernel, eos);
  }

 private:
  std::unique_ptr<DensityFormulation<D, K>> density_;
  AdamiWalls<D, K> walls_;
  MomentumEquation<D, K> momentum_;
  bool stress_;
  bool frozen_as_wall_;  ///< frozen fluid particles take the wall pressure (AdamiWalls::extrapolateFrozen)
  std::vector<MatD<D>> tau_;
};

}  // namespace splat
