#pragma once
// How splatsph's OpenMP threads wait at a barrier unless the user chose (OMP_WAIT_POLICY or
// GOMP_SPINCOUNT): passive, after a short spin. Measured on the 2D reference case at 2 threads: −22 %
// on an idle machine, +15 % when another process holds a core (docs/performance.md). Used by the
// command line (main.cpp) and the Slurm scripts of `splatsph sweep --slurm` (SweepPlan.cpp).
namespace splat {

inline constexpr const char* kDefaultWaitPolicy = "PASSIVE";
inline constexpr const char* kDefaultSpinCount = "300";  ///< GOMP_SPINCOUNT, spins before a thread sleeps

}  // namespace splat
