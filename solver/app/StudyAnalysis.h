#pragma once
// What `splatsph study` reports: each run's cost (wall time, peak memory, disk, steps) and metrics, each
// metric's error against the finest rung of the resolution ladder, the observed order of convergence
// from the three finest rungs and, where that order is clean, the Richardson extrapolation and each
// run's error against it (Celik et al. 2008, "Procedure for estimation and reporting of uncertainty due
// to discretization in CFD applications", J. Fluids Eng. 130, 078001). VTK-free: it reads the run
// folders' run.json, metrics_summary.json and metrics.csv.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "StudyPlan.h"

namespace splat {

/// A metric of the study: read from a run's metrics.
struct StudyMetric {
  std::string key;    ///< column of study.csv
  std::string label;  ///< for the report
  bool boolean = false;
};
const std::vector<StudyMetric>& studyMetrics();

/// One run's metrics, by StudyMetric::key (nullopt: not defined for the run, e.g. never solidified).
/// `layer_time`: when the frozen-layer thickness is read from metrics.csv.
std::vector<std::optional<double>> readStudyMetrics(const std::string& run_dir, double layer_time);

/// The observed order from three solutions f on spacings h (any order of the three; finest first after
/// sorting). Monotone convergence with 0.5 <= p <= 6 is "clean"; only then is `extrapolated` set.
struct ObservedOrder {
  bool defined = false;  ///< three distinct finite solutions with distinct spacings
  double order = 0.0;
  bool monotone = false;
  bool clean = false;
  std::optional<double> extrapolated;
  std::string note;  ///< why not clean, for the report
};
ObservedOrder observedOrder(std::vector<double> h, std::vector<double> f);

/// (value - reference) / |reference|; the plain difference where the reference is 0. A boolean metric's
/// error is 0 when it agrees, 1 when not.
double relativeError(double value, double reference, bool boolean);

struct StudyInput {
  std::string dir;                     ///< the study folder (the runs' folders are under it)
  std::vector<StudyRun> runs;          ///< as planned, merged (StudyPlan.h)
  std::vector<double> ladder_spacing;  ///< per run: its dx when it is on the ladder, else 0
  double layer_time = 1e-5;
};

/// study.json: the plan, each run's cost, metrics and errors, and the ladder's convergence per metric;
/// with noise runs (axis "noise"), each metric's noise floor (the largest |change| from the baseline of a
/// noise run, in the metric's units), whether each run's change exceeds it, and no clean order where a
/// rung difference is within it.
nlohmann::json analyseStudy(const StudyInput& in);

/// study.csv: one row per run with its cost, every metric and every metric's error against the finest rung.
std::string studyCsv(const nlohmann::json& study);

/// The table `splatsph study` prints.
std::string studyTable(const nlohmann::json& study);

}  // namespace splat
