#pragma once
// What `check` and `run` warn about before anything runs: choices that are allowed but that a user
// almost never means (a fixed dt past the stable limit, a droplet a handful of particles across).
// Choices that cannot work are refused by validateCase (case/CaseValidation.h) instead.
#include <string>
#include <vector>

#include "case/Case.h"
#include "sim/Simulation.h"

namespace splat {

struct CaseWarning {
  std::string key;   ///< the case key to change
  std::string text;  ///< what is wrong and what to do
};

/// Fewer droplet spacings per diameter than this is warned about: the spread and splash metrics need
/// about 20 (docs/physics-models.md, "Resolution"); 8 is where a droplet still has an interior.
constexpr double kCoarseDropletSpacings = 8.0;
/// Frames beyond this many bytes (uncompressed) in all are warned about.
constexpr double kLargeOutputBytes = 2.0 * 1024 * 1024 * 1024;

std::vector<CaseWarning> caseWarnings(const Case& c, const RunEstimate& e);

}  // namespace splat
