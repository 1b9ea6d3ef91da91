// splatsph metrics RUN.pvd|FRAME.vtp [-o metrics.csv] [--json summary.json]: the splat metrics of
// every frame as CSV and the run summary as JSON (docs/metrics.md; vtkfilters/command).
#include <iostream>

#include "Commands.h"
#include "SplatMetricsCommand.h"

namespace splat::cli {

void addMetricsCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("metrics",
                                 "splat metrics of a run (.pvd) or a frame (.vtp): a CSV table against "
                                 "time and a JSON summary (docs/metrics.md)");
  struct MetricsArgs {
    std::string input;
    std::string csv;
    std::string json;
  };
  auto args = std::make_shared<MetricsArgs>();
  cmd->add_option("input", args->input, "RUN.pvd or FRAME.vtp")->required();
  cmd->add_option("-o,--output", args->csv, "CSV table (default: metrics.csv next to the input)");
  cmd->add_option("--json", args->json, "JSON summary (default: metrics_summary.json next to the input)");
  cmd->callback([args, &exit_code] {
    try {
      exit_code = runMetricsCommand(args->input, args->csv, args->json, std::cout);
    } catch (const MetricsInputError& e) {
      std::cerr << "error: " << e.what() << "\n";
      exit_code = kBadInput;
    } catch (const MetricsOutputError& e) {
      std::cerr << "error: " << e.what() << "\n";
      exit_code = kOutput;
    }
  });
}

}  // namespace splat::cli
