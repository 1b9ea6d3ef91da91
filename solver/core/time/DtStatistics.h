#pragma once
// What the adaptive time step did over a run (run.json): recorded by TimeStepControl.
#include <map>
#include <string>
#include <vector>

namespace splat {

/// Time-step statistics for run.json.
struct DtStatistics {
  long steps = 0;
  double min = 0.0, max = 0.0, mean = 0.0;
  std::map<std::string, long>
      governing;  ///< limit name (cfl, viscous, force, capillary, thermal, fixed) -> steps
  std::vector<double> histogram_edges;  ///< log-spaced bin edges, s
  std::vector<long> histogram_counts;
};

}  // namespace splat
