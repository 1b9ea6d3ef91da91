#include "RunLoop.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>

#include "FrameCheck.h"
#include "OutputSchedule.h"
#include "common/Error.h"
#include "sim/StabilityGuard.h"

namespace splat {

const char* runEndName(RunEnd e) {
  switch (e) {
    case RunEnd::Completed:
      return "completed";
    case RunEnd::Finished:
      return "finished";
    case RunEnd::Interrupted:
      return "interrupted";
    case RunEnd::Unstable:
      return "unstable";
    case RunEnd::StepLimit:
      return "step_limit";
    case RunEnd::OutputFailed:
      return "output_failed";
  }
  return "?";
}

namespace {

void printProgress(std::ostream& os, bool terminal, double t, double end, double end_progress,
                   double steps_per_s, double eta_s, long step) {
  char buf[200];
  int n = std::snprintf(buf, sizeof buf, "%6.2f %% of time.end  t = %.4g s  step %ld  %.0f steps/s",
                        100.0 * t / end, t, step, steps_per_s);
  if (end_progress > 0 && n > 0 && n < static_cast<int>(sizeof buf))
    n += std::snprintf(buf + n, sizeof buf - n, "  solid %.1f %% (ends when solid)", 100.0 * end_progress);
  if (n > 0 && n < static_cast<int>(sizeof buf)) {
    if (eta_s >= 0)
      std::snprintf(buf + n, sizeof buf - n, "  ETA ~%.0f s", eta_s);
    else
      std::snprintf(buf + n, sizeof buf - n, "  ETA ?");
  }
  if (terminal)
    os << "\r" << buf << "   " << std::flush;
  else
    os << buf << std::endl;
}

}  // namespace

double etaSeconds(double wall_s, double time_fraction, double end_progress, double start_fraction) {
  const double p = std::max(time_fraction, end_progress);
  if (!(p > start_fraction)) return -1.0;
  return wall_s * (1.0 - std::min(p, 1.0)) / (p - start_fraction);
}

RunResult runSimulation(Simulation& sim, const Case& c, FrameSink& sink, const RunOptions& options) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  auto last_progress = start;
  RunResult result;
  const OutputSchedule schedule(c.time.output_interval, c.time.end);
  const double end = c.time.end;

  double last_frame_time = -1.0;
  // A frame faster than the stepper's own bound (StabilityGuard) is a blow-up, not a flow; without a
  // sound speed there is no such bound.
  const double c0 = sim.soundSpeed();
  const double max_speed = c0 > 0 ? StabilityGuard::kMaxMach * c0 : std::numeric_limits<double>::infinity();
  const bool resumed = options.resume_outputs >= 0;
  long k = resumed ? options.resume_outputs : 0;  // scheduled outputs reached
  auto emit = [&](const RunEnd* last) {
    const Frame f = sim.frame();
    checkFrame(f, max_speed);
    sink.write(f, sim.diagnostics());
    ++result.frames;
    last_frame_time = sim.time();
    if (options.after_frame) options.after_frame(k, last);
  };
  auto finish = [&](RunEnd e, bool write) {
    result.end = e;
    if (write) emit(&e);
  };

  const long start_step = sim.stepCount();
  const double start_fraction = std::max(sim.time() / end, sim.endProgress());
  if (resumed) last_frame_time = sim.time();
  try {
    if (!resumed) emit(nullptr);
    while (true) {
      const double target = schedule.timeOf(k + 1);
      sim.setStepLimit(target);
      sim.step();
      if (OutputSchedule::reached(sim.time(), target)) {
        ++k;
        if (OutputSchedule::reached(sim.time(), end)) {
          finish(RunEnd::Completed, true);
          break;
        }
        emit(nullptr);
      }
      if (sim.finished()) {
        finish(RunEnd::Finished, sim.time() > last_frame_time);  // the final state, unless just written
        if (sim.time() <= last_frame_time && options.after_frame) options.after_frame(k, &result.end);
        break;
      }
      if (c.time.max_steps > 0 && sim.stepCount() >= c.time.max_steps) {
        finish(RunEnd::StepLimit, true);
        break;
      }
      if (options.stop && options.stop->load()) {
        finish(RunEnd::Interrupted, true);
        break;
      }
      if (options.progress) {
        const auto now = clock::now();
        if (std::chrono::duration<double>(now - last_progress).count() > options.progress_interval_s) {
          last_progress = now;
          const double wall = std::chrono::duration<double>(now - start).count();
          const double rate = (sim.stepCount() - start_step) / wall;
          const double end_progress = sim.endProgress();
          const double eta = etaSeconds(wall, sim.time() / end, end_progress, start_fraction);
          printProgress(*options.progress, options.progress_on_terminal, sim.time(), end, end_progress, rate,
                        eta, sim.stepCount());
        }
      }
    }
  } catch (const InstabilityError& e) {
    result.end = RunEnd::Unstable;
    result.message = e.what();
  } catch (const OutputError& e) {
    result.end = RunEnd::OutputFailed;
    result.message = e.what();
  }
  if (options.progress && options.progress_on_terminal) *options.progress << "\n";
  result.wall_seconds = std::chrono::duration<double>(clock::now() - start).count();
  return result;
}

}  // namespace splat
