#pragma once
// The dimension-erased face of a running SPH simulation, as the run loop and the CLI see it.
// makeSimulation() picks the dimension and kernel from the case.
#include <memory>
#include <stdexcept>
#include <string>

#include "case/Case.h"
#include "common/StateArchive.h"
#include "output/Frame.h"
#include "time/DtStatistics.h"

namespace splat {

/// Estimates printed by `splatsph check` before anything is spent.
struct RunEstimate {
  long fluid_particles = 0;
  long wall_particles = 0;
  double dt = 0.0;
  std::string governing_limit;
  double stable_dt = 0.0;  ///< the adaptive dt at the initial state (what a fixed dt must not exceed)
  std::string stable_limit;
  double frame_bytes = 0.0;  ///< one frame's arrays uncompressed (the .vtp is compressed, so smaller)
  double state_bytes = 0.0;  ///< the complete state (saveState: a checkpoint), about
  /// Wall seconds a step took on this machine, measured by a driver that stepped a copy of the run
  /// (check: timeRun in app/CheckReport.h); 0 when not measured.
  double seconds_per_step = 0.0;
  int timed_steps = 0;
  int threads = 0;
  std::string timing_failure;  ///< why the timed steps stopped early (an instability), or ""
  double sound_speed = 0.0;
  long steps = 0;
  double memory_bytes = 0.0;
};

/// A read-only copy of the fluid particles for drivers that measure a run (the calibration, tests),
/// in storage order (which changes on each re-sort: numerics.reorder_interval).
struct FluidSample {
  /// 3 per particle, frame axes (x, y, z) as in frame(): 2D runs (internal (x, z)) have y = 0.
  std::vector<double> positions;
  /// One array per requested field name, one value per particle, in the same order.
  std::vector<std::vector<double>> fields;
  std::size_t size() const { return positions.size() / 3; }
};

class Simulation {
 public:
  virtual ~Simulation() = default;
  /// Advances one time step.
  virtual void step() = 0;
  /// The next step() must not go past physical time t (output times are hit exactly: the run loop
  /// calls this before each step with the next output time). Implementations clamp their dt, and a
  /// step that reaches t within round-off (t + dt >= t (1 - 1e-12)) must leave time() == t exactly.
  virtual void setStepLimit(double t) { step_limit_ = t; }
  double stepLimit() const { return step_limit_; }
  virtual double time() const = 0;
  virtual long stepCount() const = 0;
  virtual double lastDt() const = 0;
  /// True when the physics says the run is over before time.end (e.g. fully solid).
  virtual bool finished() const { return false; }
  /// How far the physics' own end condition is, 0 to 1 (e.g. the solid share when the run stops at
  /// complete solidification); 0 when only time.end ends the run.
  virtual double endProgress() const { return 0.0; }
  virtual Frame frame() const = 0;
  virtual Diagnostics diagnostics() const = 0;
  virtual DtStatistics dtStatistics() const = 0;
  virtual RunEstimate estimate() const = 0;
  /// The artificial sound speed c0, m/s (0 when the simulation has none).
  virtual double soundSpeed() const { return 0.0; }
  /// Pair interactions evaluated so far (benchmarks).
  virtual double pairEvaluations() const { return 0.0; }
  /// The complete state between two steps, bit for bit: a simulation built from the same case that
  /// loads it continues exactly as this one would (checkpoints, app/Checkpoint.h). loadState throws
  /// StateError naming what does not match (another case, another particle count).
  virtual void saveState(StateArchive& a) const {
    (void)a;
    throw std::logic_error("this Simulation cannot be checkpointed");
  }
  virtual void loadState(const StateArchive& a) {
    (void)a;
    throw std::logic_error("this Simulation cannot be restored");
  }
  /// The fluid particles' positions and the named scalar per-particle fields: "Pressure",
  /// "Density", "Mass" (frame-contract names) or a field a model registered (e.g. the
  /// pairwise-cosine model's "PairVirialPressure"). Throws std::invalid_argument for an unknown name.
  virtual FluidSample fluidSample(const std::vector<std::string>& fields = {}) const {
    (void)fields;
    throw std::logic_error("this Simulation has no particles to sample");
  }
  /// Gives the fluid particles these velocities (3 per particle, frame axes, the order of
  /// fluidSample(); 2D ignores y) and the dynamic viscosity mu, then recomputes the forces of the
  /// new state: a driver starting a motion from a settled drop (the calibration's mode-2 kick).
  virtual void setFluidMotion(const std::vector<double>& velocities, double mu) {
    (void)velocities, (void)mu;
    throw std::logic_error("this Simulation has no particles to set in motion");
  }

 protected:
  double step_limit_ = 1e300;
};

/// Builds the scene of the case and the solver for its dimension and kernel.
std::unique_ptr<Simulation> makeSimulation(const Case& c);

}  // namespace splat
