#pragma once
// What `splatsph check` prints before anything is spent: the resolved case, the dimensionless
// groups (Eqs. 14-18), particle counts, dt and its governing limit, steps to the end, memory.
#include <ostream>

#include "case/Case.h"
#include "sim/Simulation.h"

namespace splat {

void printCheckReport(std::ostream& os, const Case& c, const RunEstimate& e, bool with_resolved_case);

}  // namespace splat
