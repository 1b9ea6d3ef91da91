// splatsph metrics RUN.pvd|FRAME.vtp [-o metrics.csv] [--json summary.json] [--plot [DIR]]: the splat
// metrics of every frame as CSV and the run summary as JSON (docs/metrics.md; vtkfilters/command),
// and with --plot the PNG plots of a run against time (SharedScripts.h, pvplugin/scripts/splat_plots.py).
#include <filesystem>
#include <iostream>

#include "Commands.h"
#include "RunPlots.h"
#include "SharedScripts.h"
#include "SplatMetricsCommand.h"

namespace splat::cli {

namespace fs = std::filesystem;

void addMetricsCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("metrics",
                                 "splat metrics of a run (.pvd) or a frame (.vtp): a CSV table against "
                                 "time and a JSON summary (docs/metrics.md); --plot: PNG plots of them");
  struct MetricsArgs {
    std::string input;
    std::string csv;
    std::string json;
    std::string plot;
  };
  auto args = std::make_shared<MetricsArgs>();
  cmd->add_option("input", args->input, "RUN.pvd or FRAME.vtp")->required();
  cmd->add_option("-o,--output", args->csv, "CSV table (default: metrics.csv next to the input)");
  cmd->add_option("--json", args->json, "JSON summary (default: metrics_summary.json next to the input)");
  auto* plot = cmd->add_option("--plot", args->plot,
                               "also PNG plots against time (flattening ratio with the correlation that "
                               "applies, deposited/ejected mass, phases, frozen front with the Neumann "
                               "solution, maximum speed, energy budget) into DIR (default: plots/ next to "
                               "the input)")
                   ->expected(0, 1)
                   ->type_name("[DIR]");
  cmd->callback([args, plot, &exit_code] {
    try {
      exit_code = runMetricsCommand(args->input, args->csv, args->json, std::cout);
    } catch (const MetricsInputError& e) {
      std::cerr << "error: " << e.what() << "\n";
      exit_code = kBadInput;
      return;
    } catch (const MetricsOutputError& e) {
      std::cerr << "error: " << e.what() << "\n";
      exit_code = kOutput;
      return;
    }
    if (exit_code != 0 || plot->count() == 0) return;
    const fs::path in(args->input);
    const fs::path dir = in.has_parent_path() ? in.parent_path() : fs::path(".");
    const std::string csv = args->csv.empty() ? (dir / "metrics.csv").string() : args->csv;
    const std::string out = args->plot.empty() ? (dir / "plots").string() : args->plot;
    try {
      exit_code = writeRunPlots(plotInputsJson({plotRunOf(args->input, csv)}, out), out, "metrics --plot");
    } catch (const std::exception& e) {  // a case.resolved.toml that does not read
      std::cerr << "error: metrics --plot: " << e.what() << "\n";
      exit_code = kBadInput;
    }
  });
}

}  // namespace splat::cli
