#pragma once
// `splatsph metrics RUN.pvd [-o metrics.csv] [--json summary.json]`: the metrics table of every
// frame (vtkSplatMetrics over time) as CSV and the run summary as JSON (docs/metrics.md).
// Target: splat_metrics_command (links SplatSPH::SplatFilters; needs SPLAT_WITH_VTK).
#include <iosfwd>
#include <stdexcept>
#include <string>

namespace splat {

/// Unreadable or non-conforming input (missing file, wrong extension, frame without a contract array).
class MetricsInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The CSV or JSON file could not be written.
class MetricsOutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads `input` (a .pvd series or a single .vtp frame), writes the metrics table to `csv` and
/// the summary to `json`. An empty `csv` means `metrics.csv` and an empty `json` means
/// `metrics_summary.json`, both next to `input`. Prints a short report to `log`. Returns 0;
/// throws MetricsInputError / MetricsOutputError with a message naming the file.
int runMetricsCommand(const std::string& input, const std::string& csv, const std::string& json,
                      std::ostream& log);

}  // namespace splat
