// splatsph compare RUN_A.pvd RUN_B.pvd ... -o DIR [--labels A,B,...]: the metrics of each run
// (DIR/<label>/metrics.csv) and the plots of `splatsph metrics --plot` with the runs overlaid.
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

#include "Commands.h"
#include "RunPlots.h"
#include "SharedScripts.h"
#include "SplatMetricsCommand.h"

namespace splat::cli {

namespace fs = std::filesystem;

void addCompareCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "compare", "the metrics plots of several runs overlaid: RUN_A.pvd RUN_B.pvd ... -o DIR");
  struct CompareArgs {
    std::vector<std::string> runs;
    std::string output;
    std::vector<std::string> labels;
  };
  auto args = std::make_shared<CompareArgs>();
  cmd->add_option("runs", args->runs, "two or more runs (.pvd)")->required()->expected(2, -1);
  cmd->add_option("-o,--output", args->output,
                  "output folder (plots, and each run's metrics in a sub-folder)")
      ->required();
  cmd->add_option("--labels", args->labels, "legend entries, one per run (default: the run folders' names)")
      ->delimiter(',');
  cmd->callback([args, &exit_code] {
    if (!args->labels.empty() && args->labels.size() != args->runs.size()) {
      std::cerr << "error: compare: --labels gives " << args->labels.size() << " labels for "
                << args->runs.size() << " runs\n";
      exit_code = kBadInput;
      return;
    }
    std::vector<PlotRun> runs;
    std::set<std::string> used;
    for (std::size_t k = 0; k < args->runs.size(); ++k) {
      const std::string& pvd = args->runs[k];
      if (fs::path(pvd).extension() != ".pvd") {
        std::cerr << "error: compare: '" << pvd << "' is not a run index (.pvd)\n";
        exit_code = kBadInput;
        return;
      }
      PlotRun r = plotRunOf(pvd, "");
      const std::string base = r.label;  // the run folder's name
      if (!args->labels.empty()) r.label = args->labels[k];
      for (int n = 2; used.count(r.label); ++n) {  // two runs in folders of the same name
        std::ostringstream s;
        s << base << "-" << n;
        r.label = s.str();
      }
      used.insert(r.label);
      const fs::path dir = fs::path(args->output) / r.label;
      r.metrics_csv = (dir / "metrics.csv").string();
      try {
        fs::create_directories(dir);
        exit_code = runMetricsCommand(pvd, r.metrics_csv, (dir / "metrics_summary.json").string(), std::cout);
      } catch (const MetricsInputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        exit_code = kBadInput;
      } catch (const std::exception& e) {  // MetricsOutputError, a folder that cannot be made
        std::cerr << "error: compare: " << e.what() << "\n";
        exit_code = kOutput;
      }
      if (exit_code != 0) return;
      runs.push_back(r);
    }
    try {
      exit_code = writeRunPlots(plotInputsJson(runs, args->output), args->output, "compare");
    } catch (const std::exception& e) {
      std::cerr << "error: compare: " << e.what() << "\n";
      exit_code = kBadInput;
    }
  });
}

}  // namespace splat::cli
