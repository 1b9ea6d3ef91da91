#pragma once
// One row of splat metrics (docs/metrics.md): the footprint, fragments and phase fractions of a
// frame, with the column names shared by the VTK table, the CSV and the summary.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "metrics/Footprint.h"
#include "metrics/FragmentAnalysis.h"
#include "metrics/FrameDroplets.h"
#include "metrics/FrontGeometry.h"
#include "metrics/PhaseFractions.h"

namespace splat::metrics {

struct MetricsOptions {
  FootprintOptions footprint;
  FragmentOptions fragments;
};

struct MetricsRow {
  double time = 0.0;
  long step = 0;
  Footprint footprint;
  double flatteningRatio = 0.0;                   ///< xi = D/d (Eq. 19)
  std::array<double, 3> centroid{0.0, 0.0, 0.0};  ///< mass centroid of the main splat
  PhaseFractions phases;
  HeightStats front;            ///< liquid-fraction 0.5 front height above the substrate
  double spreadingSpeed = 0.0;  ///< dD/dt from the previous row (NaN for the first)
  FragmentResult fragments;
  std::size_t deposit = 0;         ///< particles in clusters that touch the substrate (the deposit)
  std::size_t depositUnsolid = 0;  ///< ... of them mushy or liquid
  /// The deposit's particles in clusters that touch the substrate (drops over the substrate the solver has
  /// not marked Ejected, in flight or bouncing, are deposit but not splat), and those of them unsolid.
  std::size_t splat = 0;
  std::size_t splatUnsolid = 0;
};

/// The deposit, one flag per particle of `set`. With the solver's Ejected array: every droplet
/// particle it has not frozen as ejecta; without it: every cluster touching the substrate. The
/// solidification time, and the phase front, are the deposit's.
std::vector<char> depositMask(const FrameDroplets& set, const std::vector<int>& labels,
                              const FragmentResult& fragments);

/// Metrics of `set` given its cluster labels; `front` comes from the phase-front filter (computed on
/// the deposit: depositMask).
MetricsRow computeMetrics(const FrameDroplets& set, const std::vector<int>& labels, const HeightStats& front,
                          const MetricsOptions& options);

/// Fills spreadingSpeed of `row` from the previous row (backward difference).
void setSpreadingSpeed(MetricsRow& row, const MetricsRow* previous);
/// dD/dt between (tPrev, dPrev) and (t, d); NaN unless t > tPrev.
double spreadingSpeed(double t, double d, double tPrev, double dPrev);

/// Column names and values, in table order (NaN for undefined values).
std::vector<std::pair<std::string, double>> metricsColumns(const MetricsRow& row);
std::vector<std::string> metricsColumnNames();

}  // namespace splat::metrics
