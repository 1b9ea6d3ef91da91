#pragma once
// What this process has used so far, from getrusage(2): CPU seconds and its peak resident memory.
#include <sys/resource.h>

namespace splat {

/// User + system CPU seconds of every thread of the process.
inline double processCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec + 1e-6 * u.ru_stime.tv_usec;
}

/// The largest resident set the process has had, in bytes (Linux reports ru_maxrss in kilobytes).
inline double processPeakRssBytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return 1024.0 * static_cast<double>(u.ru_maxrss);
}

}  // namespace splat
