#include "Benchmark.h"

#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "case/CaseReader.h"
#include "case/Schema.h"
#include "common/ProcessUsage.h"
#include "sim/Simulation.h"

#ifndef SPLAT_SOURCE_DIR
#define SPLAT_SOURCE_DIR "."
#endif

namespace splat {

namespace {
BenchResult runOne(const Case& c, const std::string& scene, int threads, long steps, long warmup) {
  omp_set_num_threads(threads);
  const double rss0 = processPeakRssBytes();
  auto sim = makeSimulation(c);
  const RunEstimate est = sim->estimate();
  for (long s = 0; s < warmup; ++s) sim->step();
  const double pairs0 = sim->pairEvaluations();
  const double cpu0 = processCpuSeconds();
  const auto t0 = std::chrono::steady_clock::now();
  for (long s = 0; s < steps; ++s) sim->step();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = processCpuSeconds() - cpu0;
  BenchResult r;
  r.scene = scene;
  r.kernel = kernelName(c.numerics.kernel);
  r.threads = threads;
  r.fluid = est.fluid_particles;
  r.particles = est.fluid_particles + est.wall_particles;
  r.steps = steps;
  r.wall_s = wall;
  r.cpu_s = cpu;
  double load[1] = {0.0};
  if (getloadavg(load, 1) == 1) r.load_average = load[0];
  const double pairs = sim->pairEvaluations() - pairs0;
  r.particle_steps_per_s = static_cast<double>(r.particles) * steps / wall;
  r.fluid_particle_steps_per_s = static_cast<double>(r.fluid) * steps / wall;
  r.particle_steps_per_cpu_s = static_cast<double>(r.particles) * steps / cpu;
  r.pairs_per_s = pairs / wall;
  r.mean_neighbours = pairs / (static_cast<double>(r.fluid) * steps);
  r.peak_rss_bytes = processPeakRssBytes();
  r.rss_growth_per_particle = (r.peak_rss_bytes - rss0) / r.particles;
  r.model_bytes_per_particle = est.memory_bytes / r.particles;
  return r;
}
}  // namespace

std::string benchCasePath(const BenchOptions& o, const std::string& scene) {
  if (scene != "2d" && scene != "3d")
    throw std::invalid_argument("bench scene must be 2d or 3d, got " + scene);
  const std::string dir =
      o.case_dir.empty() ? std::string(SPLAT_SOURCE_DIR) + "/cases/validation" : o.case_dir;
  return dir + "/dambreak-" + scene + ".toml";
}

std::vector<BenchResult> runBenchmark(const BenchOptions& o, std::ostream& log) {
  std::vector<BenchResult> out;
  for (const auto& scene : o.scenes) {
    const Case c = readCase(benchCasePath(o, scene));
    const long steps = o.steps > 0 ? o.steps : (scene == "2d" ? 1000 : 100);
    for (int t : o.threads) {
      if (t < 1) throw std::invalid_argument("thread counts must be >= 1");
      out.push_back(runOne(c, scene, t, steps, o.warmup_steps));
      const auto& r = out.back();
      log << "bench " << scene << ": " << r.particles << " particles, " << t << " thread(s), " << steps
          << " steps in " << std::fixed << std::setprecision(2) << r.wall_s << " s: " << std::setprecision(3)
          << r.fluid_particle_steps_per_s / 1e6 << " M fluid particle-steps/s ("
          << r.particle_steps_per_s / 1e6 << " M with the walls)\n"
          << std::defaultfloat;
    }
  }
  return out;
}

void printBenchTable(std::ostream& out, const std::vector<BenchResult>& r) {
  char line[256];
  std::snprintf(line, sizeof line, "%-5s %-12s %7s %9s %9s %7s %8s %8s %11s %11s %11s %9s %6s %9s %10s %5s\n",
                "scene", "kernel", "threads", "fluid", "particles", "steps", "wall[s]", "cpu[s]",
                "Mfluid-st/s", "Mpart-st/s", "Mp-st/cpu-s", "Mpairs/s", "nbrs", "rss[B/p]", "model[B/p]",
                "load");
  out << line;
  for (const auto& x : r) {
    std::snprintf(
        line, sizeof line,
        "%-5s %-12s %7d %9ld %9ld %7ld %8.2f %8.2f %11.3f %11.3f %11.3f %9.2f %6.1f %9.0f %10.0f %5.1f\n",
        x.scene.c_str(), x.kernel.c_str(), x.threads, x.fluid, x.particles, x.steps, x.wall_s, x.cpu_s,
        x.fluid_particle_steps_per_s / 1e6, x.particle_steps_per_s / 1e6, x.particle_steps_per_cpu_s / 1e6,
        x.pairs_per_s / 1e6, x.mean_neighbours, x.rss_growth_per_particle, x.model_bytes_per_particle,
        x.load_average);
    out << line;
  }
}

std::string benchJson(const std::vector<BenchResult>& r) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& x : r)
    a.push_back({{"scene", x.scene},
                 {"kernel", x.kernel},
                 {"threads", x.threads},
                 {"particles", x.particles},
                 {"fluid_particles", x.fluid},
                 {"steps", x.steps},
                 {"wall_seconds", x.wall_s},
                 {"cpu_seconds", x.cpu_s},
                 {"load_average", x.load_average},
                 {"particle_steps_per_cpu_second", x.particle_steps_per_cpu_s},
                 {"particle_steps_per_second", x.particle_steps_per_s},
                 {"fluid_particle_steps_per_second", x.fluid_particle_steps_per_s},
                 {"pair_evaluations_per_second", x.pairs_per_s},
                 {"mean_neighbours", x.mean_neighbours},
                 {"peak_rss_bytes", x.peak_rss_bytes},
                 {"rss_growth_bytes_per_particle", x.rss_growth_per_particle},
                 {"model_bytes_per_particle", x.model_bytes_per_particle}});
  return a.dump(2) + "\n";
}

}  // namespace splat
