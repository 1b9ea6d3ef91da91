#pragma once
// The extension point of the physics core (docs/architecture.md, "Physics core: extending it").
// A physics family (heat, phase change, surface tension) is a small type deriving from
// PhysicsModel<D, K>, chosen by name from the case in ModelFactory, and called by the stepper at
// fixed points of each step. Calls are virtual once per step; each model runs its interactions
// through the PairLoop (physics/PairLoop.h) over ctx.search with the kernel inlined (K is a
// compile-time type), so a model the case does not select costs nothing.
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "case/Case.h"
#include "common/StateArchive.h"
#include "neighbour/NeighbourSearch.h"
#include "output/Frame.h"
#include "particles/ParticleSet.h"
#include "physics/PairLoop.h"
#include "physics/TaitEos.h"

namespace splat {

/// Everything a model may read or change during a step.
template <int D, class K>
struct ModelContext {
  ParticleSet<D>& particles;         ///< all fields; models add to particles.a (forces)
  const NeighbourSearch<D>& search;  ///< neighbour lists of the current positions, grid(), separation()
  const K& kernel;                   ///< W(r), gradFactor(r): grad_i W_ij = gradFactor(r) x_ij
  const TaitEos& eos;
  const Case& cs;
  double time = 0.0;  ///< physical time of the current positions
  double dt = 0.0;    ///< the step being taken (0 during initialisation)
  long step = 0;
  const std::vector<MatD<D>>* stress =
      nullptr;  ///< Eq. 3 tau of the fluid particles this step (null: not computed)
};

/// A time-step limit proposed by a model ("thermal", "capillary", ...).
struct DtLimit {
  std::string name;
  double dt = std::numeric_limits<double>::infinity();
};

template <int D, class K>
class PhysicsModel {
 public:
  using Context = ModelContext<D, K>;
  virtual ~PhysicsModel() = default;
  virtual std::string name() const = 0;

  /// Once, after the scene is built: register per-particle fields (particles.addField) and set
  /// their initial values. Fields named as in the frame contract are exported by that name.
  virtual void initialise(Context&) {}
  /// Whether pair lists must contain wall-wall pairs (conduction inside a conducting substrate).
  virtual bool needsWallWallPairs() const { return false; }
  /// After the drift, before the neighbour search (particle shifting: move particles.x).
  virtual void afterDrift(Context&) {}
  /// After density and pressure are known, before walls and forces (phase from energy, viscosity
  /// ramp into particles.mu, freezing through particles.frozen).
  virtual void beforeForces(Context&) {}
  /// After the core forces: add accelerations into particles.a.
  virtual void addForces(Context&) {}
  /// After every model's addForces: rates that need the complete acceleration (the energy
  /// equation's work terms).
  virtual void afterForces(Context&) {}
  /// Advance own state by `dt_part` with the current rates; called twice per step (kick-drift-kick):
  /// before the drift with the old rates and after addForces with the new ones, dt_part = dt/2.
  virtual void kick(Context&, double /*dt_part*/) {}
  /// The model's time-step limit for the current state.
  virtual DtLimit dtLimit(const Context&) const { return {}; }
  /// Add the model's reduced quantities (energies, substrate heat, phase fractions).
  virtual void diagnostics(const Context&, Diagnostics&) const {}
  /// True when the model says the run is over (e.g. everything solid).
  virtual bool finished(const Context&) const { return false; }
  /// How far finished() is from becoming true, 0 to 1 (the progress line's ETA); 0 when the model
  /// does not end runs.
  virtual double endProgress(const Context&) const { return 0.0; }
  /// True when the model holds every fluid particle frozen (all solid, or the quiescent splat
  /// frozen by the phase model): the stepper then drops the hydrodynamic dt limits (cfl, viscous,
  /// force) and only the models' limits (thermal) remain.
  virtual bool hydrodynamicsStopped(const Context&) const { return false; }
  /// The model's own state that is not in a particle field and that a later step reads (running
  /// sums, clocks, per-cell stores), under keys starting with `prefix`: a checkpoint restores it bit
  /// for bit, so a restarted run continues exactly (sim/SphSolverImpl.h, saveState). Values a step
  /// recomputes before it reads them need not be saved.
  virtual void saveState(StateArchive&, const std::string& /*prefix*/) const {}
  virtual void loadState(const StateArchive&, const std::string& /*prefix*/) {}
};

}  // namespace splat
