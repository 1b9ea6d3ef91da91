// splatsph sweep CASE.toml --grid key=v1,v2,... [--grid ...]: runs a case over a grid of key values,
// several runs at a time, each into its own folder with its metrics; resumable (finished runs are kept,
// interrupted ones continue from their checkpoint); a summary CSV of every run's metrics and wall time.
// --slurm writes a job-array script that runs the same grid on a cluster, and the gather command.
#include <fcntl.h>
#include <omp.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "CaseOptions.h"
#include "Commands.h"
#include "SweepPlan.h"
#include "common/AtomicFile.h"
#include "common/Error.h"

extern char** environ;

namespace splat::cli {
namespace {
namespace fs = std::filesystem;

std::atomic<int> g_sweep_signal{0};
extern "C" void onSweepSignal(int sig) { g_sweep_signal.store(sig); }

std::string selfExecutable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("splatsph") : p.string();
}

/// Starts argv with stdout and stderr appended to `log`; the child's pid.
pid_t spawn(const std::vector<std::string>& argv, const std::string& log) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int err = posix_spawn(&pid, argv[0].c_str(), &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (err != 0) throw OutputError("cannot start " + argv[0] + ": " + std::strerror(err));
  return pid;
}

struct Job {
  const SweepRun* run = nullptr;
  std::string dir, pvd, log;
  SweepRunState state = SweepRunState::Fresh;
  // Queued: not started yet (the main loop starts it in grid order); Waiting: its run is over and its
  // metrics wait for a free slot (started by the loop after the exits, never by the main loop).
  enum Stage { Queued, Waiting, Running, Measuring, Over, Failed } stage = Queued;
  pid_t pid = -1;
  std::chrono::steady_clock::time_point started;
  std::string failure;
};

std::string summaryLine(const std::string& dir) {
  std::ifstream in(fs::path(dir) / "metrics_summary.json");
  if (!in) return "";
  nlohmann::json s;
  try {
    s = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return "";
  }
  auto show = [&](const char* k) {
    if (!s.contains(k) || s[k].is_null()) return std::string("n/a");
    if (s[k].is_boolean()) return std::string(s[k].get<bool>() ? "yes" : "no");
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", s[k].get<double>());
    return std::string(b);
  };
  return "xi final " + show("flattening_ratio_final") + ", splashed " + show("splashed") + ", ejected " +
         show("ejected_mass_fraction");
}

}  // namespace

void addSweepCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "sweep",
      "run a case over a grid of key values (--grid key=v1,v2,...), several runs at a time, each into "
      "its own folder with its metrics; resumable; summary.csv of every run; --slurm for a cluster");
  auto opts = std::make_shared<CaseOptions>();
  opts->add(*cmd);
  struct SweepArgs {
    std::vector<std::string> grid;
    std::string output;
    int parallel = 1;
    int threads = 0;
    long only = -1;
    bool gather = false;
    bool slurm = false;
    std::string slurm_time = "24:00:00";
    std::vector<std::string> slurm_options;
  };
  auto args = std::make_shared<SweepArgs>();
  cmd->add_option("--grid", args->grid, "key=v1,v2,...: a grid axis (repeatable; the grid is their product)")
      ->required();
  cmd->add_option("-o,--output", args->output, "sweep folder (default: out/<case name>-sweep)");
  cmd->add_option("-j,--parallel", args->parallel, "runs at a time (default 1)")->check(CLI::PositiveNumber);
  cmd->add_option("-t,--threads", args->threads, "OpenMP threads per run (default: the cores / -j)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--only", args->only,
                  "run only the run of this index (0-based; what a Slurm array task does)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--gather", args->gather,
                "write summary.csv from the runs' folders without running anything");
  cmd->add_flag("--slurm", args->slurm,
                "write sweep.slurm (a job array: one task per run) and gather.sh instead of running");
  cmd->add_option("--slurm-time", args->slurm_time, "the array tasks' time limit (default 24:00:00)");
  cmd->add_option("--slurm-option", args->slurm_options,
                  "an extra #SBATCH option, e.g. --slurm-option=--partition=compute (repeatable)");
  cmd->callback([opts, args, &exit_code] {
    // The plan, and every grid point's case read and validated before anything runs.
    std::vector<GridAxis> axes;
    for (const auto& g : args->grid) axes.push_back(parseGridAxis(g));
    const std::vector<SweepRun> runs = planSweep(axes);
    const std::vector<KeyOverride> sets = opts->overrides();
    std::vector<std::string> case_names;
    for (const auto& r : runs) {
      std::vector<KeyOverride> o = sets;
      o.insert(o.end(), r.grid.begin(), r.grid.end());
      try {
        case_names.push_back(readCase(opts->case_file, o).name);
      } catch (const CaseError& e) {
        throw CaseError("grid point " + r.name, 0, "", e.what());
      }
    }
    if (args->only >= static_cast<long>(runs.size()))
      throw CaseError("command line --only", 0, "",
                      std::to_string(args->only) + " is past the grid's last run (" +
                          std::to_string(runs.size() - 1) + ")");
    const std::string dir =
        fs::absolute(args->output.empty()
                         ? fs::path("out") / (readCase(opts->case_file, sets).name + "-sweep")
                         : fs::path(args->output))
            .lexically_normal()
            .string();
    std::error_code ec;
    fs::create_directories(fs::path(dir) / "logs", ec);
    if (ec) throw OutputError("cannot create the sweep folder '" + dir + "': " + ec.message());

    // The plan on record (what gather and the array tasks rerun).
    nlohmann::json plan;
    plan["case"] = fs::absolute(opts->case_file).lexically_normal().string();
    plan["grid"] = args->grid;
    plan["set"] = opts->sets;
    for (const auto& r : runs)
      plan["runs"].push_back({{"index", r.index}, {"name", r.name}, {"values", r.values}});
    writeFileAtomically(dir + "/sweep.json", plan.dump(2) + "\n");

    const int cores = omp_get_num_procs();
    const int threads = args->threads > 0 ? args->threads : std::max(1, cores / args->parallel);
    const std::string exe = selfExecutable();
    std::vector<std::string> base{exe, "sweep", plan["case"].get<std::string>()};
    for (const auto& g : args->grid) base.insert(base.end(), {"--grid", g});
    for (const auto& s : opts->sets) base.insert(base.end(), {"--set", s});
    base.insert(base.end(), {"-o", dir});

    if (args->slurm) {
      SlurmSpec s;
      s.job_name = "splat-" + case_names.front();
      s.tasks = static_cast<long>(runs.size());
      s.cpus_per_task = threads;
      s.time_limit = args->slurm_time;
      s.options = args->slurm_options;
      s.log_dir = dir + "/logs";
      s.task_command = base;
      s.task_command.insert(s.task_command.end(),
                            {"--only", "$SLURM_ARRAY_TASK_ID", "-t", "$OMP_NUM_THREADS"});
      writeFileAtomically(dir + "/sweep.slurm", slurmScript(s));
      std::string gather =
          "#!/bin/sh\n# Written by splatsph sweep --slurm: summary.csv of the array's runs.\nexec";
      for (const auto& a : base) gather += " " + shellQuote(a);
      gather += " --gather\n";
      writeFileAtomically(dir + "/gather.sh", gather);
      ::chmod((dir + "/gather.sh").c_str(), 0755);
      std::cout << "sweep: " << runs.size() << " runs as a Slurm job array (" << threads << " cores each)\n"
                << "  submit:  sbatch " << dir << "/sweep.slurm\n"
                << "  then:    sh " << dir << "/gather.sh   (summary.csv of the runs finished so far)\n";
      exit_code = kOk;
      return;
    }

    std::vector<Job> jobs;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      if (args->only >= 0 && static_cast<long>(i) != args->only) continue;
      Job j;
      j.run = &runs[i];
      j.dir = dir + "/" + runs[i].name;
      j.pvd = j.dir + "/" + case_names[i] + ".pvd";
      j.log = dir + "/logs/" + runs[i].name + ".log";
      j.state = sweepRunState(j.dir);
      jobs.push_back(j);
    }
    const std::size_t total = runs.size();
    auto tag = [&](const Job& j) {
      return "sweep [" + std::to_string(j.run->index + 1) + "/" + std::to_string(total) + "] " + j.run->name;
    };
    auto summary = [&] {
      writeFileAtomically(dir + "/summary.csv", sweepSummaryCsv(dir, axes, runs));
      return dir + "/summary.csv";
    };
    if (args->gather) {
      std::map<std::string, int> count;
      for (const auto& j : jobs) ++count[sweepRunStateName(j.state)];
      std::cout << "sweep: " << summary() << ":";
      for (const auto& [state, n] : count) std::cout << " " << n << " " << state;
      std::cout << "\n";
      exit_code = kOk;
      return;
    }

    const std::string t = std::to_string(threads);
    auto start = [&](Job& j) {
      std::vector<std::string> argv{exe, "run"};
      if (j.state == SweepRunState::NeedsMetrics) {
        argv = {
            exe, "metrics", j.pvd, "-o", j.dir + "/metrics.csv", "--json", j.dir + "/metrics_summary.json"};
        j.stage = Job::Measuring;
      } else {
        if (j.state == SweepRunState::Resumable) {
          argv.insert(argv.end(), {"--restart", j.dir});
        } else {
          argv.push_back(plan["case"].get<std::string>());
          for (const auto& s : opts->sets) argv.insert(argv.end(), {"--set", s});
          for (const auto& g : j.run->grid) argv.insert(argv.end(), {"--set", g.path + "=" + g.value});
          argv.insert(argv.end(), {"-o", j.dir, "--force"});
        }
        argv.insert(argv.end(), {"-q", "-t", t});
        j.stage = Job::Running;
        j.started = std::chrono::steady_clock::now();
      }
      std::string line = "$";
      for (const auto& a : argv) line += " " + shellQuote(a);
      std::ofstream(j.log, std::ios::app) << line << "\n";
      j.pid = spawn(argv, j.log);
    };

    g_sweep_signal = 0;
    auto prev_int = std::signal(SIGINT, onSweepSignal);
    auto prev_term = std::signal(SIGTERM, onSweepSignal);
    auto prev_hup = std::signal(SIGHUP, onSweepSignal);
    std::size_t next = 0;
    int running = 0;
    bool forwarded = false;
    for (auto& j : jobs)
      if (j.state == SweepRunState::Done) {
        j.stage = Job::Over;
        std::cerr << tag(j) << ": kept (finished earlier: " << runEnd(j.dir) << ")\n";
      }
    while (true) {
      const int sig = g_sweep_signal.load();
      if (sig && !forwarded) {  // every run writes its last frame and checkpoint; a rerun continues them
        for (auto& j : jobs)
          if (j.pid > 0) kill(j.pid, SIGTERM);
        forwarded = true;
      }
      while (!sig && running < args->parallel && next < jobs.size()) {
        Job& j = jobs[next++];
        if (j.stage != Job::Queued) continue;  // kept, or already started below
        std::cerr << tag(j) << ": "
                  << (j.state == SweepRunState::Resumable      ? "continuing from its checkpoint"
                      : j.state == SweepRunState::NeedsMetrics ? "measuring"
                                                               : "running")
                  << " (log " << j.log << ")\n";
        start(j);
        ++running;
      }
      if (running == 0) break;
      int status = 0;
      const pid_t pid = waitpid(-1, &status, WNOHANG);
      if (pid <= 0) {
        usleep(50000);
        continue;
      }
      for (auto& j : jobs) {
        if (j.pid != pid) continue;
        j.pid = -1;
        --running;
        const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        if (j.stage == Job::Running) {
          const double wall =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - j.started).count();
          const std::string end = runEnd(j.dir);
          if ((code == kOk || code == kUnstable) && fs::exists(j.pvd) && !g_sweep_signal.load()) {
            std::cerr << tag(j) << ": " << end << " in " << static_cast<long>(wall + 0.5)
                      << " s; measuring\n";
            j.state = SweepRunState::NeedsMetrics;
            if (running < args->parallel) {
              start(j);
              ++running;
            } else {
              j.stage = Job::Waiting;  // started again below
            }
          } else {
            j.stage = Job::Failed;
            j.failure = code >= 128 ? "interrupted" : "exit " + std::to_string(code);
            std::cerr << tag(j) << ": " << j.failure << " after " << static_cast<long>(wall + 0.5)
                      << " s (log " << j.log << ")\n";
          }
        } else if (j.stage == Job::Measuring) {
          if (code == kOk) {
            j.stage = Job::Over;
            std::cerr << tag(j) << ": done: " << summaryLine(j.dir) << "\n";
          } else {
            j.stage = Job::Failed;
            j.failure = "metrics exit " + std::to_string(code);
            std::cerr << tag(j) << ": metrics failed, exit " << code << " (log " << j.log << ")\n";
          }
        }
      }
      for (auto& j : jobs)  // a run over whose metrics waited for a free slot
        if (j.stage == Job::Waiting && j.state == SweepRunState::NeedsMetrics && running < args->parallel &&
            !g_sweep_signal.load()) {
          start(j);
          ++running;
        }
    }
    std::signal(SIGINT, prev_int);
    std::signal(SIGTERM, prev_term);
    std::signal(SIGHUP, prev_hup);

    int over = 0, failed = 0;
    for (const auto& j : jobs) over += j.stage == Job::Over, failed += j.stage == Job::Failed;
    const std::string csv = args->only >= 0 ? std::string() : summary();  // array tasks leave it to gather
    std::cout << "sweep: " << over << " of " << jobs.size() << " runs done";
    if (failed) std::cout << ", " << failed << " not (see their logs)";
    if (!csv.empty()) std::cout << "; " << csv;
    std::cout << "\n";
    if (const int sig = g_sweep_signal.load()) {
      std::cerr << "sweep interrupted (signal " << sig << "): run it again to continue\n";
      exit_code = 128 + sig;
    } else {
      exit_code = failed ? kInternal : kOk;
    }
  });
}

}  // namespace splat::cli
