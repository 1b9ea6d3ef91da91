#pragma once
// The options every case-reading subcommand shares: the case file and --set overrides.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "case/CaseReader.h"

namespace splat::cli {

struct CaseOptions {
  std::string case_file;
  std::vector<std::string> sets;

  void add(CLI::App& cmd, bool required = true) {
    auto* opt = cmd.add_option("case", case_file, "case file (TOML)");
    if (required) opt->required();
    cmd.add_option("--set", sets, "override a key: --set droplet.impact_angle=60 (repeatable)");
  }
  std::vector<KeyOverride> overrides() const {
    std::vector<KeyOverride> o;
    for (const auto& s : sets) o.push_back(parseOverride(s));
    return o;
  }
  Case read() const { return readCase(case_file, overrides()); }
};

}  // namespace splat::cli
