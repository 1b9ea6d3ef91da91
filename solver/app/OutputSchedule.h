#pragma once
// When frames are due: every `interval` of physical time from t = 0, and always at the end.
#include <cmath>

namespace splat {

class OutputSchedule {
 public:
  OutputSchedule(double interval, double end) : interval_(interval), end_(end) {}
  /// The physical time of output number k (k = 0 is the initial frame); the last one is `end`.
  double timeOf(long k) const { return std::fmin(static_cast<double>(k) * interval_, end_); }
  /// Number of outputs including t = 0 and t = end.
  long count() const {
    const long n = static_cast<long>(std::ceil(end_ / interval_ - 1e-9));
    return n + 1;
  }
  /// True when time t has reached output time tk (within round-off of the step clamp).
  static bool reached(double t, double tk) { return t >= tk * (1.0 - 1e-12) - 1e-300; }

 private:
  double interval_;
  double end_;
};

}  // namespace splat
