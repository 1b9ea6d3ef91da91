#pragma once
// The dimension-erased face of a running SPH simulation, as the run loop and the CLI see it.
// makeSimulation() picks the dimension and kernel from the case.
#include <memory>
#include <string>

#include "case/Case.h"
#include "output/Frame.h"
#include "time/DtStatistics.h"

namespace splat {

/// Estimates printed by `splatsph check` before anything is spent.
struct RunEstimate {
  long fluid_particles = 0;
  long wall_particles = 0;
  double dt = 0.0;
  std::string governing_limit;
  double sound_speed = 0.0;
  long steps = 0;
  double memory_bytes = 0.0;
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
  virtual Frame frame() const = 0;
  virtual Diagnostics diagnostics() const = 0;
  virtual DtStatistics dtStatistics() const = 0;
  virtual RunEstimate estimate() const = 0;
  /// Pair interactions evaluated so far (benchmarks).
  virtual double pairEvaluations() const { return 0.0; }

 protected:
  double step_limit_ = 1e300;
};

/// Builds the scene of the case and the solver for its dimension and kernel.
std::unique_ptr<Simulation> makeSimulation(const Case& c);

}  // namespace splat
