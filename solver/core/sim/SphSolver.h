#pragma once
// The weakly compressible SPH solver for one dimension D and kernel K (compile-time parameters,
// one code path). Kick-drift-kick (velocity Verlet) time integration, adaptive or fixed dt.
// Step (each stage a model: physics/hydro/Hydrodynamics.h, physics/PhysicsModel.h):
//   kick(dt/2) -> density.beforeDrift -> drift -> models.afterDrift -> neighbours -> density and EOS
//   -> models.beforeForces -> walls, Eq. 3 stress, momentum -> models.addForces -> models.afterForces
//   -> kick(dt/2) -> density.afterStep.
#include <functional>
#include <memory>
#include <vector>

#include "neighbour/NeighbourSearch.h"
#include "physics/PhysicsModel.h"
#include "physics/TaitEos.h"
#include "physics/hydro/Hydrodynamics.h"
#include "scene/SceneBuilder.h"
#include "sim/Simulation.h"
#include "sim/StabilityGuard.h"
#include "time/TimeStepControl.h"

namespace splat {

template <int D, class K>
class SphSolver final : public Simulation {
 public:
  using Vec = VecD<D>;
  using Model = PhysicsModel<D, K>;
  using Context = ModelContext<D, K>;

  /// The case's own scene.
  explicit SphSolver(const Case& c);
  /// A scene built elsewhere (validation tests); `configure` may make grid axes periodic.
  SphSolver(const Case& c, Scene<D> scene, const std::function<void(CellGrid<D>&)>& configure = {});

  void step() override;
  double time() const override { return time_; }
  long stepCount() const override { return steps_; }
  double lastDt() const override { return last_dt_; }
  bool finished() const override;
  double endProgress() const override;
  Frame frame() const override;
  Diagnostics diagnostics() const override;
  DtStatistics dtStatistics() const override { return control_.statistics(); }
  RunEstimate estimate() const override;
  double soundSpeed() const override { return eos_.soundSpeed(); }
  double pairEvaluations() const override { return pair_evaluations_; }
  FluidSample fluidSample(const std::vector<std::string>& fields = {}) const override;
  void setFluidMotion(const std::vector<double>& velocities, double mu) override;
  void saveState(StateArchive& a) const override;
  void loadState(const StateArchive& a) override;

  // For tests and the benchmark driver.
  const ParticleSet<D>& particles() const { return ps_; }
  ParticleSet<D>& particles() { return ps_; }
  const K& kernel() const { return kernel_; }
  const TaitEos& eos() const { return eos_; }
  const NeighbourSearch<D>& search() const { return search_; }
  /// The dt the next step would take and the limit that governs it.
  /// Every stability limit on dt (core and models) as name -> dt, at the current state.
  std::vector<std::pair<std::string, double>> dtLimits() const;
  std::pair<double, std::string> nextDt() const;
  /// Recomputes forces (and continuity rates) for the current state (after a test edits particles).
  void refresh() {
    evaluate();
    updateContinuityRates();
  }

 private:
  void setUp(Scene<D> scene);
  void initialiseThermalFields(const std::vector<double>& temperature);
  /// Forces at the current positions; half_dt > 0 first completes the density update of a step
  /// begun before the drift (DensityFormulation::afterSearch).
  void evaluate(double half_dt = 0.0);
  void updateContinuityRates();
  void kick(double dt_half);
  Context context(double dt) const;

  Case case_;
  K kernel_;
  TaitEos eos_;
  ParticleSet<D> ps_;
  NeighbourSearch<D> search_;
  TimeStepControl control_;
  std::unique_ptr<Hydrodynamics<D, K>> hydro_;
  std::vector<std::unique_ptr<Model>> models_;
  SubstrateSlab<D> slab_;  ///< the substrate no fluid particle may pass (StabilityGuard)
  bool moving_walls_ = false;
  Vec gravity_ = Vec::Zero();  ///< internal axes
  double time_ = 0.0, last_dt_ = 0.0;
  long steps_ = 0;
  double pair_evaluations_ = 0.0;
  double max_speed_ = 0.0, max_accel_ = 0.0, max_nu_ = 0.0;
};

/// The sound speed of a case: numerics.sound_speed, or 10 x the largest of the initial speeds and
/// sqrt(2 |g| H) (H: the fluid's height). Throws CaseError when the scene has no speed scale.
double resolveSoundSpeed(const Case& c, double max_initial_speed, double fluid_height);

}  // namespace splat
