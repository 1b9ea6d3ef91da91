#include "CheckReport.h"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <string>
#include <vector>

#include "CaseWarnings.h"
#include "case/CaseReader.h"
#include "case/ImpactNumbers.h"
#include "case/QualityPreset.h"
#include "kernel/KernelConstants.h"

namespace splat {

namespace {

/// One printf-formatted line of the report.
template <class... Args>
void line(std::ostream& os, const char* fmt, Args... args) {
  char b[256];
  std::snprintf(b, sizeof b, fmt, args...);
  os << b << "\n";
}

/// "42 s", "3.2 min", "5 h", "2.3 days".
std::string durationText(double s) {
  const auto [v, unit] = s < 120      ? std::pair<double, const char*>{s, "s"}
                         : s < 7200   ? std::pair<double, const char*>{s / 60, "min"}
                         : s < 172800 ? std::pair<double, const char*>{s / 3600, "h"}
                                      : std::pair<double, const char*>{s / 86400, "days"};
  char b[32];
  std::snprintf(b, sizeof b, v < 10 ? "%.1f %s" : "%.0f %s", v, unit);
  return b;
}

void printImpactGroups(std::ostream& os, const Case& c) {
  const ImpactNumbers n = impactNumbers(c);
  const double deg = 180.0 / kPi;
  os << "## Dimensionless groups (normal velocity V cos theta)\n";
  line(os, "Re  (Eq. 16)          %.1f", n.reynolds);
  line(os, "We  (Eq. 15)          %.1f", n.weber);
  line(os, "Oh                    %.4f", n.ohnesorge);
  line(os, "K = We^1/2 Re^1/4     %.1f  (Eq. 14; splash predicted for K > 58: %s)", n.sommerfeld,
       n.splash_predicted ? "yes" : "no");
  if (n.critical_angle <= 0)
    os << "critical angle (Eq.18) none: K < 58 even at normal impact, no angle splashes\n";
  else
    line(os, "critical angle (Eq.18) %.2f deg (splash below it) from this case's sigma = %.4g N/m",
         n.critical_angle * deg, c.material.surface_tension);
  line(os, "Stefan number         %.3f  (c_s (T_m - T_sub) / L)", n.stefan);
  line(os, "Prandtl number        %.3f", n.prandtl);
  line(os, "xi = 1.2941 Re^0.125  %.3f  (Eq. 20; 3D disk splat correlation, not for 2D)",
       n.madejski_jones_flattening);
}

}  // namespace

void timeSteps(Simulation& sim, RunEstimate& e, double max_seconds, int max_steps) {
  using clock = std::chrono::steady_clock;
  sim.step();  // untimed: first touches of memory, list growth
  const auto start = clock::now();
  int n = 0;
  double wall = 0.0;
  while (n < max_steps && wall < max_seconds && !sim.finished()) {
    sim.step();
    ++n;
    wall = std::chrono::duration<double>(clock::now() - start).count();
  }
  e.timed_steps = n;
  e.seconds_per_step = n > 0 ? wall / n : 0.0;
  e.threads = omp_get_max_threads();
}

namespace {

/// The quality preset and what it was measured to cost and miss on the reference case.
void printQuality(std::ostream& os, const Case& c) {
  const std::string name = qualityPresetNames().at(static_cast<std::size_t>(c.quality));
  const double dx = qualityPresetSpacing(name, c.dimension);
  if (std::abs(c.numerics.spacing - dx) > 1e-9 * dx) {
    line(os, "quality               \"%s\" (dx = %.3g um) is not used: the case sets numerics.spacing",
         name.c_str(), dx * 1e6);
    return;
  }
  const QualityMeasurement* m = qualityMeasurement(name, c.dimension);
  if (!m) {
    line(os, "quality               \"%s\": dx = %.3g um (error and cost not measured)", name.c_str(),
         dx * 1e6);
    return;
  }
  line(os,
       "quality               \"%s\": dx = %.3g um; on the %dD reference case (45 deg, to 10 us) "
       "%.0f CPU s on one thread, %.0f MiB peak, %.0f MiB on disk (docs/accuracy-speed.md)",
       name.c_str(), dx * 1e6, c.dimension, m->cpu_seconds, m->peak_memory_bytes / 1048576.0,
       m->disk_bytes / 1048576.0);
  if (m->reference()) {
    line(os, "                      the study's finest run: its own error is not measured");
    return;
  }
  // "name +e % (n %)" for each measured metric, two to a line.
  std::vector<std::string> parts;
  for (std::size_t k = 0; k < std::size(kQualityMetricLabels); ++k) {
    if (!std::isfinite(m->error[k])) continue;
    char b[96];
    std::snprintf(b, sizeof b, "%s %+.0f %% (%.1f %%)", kQualityMetricLabels[k], 100 * m->error[k],
                  100 * m->noise[k]);
    parts.emplace_back(b);
  }
  line(os, "                      measured error against dx = %.3g um (one run's noise):",
       m->reference_spacing * 1e6);
  for (std::size_t k = 0; k < parts.size(); k += 2) {
    const std::string pair = parts[k] + (k + 1 < parts.size() ? ", " + parts[k + 1] : "");
    line(os, "                        %s%s", pair.c_str(), k + 2 < parts.size() ? "," : "");
  }
}

}  // namespace

void printCheckReport(std::ostream& os, const Case& c, const RunEstimate& e, bool with_resolved_case) {
  if (with_resolved_case) os << resolvedCaseToml(c) << "\n";
  const double deg = 180.0 / kPi;
  os << "# Summary of " << (c.source_file.empty() ? c.name : c.source_file) << "\n";
  line(os, "dimension             %d", c.dimension);
  if (c.droplet.enabled)
    line(os, "droplet               d = %.4g m, V = %.4g m/s, theta = %.4g deg from the normal, T = %.5g K",
         c.droplet.diameter, c.droplet.speed, c.droplet.impact_angle * deg, c.droplet.temperature);
  else
    os << "droplet               none (droplet.enabled = false)\n";
  line(os, "material              %s (rho = %.5g kg/m^3, mu = %.4g Pa s, sigma = %.4g N/m)",
       c.material.name.c_str(), c.material.density, c.material.viscosity, c.material.surface_tension);
  if (!c.droplet.enabled) {
    os << "## Dimensionless groups: none (they are the droplet's; this case has no droplet)\n";
  } else {
    printImpactGroups(os, c);
  }
  os << "## Cost estimate\n";
  line(os, "particles             %ld fluid + %ld wall = %ld", e.fluid_particles, e.wall_particles,
       e.fluid_particles + e.wall_particles);
  line(os, "spacing, h            %.4g m, %.4g m", c.numerics.spacing, c.smoothingLength());
  if (c.quality != CaseQuality::Custom) printQuality(os, c);
  line(os, "sound speed c0        %.4g m/s", e.sound_speed);
  line(os, "dt (initial)          %.4g s, governed by the %s limit", e.dt, e.governing_limit.c_str());
  line(os, "steps to t = %.4g s  %ld (estimate at the initial dt)", c.time.end, e.steps);
  const long frames = static_cast<long>(std::ceil(c.time.end / c.time.output_interval - 1e-9)) + 1;
  line(os,
       "frames                %ld (every %.4g s), at most %.4g MiB on disk (%.4g MiB a frame before "
       "compression)",
       frames, c.time.output_interval, frames * e.frame_bytes / (1024.0 * 1024.0),
       e.frame_bytes / (1024.0 * 1024.0));
  if (c.output.checkpoint_every > 0)
    line(os, "checkpoint            checkpoint.bin, %.3g MiB, rewritten after every %ld frame(s) (--restart)",
         e.state_bytes / (1024.0 * 1024.0), c.output.checkpoint_every);
  else
    line(os, "checkpoint            none (output.checkpoint_every = 0: the run cannot be restarted)");
  if (e.seconds_per_step > 0) {
    const double wall = e.seconds_per_step * static_cast<double>(e.steps);
    line(os,
         "wall time (estimate)  %s at the initial dt: %ld steps x %.3g ms a step (timed over %d steps, %d "
         "threads)",
         durationText(wall).c_str(), e.steps, 1e3 * e.seconds_per_step, e.timed_steps, e.threads);
    if (c.physics.stop_when_solid || c.physics.freeze_quiescent)
      os << "                      (a run that ends at solidification or freezes when quiescent takes fewer "
            "steps)\n";
  }
  line(os, "memory                %.1f MiB", e.memory_bytes / (1024.0 * 1024.0));
  line(os, "output folder         %s", c.output.directory.c_str());
  auto warnings = caseWarnings(c, e);
  if (!e.timing_failure.empty())
    warnings.push_back(
        {"time", "the first steps, timed for the estimate, went unstable: " + e.timing_failure});
  os << "## Warnings: " << (warnings.empty() ? "none" : std::to_string(warnings.size())) << "\n";
  for (const auto& w : warnings) os << "warning: " << w.key << ": " << w.text << "\n";
}

}  // namespace splat
