#pragma once
// The run loop: steps a Simulation to the end time, hands frames to a sink at the output times,
// logs diagnostics, reports progress and stops cleanly on request (Ctrl-C) or instability.
#include <atomic>
#include <functional>
#include <ostream>
#include <string>

#include "sim/Simulation.h"

namespace splat {

/// Receives frames and diagnostics (the CLI's sink writes .vtp + .pvd + diagnostics.csv).
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void write(const Frame& frame, const Diagnostics& diagnostics) = 0;
};

enum class RunEnd { Completed, Finished, Interrupted, Unstable, StepLimit, OutputFailed };
const char* runEndName(RunEnd e);

struct RunResult {
  RunEnd end = RunEnd::Completed;
  std::string message;  ///< the reason when Unstable or OutputFailed
  double wall_seconds = 0.0;
  long frames = 0;
};

struct RunOptions {
  const std::atomic<bool>* stop = nullptr;  ///< set by the SIGINT handler
  std::ostream* progress = nullptr;         ///< progress line target, or nullptr for none
  bool progress_on_terminal = true;  ///< true: one line rewritten in place (\r); false: a log line each time
  double progress_interval_s = 0.5;  ///< wall seconds between progress updates
  /// A simulation restored from a checkpoint (app/Checkpoint.h): the scheduled outputs it has reached.
  /// Its state is that of its last frame, which is on disk already and not written again. -1: a run
  /// from the start (its first frame is the initial state).
  long resume_outputs = -1;
  /// Called after each frame is written with the scheduled outputs reached so far; `last` is the run's
  /// end (the RunEnd it ends with) or nullptr while it goes on. The CLI writes its checkpoints here;
  /// an OutputError it throws ends the run as OutputFailed.
  std::function<void(long outputs, const RunEnd* last)> after_frame;
};

/// Wall seconds left, from the wall time so far and the progress made: the larger of the share of
/// time.end reached and the physics' own end progress (a run that stops at solidification is not
/// timed to time.end). Negative when nothing is known yet.
/// `start_fraction`: the progress the run had when this process took it up (a restart).
double etaSeconds(double wall_s, double time_fraction, double end_progress, double start_fraction = 0.0);

/// Runs `sim` to c.time.end (or until sim.finished(), time.max_steps steps in all, a stop request, or an
/// InstabilityError, which is caught and reported in the result; the last good frame stays on disk).
/// An OutputError from the sink (a full disk) ends the run as OutputFailed: frames already indexed
/// stay complete, and the one that could not be written is not indexed.
RunResult runSimulation(Simulation& sim, const Case& c, FrameSink& sink, const RunOptions& options);

}  // namespace splat
