// splatsph run CASE.toml: run a case into its output folder (.pvd + frames, run.json, diagnostics.csv).
#include <omp.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>

#include "CaseOptions.h"
#include "CaseWarnings.h"
#include "Checkpoint.h"
#include "Commands.h"
#include "RunFolder.h"
#include "VtpFrameSink.h"
#include "common/Error.h"
#include "common/NumberText.h"

namespace splat::cli {
namespace {

// Set by SIGINT (Ctrl-C), SIGTERM (timeout, Slurm, docker stop) and SIGHUP (a closed terminal): the
// run loop writes a last frame and stops; the exit code is 128 + the signal's number.
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
extern "C" void onInterrupt(int sig) {
  g_signal.store(sig);
  g_stop.store(true);
}

/// What --restart takes up: the run's case exactly as it ran, its restored simulation and where its
/// output stood. Refuses (CaseError: bad input) what cannot be continued, saying why.
struct Restart {
  Case c;
  CheckpointInfo info;
  std::unique_ptr<Simulation> sim;
};

Restart takeUp(const std::string& dir, const std::vector<KeyOverride>& overrides) {
  namespace fs = std::filesystem;
  const std::string path = (fs::path(dir) / checkpointFileName()).string();
  if (!fs::is_directory(dir)) throw CaseError("--restart " + dir, 0, "", "no such run folder");
  if (!fs::exists(path))
    throw CaseError(path, 0, "",
                    "not found: the run in this folder was stopped before its first step (or ran with "
                    "output.checkpoint_every = 0); run its case again");
  Restart r;
  Checkpoint cp = [&] {
    try {
      return readCheckpoint(path, overrides);
    } catch (const StateError& e) {
      throw CaseError(path, 0, "", e.what());
    }
  }();
  r.c = std::move(cp.c);
  r.info = cp.info;
  r.c.output.directory = dir;
  r.sim = makeSimulation(r.c);
  try {
    r.sim->loadState(cp.state);
  } catch (const StateError& e) {
    throw CaseError(path, 0, "", std::string("does not fit its own case: ") + e.what());
  }
  const double t = r.sim->time();
  if (r.info.end == "finished" || r.sim->finished())
    throw CaseError(path, 0, "",
                    "the run finished at t = " + numberText(t) +
                        " s (its physics' end: the splat is solid); there is nothing to continue");
  if (t >= r.c.time.end * (1 - 1e-12))
    throw CaseError(path, 0, "time.end",
                    "the run reached time.end = " + numberText(r.c.time.end) +
                        " s; pass --set time.end=LATER to continue it further");
  if (r.c.time.max_steps > 0 && r.sim->stepCount() >= r.c.time.max_steps)
    throw CaseError(path, 0, "time.max_steps",
                    "the run reached time.max_steps = " + std::to_string(r.c.time.max_steps) +
                        " steps; pass --set time.max_steps=MORE (or 0) to continue it");
  return r;
}

}  // namespace

void addRunCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("run",
                                 "run a case; frames (.vtp + .pvd), run.json and diagnostics.csv go to "
                                 "its output folder");
  auto opts = std::make_shared<CaseOptions>();
  opts->add(*cmd, false);
  struct RunArgs {
    std::string output;
    bool force = false;
    int threads = 0;
    bool quiet = false;
    bool print_dir = false;
    std::string restart;
  };
  auto args = std::make_shared<RunArgs>();
  cmd->add_option("-o,--output", args->output, "output folder (default: the case's output.directory)");
  cmd->add_flag("--force", args->force, "overwrite an existing output folder");
  cmd->add_option("--restart", args->restart,
                  "continue the run in RUN_DIR from its last checkpoint (instead of a case file): the "
                  "continuation matches the uninterrupted run bit for bit with the same thread count; "
                  "--set may extend time.end or time.max_steps")
      ->type_name("RUN_DIR");
  cmd->add_option("-t,--threads", args->threads, "OpenMP threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("-q,--quiet", args->quiet, "no progress line");
  cmd->add_flag("--print-output-dir", args->print_dir,
                "print only the output folder on stdout (the summary goes to stderr), for scripts");
  cmd->callback([opts, args, &exit_code] {
    const bool restart = !args->restart.empty();
    if (restart == !opts->case_file.empty())
      throw CaseError("command line", 0, "",
                      restart ? "give a case file or --restart RUN_DIR, not both"
                              : "run needs a case file (splatsph run CASE.toml) or --restart RUN_DIR");
    if (restart && (args->force || !args->output.empty()))
      throw CaseError("command line", 0, "", "--restart continues in RUN_DIR itself: no --force or --output");
    // All input errors surface here, before any output is touched.
    Restart up;
    if (restart) up = takeUp(args->restart, opts->overrides());
    Case c = restart ? up.c : opts->read();
    if (!args->output.empty()) c.output.directory = args->output;
    const int threads = args->threads > 0 ? args->threads : restart ? up.info.threads : 0;
    if (threads > 0) omp_set_num_threads(threads);
    if (restart && omp_get_max_threads() != up.info.threads)
      std::cerr << "warning: -t " << omp_get_max_threads() << ": the run ran with " << up.info.threads
                << " threads; with another count the continuation matches it only to round-off\n";
    auto sim = restart ? std::move(up.sim) : makeSimulation(c);
    const RunEstimate estimate = sim->estimate();
    if (!restart)
      for (const auto& w : caseWarnings(c, estimate))
        std::cerr << "warning: " << w.key << ": " << w.text << "\n";
    RunFolder folder = restart ? RunFolder::resume(c.output.directory, c.name, up.info.frames)
                               : RunFolder(c.output.directory, c.name, args->force);
    folder.writeResolvedCase(c);
    VtpFrameSink sink = restart ? VtpFrameSink(folder, up.info.frames) : VtpFrameSink(folder);
    if (restart)
      std::cerr << "restart: t = " << sim->time() << " s, step " << sim->stepCount() << ", after frame "
                << up.info.frames - 1 << " of " << folder.pvdPath() << "\n";

    // The checkpoint: before the first step (a kill at any later moment leaves one), after every
    // output.checkpoint_every frames and after the last frame.
    const auto started = std::chrono::steady_clock::now();
    const double restart_time = sim->time();
    const long restart_step = sim->stepCount();
    const double wall_before = restart ? up.info.wall_seconds : 0.0;
    const std::string checkpoint = folder.dir() + "/" + checkpointFileName();
    auto write_checkpoint = [&](long outputs, const RunEnd* last) {
      CheckpointInfo info;
      info.outputs = outputs;
      info.frames = sink.frames();
      info.wall_seconds =
          wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      info.threads = omp_get_max_threads();
      info.end = last ? runEndName(*last) : "";
      info.case_file = restart ? up.info.case_file : opts->case_file;
      writeCheckpoint(checkpoint, *sim, c, info);
    };
    const long every = c.output.checkpoint_every;
    if (every > 0 && !restart) write_checkpoint(0, nullptr);

    g_stop = false;
    g_signal = 0;
    auto previous_int = std::signal(SIGINT, onInterrupt);
    auto previous_term = std::signal(SIGTERM, onInterrupt);
    auto previous_hup = std::signal(SIGHUP, onInterrupt);
    RunOptions ro;
    ro.stop = &g_stop;
    // On a terminal one line rewritten in place; into a log (Slurm, nohup, a pipe) a line every 10 s.
    ro.progress = args->quiet ? nullptr : &std::cerr;
    ro.progress_on_terminal = isatty(STDERR_FILENO);
    ro.progress_interval_s = ro.progress_on_terminal ? 0.5 : 10.0;
    if (restart) ro.resume_outputs = up.info.frames > 0 ? up.info.outputs : -1;
    if (every > 0)
      ro.after_frame = [&](long outputs, const RunEnd* last) {
        if (last || sink.frames() % every == 0) write_checkpoint(outputs, last);
      };
    const RunResult r = runSimulation(*sim, c, sink, ro);
    std::signal(SIGINT, previous_int);
    std::signal(SIGTERM, previous_term);
    std::signal(SIGHUP, previous_hup);

    RunFolder::RunInfo info;
    info.case_file = restart ? up.info.case_file : opts->case_file;
    info.command_line = commandLine();
    info.threads = omp_get_max_threads();
    info.result = r;
    info.dt = sim->dtStatistics();
    info.estimate = estimate;
    info.final_time = sim->time();
    info.steps = sim->stepCount();
    info.frames = sink.frames();
    if (restart) {
      info.restarted = true;
      info.restart_wall_seconds = wall_before;
      info.restart_frames = up.info.frames;
      info.restart_time = restart_time;
      info.restart_step = restart_step;
    }
    std::string run_json_error;
    try {
      folder.writeRunJson(c, info);
    } catch (const OutputError& e) {  // the disk that stopped the frames may refuse run.json too
      run_json_error = e.what();
    }

    std::ostream& summary = args->print_dir ? std::cerr : std::cout;
    if (args->print_dir) std::cout << folder.dir() << std::endl;
    summary << "run " << runEndName(r.end) << ": t = " << sim->time() << " s after " << sim->stepCount()
            << " steps in " << r.wall_seconds << " s wall; " << sink.frames() << " frames\n"
            << "  frames:      " << folder.pvdPath() << "\n"
            << "  diagnostics: " << folder.dir() << "/diagnostics.csv\n"
            << "  run record:  " << folder.dir() << "/run.json\n";
    switch (r.end) {
      case RunEnd::Unstable:
        std::cerr << "error: " << r.message << "; the last good frame is " << folder.pvdPath() << "\n";
        exit_code = kUnstable;
        break;
      case RunEnd::OutputFailed:
        std::cerr << "error: " << r.message << "\nthe run stopped at t = " << sim->time() << " s; "
                  << folder.pvdPath() << " lists the " << sink.frames() << " complete frames\n";
        exit_code = kOutput;
        break;
      case RunEnd::Interrupted:
        std::cerr << "interrupted (signal " << g_signal.load()
                  << "): last frame written at t = " << sim->time() << " s\n";
        exit_code = g_signal.load() > 0 ? 128 + g_signal.load() : kInterrupted;
        break;
      default:
        exit_code = kOk;
    }
    if (!run_json_error.empty()) {
      std::cerr << "error: " << run_json_error << "\n";
      if (exit_code == kOk) exit_code = kOutput;
    }
  });
}

}  // namespace splat::cli
