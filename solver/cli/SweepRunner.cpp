#include "SweepRunner.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "Commands.h"
#include "common/Error.h"

extern char** environ;

namespace splat::cli {
namespace {
namespace fs = std::filesystem;

std::atomic<int> g_sweep_signal{0};
extern "C" void onSweepSignal(int sig) { g_sweep_signal.store(sig); }

}  // namespace

std::string selfExecutable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("splatsph") : p.string();
}

namespace {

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

SweepRunnerResult runSweepJobs(const SweepRunnerSpec& spec, const std::vector<SweepRun>& runs,
                               const std::vector<std::string>& case_names, long only) {
  std::error_code ec;
  fs::create_directories(fs::path(spec.dir) / "logs", ec);
  if (ec) throw OutputError("cannot create the folder '" + spec.dir + "/logs': " + ec.message());
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (only >= 0 && static_cast<long>(i) != only) continue;
    Job j;
    j.run = &runs[i];
    j.dir = spec.dir + "/" + runs[i].name;
    j.pvd = j.dir + "/" + case_names[i] + ".pvd";
    j.log = spec.dir + "/logs/" + runs[i].name + ".log";
    j.state = sweepRunState(j.dir);
    jobs.push_back(j);
  }
  const std::size_t total = spec.total > 0 ? spec.total : runs.size();
  const std::string exe = selfExecutable();
  auto tag = [&](const Job& j) {
    return spec.label + " [" + std::to_string(j.run->index + 1) + "/" + std::to_string(total) + "] " +
           j.run->name;
  };
  const std::string t = std::to_string(spec.threads);
  auto start = [&](Job& j) {
    std::vector<std::string> argv{exe, "run"};
    if (j.state == SweepRunState::NeedsMetrics) {
      argv = {exe, "metrics", j.pvd, "-o", j.dir + "/metrics.csv", "--json", j.dir + "/metrics_summary.json"};
      j.stage = Job::Measuring;
    } else {
      if (j.state == SweepRunState::Resumable) {
        argv.insert(argv.end(), {"--restart", j.dir});
      } else {
        argv.push_back(spec.case_file);
        for (const auto& s : spec.sets) argv.insert(argv.end(), {"--set", s});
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
    while (!sig && running < spec.parallel && next < jobs.size()) {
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
          std::cerr << tag(j) << ": " << end << " in " << static_cast<long>(wall + 0.5) << " s; measuring\n";
          j.state = SweepRunState::NeedsMetrics;
          if (running < spec.parallel) {
            start(j);
            ++running;
          } else {
            j.stage = Job::Waiting;  // started again below
          }
        } else {
          j.stage = Job::Failed;
          j.failure = code >= 128 ? "interrupted" : "exit " + std::to_string(code);
          std::cerr << tag(j) << ": " << j.failure << " after " << static_cast<long>(wall + 0.5) << " s (log "
                    << j.log << ")\n";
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
      if (j.stage == Job::Waiting && j.state == SweepRunState::NeedsMetrics && running < spec.parallel &&
          !g_sweep_signal.load()) {
        start(j);
        ++running;
      }
  }
  std::signal(SIGINT, prev_int);
  std::signal(SIGTERM, prev_term);
  std::signal(SIGHUP, prev_hup);

  SweepRunnerResult result;
  result.jobs = static_cast<int>(jobs.size());
  for (const auto& j : jobs) result.over += j.stage == Job::Over, result.failed += j.stage == Job::Failed;
  result.signal = g_sweep_signal.load();
  return result;
}

}  // namespace splat::cli
