#pragma once
// `splatsph bench`: times the SPH core on the validation dam breaks (2D ~3,600 and 3D ~38,000
// particles, cases/validation/dambreak-{2d,3d}.toml) at given OpenMP thread counts. VTK-free.
#include <ostream>
#include <string>
#include <vector>

namespace splat {

struct BenchOptions {
  std::vector<std::string> scenes{"2d", "3d"};  ///< "2d", "3d"
  long steps = 0;                               ///< timed steps per run (0: 1000 in 2D, 100 in 3D)
  long warmup_steps = 20;                       ///< untimed steps first (lists, caches, stride)
  std::vector<int> threads{1, 2};
  std::string case_dir;  ///< where dambreak-*.toml are (default: the source tree's)
};

struct BenchResult {
  std::string scene;  ///< "2d" / "3d"
  std::string kernel;
  int threads = 1;
  long particles = 0;  ///< fluid + wall (as DualSPHysics counts)
  long fluid = 0;
  long steps = 0;
  double wall_s = 0.0;
  double cpu_s = 0.0;                       ///< process user + system CPU time of the timed steps
  double load_average = 0.0;                ///< 1-minute load average of the machine when the run ended
  double particle_steps_per_s = 0.0;        ///< per wall second, fluid + wall particles
  double fluid_particle_steps_per_s = 0.0;  ///< per wall second, fluid particles only (the comparable figure)
  double particle_steps_per_cpu_s = 0.0;    ///< per CPU second (robust on a loaded machine at 1 thread)
  double pairs_per_s = 0.0;                 ///< ordered neighbour pairs of fluid particles per second
  double mean_neighbours = 0.0;
  double peak_rss_bytes = 0.0;            ///< getrusage maxrss of the process after the run
  double rss_growth_per_particle = 0.0;   ///< (maxrss after - maxrss before building the scene) / particles
  double model_bytes_per_particle = 0.0;  ///< the solver's own accounting (fields + neighbour lists)
};

/// The case file of a benchmark scene ("2d" / "3d").
std::string benchCasePath(const BenchOptions& o, const std::string& scene);

/// Runs every scene at every thread count; one progress line per run on `log`.
std::vector<BenchResult> runBenchmark(const BenchOptions& o, std::ostream& log);

/// A fixed-width table of the results.
void printBenchTable(std::ostream& out, const std::vector<BenchResult>& r);

/// The results as JSON text (an array of objects with the BenchResult fields).
std::string benchJson(const std::vector<BenchResult>& r);

}  // namespace splat
