#pragma once
// Adaptive time step: the minimum of the CFL, viscous, force and model (capillary, thermal) limits,
// or the fixed dt; records which limit governed and a log-spaced histogram of dt (run.json).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "case/Case.h"
#include "common/StateArchive.h"
#include "time/DtStatistics.h"

namespace splat {

/// The quantities the core's limits need.
struct DtInputs {
  double h = 0.0;
  double sound_speed = 0.0;
  double max_speed = 0.0;
  double max_acceleration = 0.0;
  double max_kinematic_viscosity = 0.0;  ///< 0 when viscosity is off
};

class TimeStepControl {
 public:
  explicit TimeStepControl(const TimeSpec& t) : spec_(t) {
    // 8 bins per decade from 1e-15 s to 1e3 s; the reported histogram trims empty ends.
    for (int k = 0; k <= 18 * 8; ++k) edges_.push_back(std::pow(10.0, -15.0 + k / 8.0));
    counts_.assign(edges_.size() - 1, 0);
  }

  /// The core limits (cfl, viscous, force) as name -> dt.
  std::vector<std::pair<std::string, double>> coreLimits(const DtInputs& in) const {
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<std::pair<std::string, double>> l;
    l.emplace_back("cfl", spec_.cfl * in.h / (in.sound_speed + in.max_speed));
    l.emplace_back("viscous", in.max_kinematic_viscosity > 0
                                  ? spec_.viscous_coefficient * in.h * in.h / in.max_kinematic_viscosity
                                  : inf);
    l.emplace_back("force", in.max_acceleration > 0
                                ? spec_.force_coefficient * std::sqrt(in.h / in.max_acceleration)
                                : inf);
    return l;
  }

  /// Picks dt from the limits (or the fixed dt), clamped by max_dt; returns it with its governing name.
  std::pair<double, std::string> choose(const std::vector<std::pair<std::string, double>>& limits) const {
    if (spec_.mode == TimeStepMode::Fixed) return {spec_.dt, "fixed"};
    return chooseAdaptive(limits);
  }
  /// The adaptive choice whatever the mode: the stable dt a fixed dt is compared with (check).
  std::pair<double, std::string> chooseAdaptive(
      const std::vector<std::pair<std::string, double>>& limits) const {
    std::pair<double, std::string> best{std::numeric_limits<double>::infinity(), "cfl"};
    for (const auto& [name, dt] : limits)
      if (dt < best.first) best = {dt, name};
    if (spec_.max_dt > 0 && spec_.max_dt < best.first) best = {spec_.max_dt, "max_dt"};
    return best;
  }

  void record(double dt, const std::string& governing) {
    ++steps_;
    sum_ += dt;
    min_ = std::min(min_, dt);
    max_ = std::max(max_, dt);
    ++governing_[governing];
    const auto it = std::upper_bound(edges_.begin(), edges_.end(), dt);
    long bin = static_cast<long>(it - edges_.begin()) - 1;
    bin = std::clamp(bin, 0L, static_cast<long>(counts_.size()) - 1);
    ++counts_[bin];
  }

  /// The record so far (checkpoints: a restarted run's run.json counts every step of the run).
  void saveState(StateArchive& a, const std::string& prefix) const {
    a.putInt(prefix + "steps", steps_);
    a.putDoubles(prefix + "sum_min_max", std::vector<double>{sum_, min_, max_});
    a.putInts(prefix + "counts", std::vector<std::int64_t>(counts_.begin(), counts_.end()));
    std::string names;
    std::vector<std::int64_t> n;
    for (const auto& [name, count] : governing_) names += name + "\n", n.push_back(count);
    a.putText(prefix + "governing", names);
    a.putInts(prefix + "governing_steps", n);
  }
  void loadState(const StateArchive& a, const std::string& prefix) {
    steps_ = a.getInt(prefix + "steps");
    double smm[3];
    a.doublesInto(prefix + "sum_min_max", smm, 3);
    sum_ = smm[0], min_ = smm[1], max_ = smm[2];
    const auto counts = a.ints(prefix + "counts");
    if (counts.size() != counts_.size())
      throw StateError("the saved dt histogram has another number of bins");
    counts_.assign(counts.begin(), counts.end());
    const std::string names = a.text(prefix + "governing");
    const auto n = a.ints(prefix + "governing_steps");
    governing_.clear();
    std::size_t start = 0, k = 0;
    for (std::size_t end; (end = names.find('\n', start)) != std::string::npos && k < n.size();
         start = end + 1)
      governing_[names.substr(start, end - start)] = n[k++];
  }

  DtStatistics statistics() const {
    DtStatistics s;
    s.steps = steps_;
    s.min = steps_ ? min_ : 0.0;
    s.max = steps_ ? max_ : 0.0;
    s.mean = steps_ ? sum_ / steps_ : 0.0;
    s.governing = governing_;
    std::size_t first = 0, last = counts_.size();
    while (first < last && counts_[first] == 0) ++first;
    while (last > first && counts_[last - 1] == 0) --last;
    if (first < last) {
      s.histogram_edges.assign(edges_.begin() + first, edges_.begin() + last + 1);
      s.histogram_counts.assign(counts_.begin() + first, counts_.begin() + last);
    }
    return s;
  }

 private:
  TimeSpec spec_;
  std::vector<double> edges_;
  std::vector<long> counts_;
  std::map<std::string, long> governing_;
  long steps_ = 0;
  double sum_ = 0.0, min_ = std::numeric_limits<double>::infinity(), max_ = 0.0;
};

}  // namespace splat
