#pragma once
// Runs a list of case runs, several at a time, each `splatsph run` into its own folder and then
// `splatsph metrics` on it: the engine of `splatsph sweep` and `splatsph study`. A finished run is kept,
// an interrupted one continues from its checkpoint; SIGINT/SIGTERM/SIGHUP reach every run, which writes
// its last frame and checkpoint, so running the same list again continues it.
#include <string>
#include <vector>

#include "SweepPlan.h"

namespace splat::cli {

struct SweepRunnerSpec {
  std::string label = "sweep";    ///< prefixes the progress lines ("sweep [2/9] speed=40: ...")
  std::string dir;                ///< the folder of the runs (absolute); logs go to dir/logs
  std::string case_file;          ///< absolute
  std::vector<std::string> sets;  ///< --set texts every run gets before its own overrides
  int parallel = 1;               ///< runs at a time
  int threads = 1;                ///< OpenMP threads per run
  std::size_t total = 0;          ///< the N of "[i/N]" (0: the number of runs given)
};

struct SweepRunnerResult {
  int jobs = 0, over = 0, failed = 0;
  int signal = 0;  ///< the signal that stopped the runner, 0 if none
};

/// The path of the executable running now (/proc/self/exe), "splatsph" if unknown.
std::string selfExecutable();

/// Runs `runs` (case_names[i]: run i's case name, its .pvd's stem); with only >= 0 just run `only`.
SweepRunnerResult runSweepJobs(const SweepRunnerSpec& spec, const std::vector<SweepRun>& runs,
                               const std::vector<std::string>& case_names, long only = -1);

}  // namespace splat::cli
