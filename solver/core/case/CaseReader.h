#pragma once
// Reads a TOML case file into a validated Case. Unknown keys, wrong types and out-of-range values
// throw CaseError with file:line, the key and what is allowed.
#include <string>
#include <vector>

#include "case/Case.h"

namespace splat {

/// One `--set key.path=value` override from the command line.
struct KeyOverride {
  std::string path;
  std::string
      value;  ///< TOML value text ("0.5", "\"wendland_c2\"", "[0,0,-9.81]"); bare words become strings
};

/// Parses "key.path=value" (throws CaseError naming the argument when it has no '=').
KeyOverride parseOverride(const std::string& argument);
/// The override key.path = value with the number in full precision (%.17g round-trips a double;
/// std::to_string keeps 6 decimals, so 1.5e-6 became 2e-6).
KeyOverride numberOverride(const std::string& path, double value);

/// Reads and validates `path`; overrides are applied on top of the file before validation.
Case readCase(const std::string& path, const std::vector<KeyOverride>& overrides = {});

/// Reads a case from TOML text (tests); `name` stands for the file in messages.
Case readCaseString(const std::string& text, const std::string& name,
                    const std::vector<KeyOverride>& overrides = {}, const std::string& base_dir = ".");

/// The resolved case as TOML: every key with its value, the material written inline.
std::string resolvedCaseToml(const Case& c);

/// docs/case-format.md, generated from the schema.
std::string caseFormatMarkdown();

}  // namespace splat
