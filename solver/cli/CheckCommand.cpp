// splatsph check CASE.toml: validate a case and print what the run will cost, spending nothing.
#include <iostream>

#include "CaseOptions.h"
#include "CheckReport.h"
#include "Commands.h"

namespace splat::cli {

void addCheckCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("check",
                                 "validate a case and print Re, We, Oh, K, the critical angle, "
                                 "particle count, dt, steps and memory");
  auto opts = std::make_shared<CaseOptions>();
  opts->add(*cmd);
  auto brief = std::make_shared<bool>(false);
  cmd->add_flag("--brief", *brief, "omit the resolved case");
  cmd->callback([opts, brief, &exit_code] {
    const Case c = opts->read();
    const auto sim = makeSimulation(c);
    printCheckReport(std::cout, c, sim->estimate(), !*brief);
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
