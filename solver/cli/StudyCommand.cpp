// splatsph study CASE.toml: one scene over a matrix of numerical choices -- a resolution ladder and
// one-at-a-time variations of the kernel, h/dx, c0, the CFL coefficient, the density formulation, the
// viscosity and the heat model (or the --vary axes given) -- run through the sweep runner, then each
// run's cost and metrics, each metric's error against the finest rung, the observed order and the
// Richardson extrapolation: study.json, study.csv (app/StudyAnalysis.h).
#include <omp.h>

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "CaseOptions.h"
#include "Commands.h"
#include "StudyAnalysis.h"
#include "StudyPlan.h"
#include "SweepRunner.h"
#include "common/AtomicFile.h"
#include "common/Error.h"

namespace splat::cli {
namespace fs = std::filesystem;

void addStudyCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "study",
      "run a case over a matrix of numerical choices (a resolution ladder and one-at-a-time variations) "
      "and report each run's cost, its metrics' errors against the finest run and the observed order");
  auto opts = std::make_shared<CaseOptions>();
  opts->add(*cmd);
  struct StudyArgs {
    std::string ladder;
    std::vector<std::string> vary;
    bool no_variations = false;
    std::string noise;
    std::string output;
    int parallel = 1;
    int threads = 0;
    double layer_time = 1e-5;
    bool report = false;
  };
  auto args = std::make_shared<StudyArgs>();
  cmd->add_option("--ladder", args->ladder,
                  "key=v1,v2,... coarse to fine: the resolution ladder (default numerics.spacing: 2D 3, 1.5, "
                  "0.75, 0.375 um; 3D 3, 2, 1.5 um); 'none': no ladder");
  cmd->add_option("--vary", args->vary,
                  "key=v1,v2,...: each value is one run with that key alone changed (repeatable; default: "
                  "every kernel, h/dx x0.75 and x1.25, c0 x0.5 and x2, CFL x0.5 and x2, both density "
                  "formulations, both viscosities, heat and phase change off)");
  cmd->add_option(
      "--noise", args->noise,
      "key=v1,v2,...: runs changed by far less than any case could mean, whose spread from the "
      "baseline is the noise floor a choice must exceed (default: the impact speed x (1 +- 1e-6)); "
      "'none': no noise runs");
  cmd->add_flag("--no-variations", args->no_variations, "the ladder alone");
  cmd->add_option("-o,--output", args->output, "study folder (default: out/<case name>-study)");
  cmd->add_option("-j,--parallel", args->parallel, "runs at a time (default 1)")->check(CLI::PositiveNumber);
  cmd->add_option("-t,--threads", args->threads, "OpenMP threads per run (default: the cores / -j)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--layer-time", args->layer_time,
                  "when the frozen-layer thickness is read (s, default 1e-5)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--report", args->report, "write study.json and study.csv from the runs there, run nothing");
  cmd->callback([opts, args, &exit_code] {
    const std::vector<KeyOverride> sets = opts->overrides();
    const Case base = readCase(opts->case_file, sets);
    StudyPlan plan;
    if (args->ladder != "none")
      plan.ladder = args->ladder.empty() ? defaultLadder(base.dimension) : parseGridAxis(args->ladder);
    if (!args->no_variations) {
      if (args->vary.empty()) {
        StudyBaseline b;
        b.smoothing_ratio = base.numerics.smoothing_ratio;
        b.sound_speed = base.numerics.sound_speed > 0 ? base.numerics.sound_speed : 10.0 * base.droplet.speed;
        b.cfl = base.time.cfl;
        plan.variations = defaultVariations(b);
      } else {
        for (const auto& v : args->vary) plan.variations.push_back(parseGridAxis(v));
      }
    }
    if (args->noise != "none")
      plan.noise = args->noise.empty() ? defaultNoise(base.droplet.enabled ? base.droplet.speed : 0.0)
                                       : parseGridAxis(args->noise);
    std::vector<StudyRun> runs = planStudy(plan);

    // Every run's case read and validated before anything runs; identical ones merged.
    std::vector<std::string> resolved, case_names;
    std::vector<double> spacing(runs.size(), 0.0);
    for (std::size_t i = 0; i < runs.size(); ++i) {
      std::vector<KeyOverride> o = sets;
      o.insert(o.end(), runs[i].run.grid.begin(), runs[i].run.grid.end());
      Case c;
      try {
        c = readCase(opts->case_file, o);
      } catch (const CaseError& e) {
        throw CaseError("study run " + runs[i].run.name, 0, "", e.what());
      }
      resolved.push_back(resolvedCaseToml(c));
      case_names.push_back(c.name);
      if (runs[i].axis == "ladder") spacing[i] = c.numerics.spacing;
    }
    mergeIdenticalRuns(runs, resolved);

    const std::string dir =
        fs::absolute(args->output.empty() ? fs::path("out") / (base.name + "-study") : fs::path(args->output))
            .lexically_normal()
            .string();
    if (args->report && !fs::is_directory(dir))
      throw CaseError(
          "command line --report", 0, "",
          "there is no study in '" + dir + "': run the study first (the same command without --report)");
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw OutputError("cannot create the study folder '" + dir + "': " + ec.message());
    nlohmann::json record;
    record["case"] = fs::absolute(opts->case_file).lexically_normal().string();
    record["set"] = opts->sets;
    record["ladder"] = {{"key", plan.ladder.key}, {"values", plan.ladder.values}};
    for (const auto& v : plan.variations)
      record["variations"].push_back({{"key", v.key}, {"values", v.values}});
    record["noise"] = {{"key", plan.noise.key}, {"values", plan.noise.values}};
    for (const auto& r : runs)
      record["runs"].push_back({{"name", r.run.name},
                                {"axis", r.axis},
                                {"value", r.value},
                                {"same_as", r.same_as >= 0 ? runs[r.same_as].run.name : ""}});
    writeFileAtomically(dir + "/study-plan.json", record.dump(2) + "\n");

    SweepRunnerResult result;
    if (!args->report) {
      std::vector<SweepRun> todo;
      std::vector<std::string> todo_names;
      for (std::size_t i = 0; i < runs.size(); ++i)
        if (runs[i].same_as < 0) todo.push_back(runs[i].run), todo_names.push_back(case_names[i]);
      for (std::size_t i = 0; i < runs.size(); ++i)
        if (runs[i].same_as >= 0)
          std::cerr << "study: " << runs[i].run.name << " is the same case as "
                    << runs[runs[i].same_as].run.name << "\n";
      SweepRunnerSpec spec;
      spec.label = "study";
      spec.dir = dir;
      spec.case_file = record["case"].get<std::string>();
      spec.sets = opts->sets;
      spec.parallel = args->parallel;
      spec.total = runs.size();
      spec.threads = args->threads > 0 ? args->threads : std::max(1, omp_get_num_procs() / args->parallel);
      result = runSweepJobs(spec, todo, todo_names);
    }

    StudyInput in;
    in.dir = dir;
    in.runs = runs;
    in.ladder_spacing = spacing;
    in.layer_time = args->layer_time;
    nlohmann::json study = analyseStudy(in);
    study["case"] = record["case"];
    study["set"] = record["set"];
    writeFileAtomically(dir + "/study.json", study.dump(2) + "\n");
    writeFileAtomically(dir + "/study.csv", studyCsv(study));
    std::cout << studyTable(study) << "study: " << dir << "/study.json, " << dir << "/study.csv\n";
    if (result.signal) {
      std::cerr << "study interrupted (signal " << result.signal << "): run it again to continue\n";
      exit_code = 128 + result.signal;
    } else {
      if (result.failed) std::cerr << "study: " << result.failed << " runs failed (see " << dir << "/logs)\n";
      exit_code = result.failed ? kInternal : kOk;
    }
  });
}

}  // namespace splat::cli
