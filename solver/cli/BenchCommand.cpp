// splatsph bench: particle-steps/s, pair evaluations/s and memory per particle of the SPH core on
// the validation dam breaks (solver/app/Benchmark.h), at 1 and 2 OpenMP threads by default.
#include <fstream>
#include <iostream>

#include "Benchmark.h"
#include "Commands.h"
#include "common/Error.h"

namespace splat::cli {

void addBenchCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("bench",
                                 "time the SPH core on the 2D (~3,600 particles) and 3D (~38,000) "
                                 "dam breaks: particle-steps/s, pairs/s, memory per particle");
  auto opts = std::make_shared<BenchOptions>();
  auto scene = std::make_shared<std::string>("all");
  auto json = std::make_shared<std::string>();
  cmd->add_option("--scene", *scene, "2d, 3d or all")->check(CLI::IsMember({"2d", "3d", "all"}));
  cmd->add_option("--steps", opts->steps, "timed steps per run (default: 1000 in 2D, 100 in 3D)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--warmup", opts->warmup_steps, "untimed steps before timing")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--threads", opts->threads, "OpenMP thread counts, e.g. --threads 1 2")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--cases", opts->case_dir,
                  "folder with dambreak-2d.toml and dambreak-3d.toml "
                  "(default: the source tree's cases/validation)");
  cmd->add_option("--json", *json, "also write the results as JSON to this file");
  cmd->callback([opts, scene, json, &exit_code] {
    if (*scene != "all") opts->scenes = {*scene};
    const auto results = runBenchmark(*opts, std::cerr);
    printBenchTable(std::cout, results);
    if (!json->empty()) {
      std::ofstream f(*json);
      if (!(f << benchJson(results))) throw OutputError("cannot write " + *json);
      std::cout << "wrote " << *json << "\n";
    }
    exit_code = kOk;
  });
}

}  // namespace splat::cli
