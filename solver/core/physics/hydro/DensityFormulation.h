#pragma once
// How density (and, through the EOS, pressure) is obtained: the interface of the density family
// (SummationDensity.h, ContinuityDensity.h), chosen by numerics.density (makeDensityFormulation in
// Hydrodynamics.h). The stepper calls it at fixed points of the kick-drift-kick step:
//   initialise -> [kick] beforeDrift(dt) -> [drift, search] afterSearch(half_dt) -> pressures
//   -> [forces, kick] afterStep.
#include <string>

#include "case/Case.h"
#include "physics/PairLoop.h"
#include "physics/TaitEos.h"

namespace splat {

template <int D, class K>
class DensityFormulation {
 public:
  virtual ~DensityFormulation() = default;
  virtual std::string name() const = 0;
  /// Once, with the scene's particles (register fields, apply floors).
  virtual void initialise(ParticleSet<D>&, const TaitEos&) {}
  /// After the first half kick, before the drift (continuity: the first half of its update).
  virtual void beforeDrift(ParticleSet<D>&, double /*dt*/) {}
  /// At the new positions after the search; half_dt > 0 completes a step begun in beforeDrift
  /// (0: re-evaluation of the current state).
  virtual void afterSearch(ParticleSet<D>&, const PairLoop<D>&, const K&, double half_dt) = 0;
  /// p_i = EOS(rho_i) of every fluid particle, with the formulation's free-surface treatment.
  virtual void pressures(ParticleSet<D>& ps, const TaitEos& eos) const {
    forEachParticle(0, static_cast<long>(ps.fluidCount()),
                    [&](std::size_t i) { ps.p[i] = eos.pressure(ps.rho[i]); });
  }
  /// At the end of a step (x, v, a of step n+1 known): what the next step needs.
  virtual void afterStep(ParticleSet<D>&, const PairLoop<D>&, const K&, const TaitEos&) {}

  /// Frozen particles take the wall pressure and its density (AdamiWalls::extrapolateFrozen) and
  /// numerics.skip_idle: their own density is never read, so the formulation does not compute it.
  void skipFrozen(bool on) { skip_idle_ = on; }

 protected:
  bool skipped(const ParticleSet<D>& ps, std::size_t i) const { return skip_idle_ && ps.frozen[i]; }

 private:
  bool skip_idle_ = false;
};

}  // namespace splat
