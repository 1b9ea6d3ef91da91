// splatsph sweep CASE.toml --grid key=v1,v2,... [--grid ...]: runs a case over a grid of key values,
// several runs at a time, each into its own folder with its metrics; resumable (finished runs are kept,
// interrupted ones continue from their checkpoint); a summary CSV of every run's metrics and wall time.
// --slurm writes a job-array script that runs the same grid on a cluster, and the gather command.
#include <omp.h>
#include <sys/stat.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "CaseOptions.h"
#include "Commands.h"
#include "SweepPlan.h"
#include "SweepRunner.h"
#include "common/AtomicFile.h"
#include "common/Error.h"

namespace splat::cli {
namespace fs = std::filesystem;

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

    auto summary = [&] {
      writeFileAtomically(dir + "/summary.csv", sweepSummaryCsv(dir, axes, runs));
      return dir + "/summary.csv";
    };
    if (args->gather) {
      std::map<std::string, int> count;
      for (std::size_t i = 0; i < runs.size(); ++i)
        if (args->only < 0 || static_cast<long>(i) == args->only)
          ++count[sweepRunStateName(sweepRunState(dir + "/" + runs[i].name))];
      std::cout << "sweep: " << summary() << ":";
      for (const auto& [state, n] : count) std::cout << " " << n << " " << state;
      std::cout << "\n";
      exit_code = kOk;
      return;
    }

    SweepRunnerSpec spec;
    spec.dir = dir;
    spec.case_file = plan["case"].get<std::string>();
    spec.sets = opts->sets;
    spec.parallel = args->parallel;
    spec.threads = threads;
    const SweepRunnerResult r = runSweepJobs(spec, runs, case_names, args->only);
    const std::string csv = args->only >= 0 ? std::string() : summary();  // array tasks leave it to gather
    std::cout << "sweep: " << r.over << " of " << r.jobs << " runs done";
    if (r.failed) std::cout << ", " << r.failed << " not (see their logs)";
    if (!csv.empty()) std::cout << "; " << csv;
    std::cout << "\n";
    if (r.signal) {
      std::cerr << "sweep interrupted (signal " << r.signal << "): run it again to continue\n";
      exit_code = 128 + r.signal;
    } else {
      exit_code = r.failed ? kInternal : kOk;
    }
  });
}

}  // namespace splat::cli
