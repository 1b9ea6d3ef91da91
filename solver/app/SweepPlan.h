#pragma once
// `splatsph sweep`: the grid of runs over case keys (--grid key=v1,v2,...), each run's folder and
// state, the Slurm job-array script that runs the same grid on a cluster, and the summary CSV
// gathered from the finished runs. VTK-free; the CLI (cli/SweepCommand.cpp) starts the processes.
#include <string>
#include <vector>

#include "case/CaseReader.h"

namespace splat {

/// One --grid argument: a case key and the values it takes.
struct GridAxis {
  std::string key;
  std::vector<std::string> values;  ///< TOML value texts, as --set takes them
};

/// Parses "key=v1,v2,...": commas inside [...] or quotes belong to the value
/// ("physics.gravity=[0,0,-9.81],[0,0,0]"). Throws CaseError naming the argument when it has no '=', no
/// value, an empty value or a repeated one.
GridAxis parseGridAxis(const std::string& argument);

struct SweepRun {
  long index = 0;
  std::string name;                 ///< the run's folder under the sweep folder: "impact_angle=10__speed=80"
  std::vector<KeyOverride> grid;    ///< this grid point's overrides
  std::vector<std::string> values;  ///< the values, one per axis
};

/// Every grid point (the first axis varies slowest), named by the last part of each key and its value.
/// Throws CaseError when a key is on two axes.
std::vector<SweepRun> planSweep(const std::vector<GridAxis>& axes);

/// Where a run of the sweep stands, from what its folder holds.
enum class SweepRunState {
  Fresh,         ///< nothing to keep: (re)start it
  Resumable,     ///< a checkpoint of an unfinished run: --restart
  NeedsMetrics,  ///< the run is over; its metrics summary is missing
  Done,          ///< over, metrics written: kept
};
SweepRunState sweepRunState(const std::string& run_dir);
const char* sweepRunStateName(SweepRunState s);
/// How a finished run ended ("completed", "finished", "unstable", ...), from its run.json; "" if none.
std::string runEnd(const std::string& run_dir);

/// A CSV cell: as it is, or quoted (with its quotes doubled) when it holds a comma, a quote or a newline.
std::string csvCell(const std::string& s);

/// Single-quotes an argument for a POSIX shell.
std::string shellQuote(const std::string& s);

struct SlurmSpec {
  std::string job_name;
  long tasks = 0;
  int cpus_per_task = 1;
  std::string time_limit = "24:00:00";
  std::vector<std::string> options;  ///< extra "#SBATCH" options, e.g. "--partition=compute"
  std::string log_dir;
  std::vector<std::string> task_command;  ///< argv of one task; "$SLURM_ARRAY_TASK_ID" is passed unquoted
};
/// The job-array script: task i runs the sweep's run i.
std::string slurmScript(const SlurmSpec& s);

/// summary.csv: one row per run in plan order -- the run's name, its grid values, its state and end,
/// wall time, steps and frames (run.json), then every scalar of its metrics summary (metrics_summary.json;
/// null: empty). Columns are the union over the runs.
std::string sweepSummaryCsv(const std::string& sweep_dir, const std::vector<GridAxis>& axes,
                            const std::vector<SweepRun>& runs);

}  // namespace splat
