#pragma once
// What `splatsph check` prints before anything is spent: the resolved case, the dimensionless
// groups (Eqs. 14-18), particle counts, dt and its governing limit, steps to the end, memory.
#include <ostream>

#include "case/Case.h"
#include "sim/Simulation.h"

namespace splat {

/// Steps `sim` for at most `max_seconds` of wall time (one untimed step first, then up to `max_steps`)
/// and records the seconds a step took in `e`. An unstable first step is left to the caller (it throws
/// InstabilityError: the case cannot run as it is).
void timeSteps(Simulation& sim, RunEstimate& e, double max_seconds = 1.0, int max_steps = 20);

void printCheckReport(std::ostream& os, const Case& c, const RunEstimate& e, bool with_resolved_case);

}  // namespace splat
