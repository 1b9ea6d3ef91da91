#pragma once
// Metrics against time as plain columns, the CSV form and the run summary (docs/metrics.md,
// "Over time" and "Summary"). VTK-free: `splatsph metrics` and the tests share it.
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace splat::metrics {

struct MetricsTable {
  std::vector<std::string> names;         ///< column names (metricsColumnNames() order)
  std::vector<std::vector<double>> rows;  ///< one row per frame, values in `names` order

  /// Index of a column; throws std::out_of_range naming the column.
  std::size_t column(const std::string& name) const;
  double at(std::size_t row, const std::string& name) const { return rows.at(row).at(column(name)); }
};

/// CSV with a header line; NaN is written as an empty field, numbers with 17 significant digits.
void writeCsv(const MetricsTable& table, std::ostream& out);

/// The summary: flattening_ratio_final/max, aspect_ratio_final, splashed, ejected_mass_fraction,
/// fragments, solidification_time, front_height_final and a few more (NaN becomes null), with
/// "basis" (what each value was computed on) and "null_reasons" (why each null value is null).
nlohmann::json summarize(const MetricsTable& table);

/// Key -> what the summary value is computed on (the particles, the frame, the rule).
nlohmann::json summaryBasis();

}  // namespace splat::metrics
