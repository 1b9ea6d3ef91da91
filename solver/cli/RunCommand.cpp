// splatsph run CASE.toml: run a case into its output folder (.pvd + frames, run.json, diagnostics.csv).
#include <omp.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <iostream>

#include "CaseOptions.h"
#include "CaseWarnings.h"
#include "Commands.h"
#include "RunFolder.h"
#include "VtpFrameSink.h"
#include "common/Error.h"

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

}  // namespace

void addRunCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("run",
                                 "run a case; frames (.vtp + .pvd), run.json and diagnostics.csv go to "
                                 "its output folder");
  auto opts = std::make_shared<CaseOptions>();
  opts->add(*cmd);
  struct RunArgs {
    std::string output;
    bool force = false;
    int threads = 0;
    bool quiet = false;
    bool print_dir = false;
  };
  auto args = std::make_shared<RunArgs>();
  cmd->add_option("-o,--output", args->output, "output folder (default: the case's output.directory)");
  cmd->add_flag("--force", args->force, "overwrite an existing output folder");
  cmd->add_option("-t,--threads", args->threads, "OpenMP threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("-q,--quiet", args->quiet, "no progress line");
  cmd->add_flag("--print-output-dir", args->print_dir,
                "print only the output folder on stdout (the summary goes to stderr), for scripts");
  cmd->callback([opts, args, &exit_code] {
    Case c = opts->read();  // all input errors surface here, before any output is touched
    if (!args->output.empty()) c.output.directory = args->output;
    if (args->threads > 0) omp_set_num_threads(args->threads);
    auto sim = makeSimulation(c);
    for (const auto& w : caseWarnings(c, sim->estimate()))
      std::cerr << "warning: " << w.key << ": " << w.text << "\n";
    RunFolder folder(c.output.directory, c.name, args->force);
    folder.writeResolvedCase(c);
    VtpFrameSink sink(folder);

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
    const RunResult r = runSimulation(*sim, c, sink, ro);
    std::signal(SIGINT, previous_int);
    std::signal(SIGTERM, previous_term);
    std::signal(SIGHUP, previous_hup);

    RunFolder::RunInfo info;
    info.case_file = opts->case_file;
    info.command_line = commandLine();
    info.threads = omp_get_max_threads();
    info.result = r;
    info.dt = sim->dtStatistics();
    info.estimate = sim->estimate();
    info.final_time = sim->time();
    info.steps = sim->stepCount();
    std::string run_json_error;
    try {
      folder.writeRunJson(c, info);
    } catch (const OutputError& e) {  // the disk that stopped the frames may refuse run.json too
      run_json_error = e.what();
    }

    std::ostream& summary = args->print_dir ? std::cerr : std::cout;
    if (args->print_dir) std::cout << folder.dir() << std::endl;
    summary << "run " << runEndName(r.end) << ": t = " << sim->time() << " s after " << sim->stepCount()
            << " steps in " << r.wall_seconds << " s wall; " << r.frames << " frames\n"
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
                  << folder.pvdPath() << " lists the " << r.frames << " complete frames\n";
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
