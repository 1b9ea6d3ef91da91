// splatsph check CASE.toml: validate a case and print what the run will cost, timing a few steps
// (at most about a second) for the wall-time estimate.
#include <iostream>

#include "CaseOptions.h"
#include "CheckReport.h"
#include "Commands.h"
#include "common/Error.h"

namespace splat::cli {

void addCheckCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("check",
                                 "validate a case and print Re, We, Oh, K, the critical angle, "
                                 "particle count, dt, steps and memory");
  auto opts = std::make_shared<CaseOptions>();
  opts->add(*cmd);
  auto brief = std::make_shared<bool>(false);
  auto no_timing = std::make_shared<bool>(false);
  cmd->add_flag("--brief", *brief, "omit the resolved case");
  cmd->add_flag("--no-timing", *no_timing,
                "do not time a few steps (at most about 1 s) for the wall-time estimate");
  cmd->callback([opts, brief, no_timing, &exit_code] {
    const Case c = opts->read();
    const auto sim = makeSimulation(c);
    RunEstimate e = sim->estimate();
    if (!*no_timing) {
      try {
        timeSteps(*sim, e);
      } catch (const InstabilityError& err) {  // the case as it is cannot run: said among the warnings
        e.timing_failure = err.what();
      }
    }
    printCheckReport(std::cout, c, e, !*brief);
    exit_code = kOk;
  });
}

void addCaseFormatCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("case-format", "print the case-file reference (docs/case-format.md)");
  cmd->callback([&exit_code] {
    std::cout << caseFormatMarkdown();
    exit_code = kOk;
  });
}

}  // namespace splat::cli
