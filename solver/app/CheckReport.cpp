#include "CheckReport.h"

#include <cmath>
#include <cstdio>

#include "case/CaseReader.h"
#include "case/ImpactNumbers.h"
#include "kernel/KernelConstants.h"

namespace splat {

void printCheckReport(std::ostream& os, const Case& c, const RunEstimate& e, bool with_resolved_case) {
  if (with_resolved_case) os << resolvedCaseToml(c) << "\n";
  const ImpactNumbers n = impactNumbers(c);
  const double deg = 180.0 / kPi;
  char b[256];
  auto line = [&](const char* fmt, auto... args) {
    std::snprintf(b, sizeof b, fmt, args...);
    os << b << "\n";
  };
  os << "# Summary of " << (c.source_file.empty() ? c.name : c.source_file) << "\n";
  line("dimension             %d", c.dimension);
  line("droplet               d = %.4g m, V = %.4g m/s, theta = %.4g deg from the normal, T = %.5g K",
       c.droplet.diameter, c.droplet.speed, c.droplet.impact_angle * deg, c.droplet.temperature);
  line("material              %s (rho = %.5g kg/m^3, mu = %.4g Pa s, sigma = %.4g N/m)",
       c.material.name.c_str(), c.material.density, c.material.viscosity, c.material.surface_tension);
  os << "## Dimensionless groups (normal velocity V cos theta)\n";
  line("Re  (Eq. 16)          %.1f", n.reynolds);
  line("We  (Eq. 15)          %.1f", n.weber);
  line("Oh                    %.4f", n.ohnesorge);
  line("K = We^1/2 Re^1/4     %.1f  (Eq. 14; splash predicted for K > 58: %s)", n.sommerfeld,
       n.splash_predicted ? "yes" : "no");
  if (n.critical_angle <= 0)
    line("critical angle (Eq.18) none: K < 58 even at normal impact, no angle splashes");
  else
    line("critical angle (Eq.18) %.2f deg (splash below it) from this case's sigma = %.4g N/m",
         n.critical_angle * deg, c.material.surface_tension);
  line("Stefan number         %.3f  (c_s (T_m - T_sub) / L)", n.stefan);
  line("Prandtl number        %.3f", n.prandtl);
  line("xi = 1.2941 Re^0.125  %.3f  (Eq. 20; 3D disk splat correlation, not for 2D)",
       n.madejski_jones_flattening);
  os << "## Cost estimate\n";
  line("particles             %ld fluid + %ld wall = %ld", e.fluid_particles, e.wall_particles,
       e.fluid_particles + e.wall_particles);
  line("spacing, h            %.4g m, %.4g m", c.numerics.spacing, c.smoothingLength());
  line("sound speed c0        %.4g m/s", e.sound_speed);
  line("dt (initial)          %.4g s, governed by the %s limit", e.dt, e.governing_limit.c_str());
  line("steps to t = %.4g s  %ld (estimate at the initial dt)", c.time.end, e.steps);
  line("frames                %ld (every %.4g s)",
       static_cast<long>(std::ceil(c.time.end / c.time.output_interval - 1e-9)) + 1, c.time.output_interval);
  line("memory                %.1f MiB", e.memory_bytes / (1024.0 * 1024.0));
  line("output folder         %s", c.output.directory.c_str());
}

}  // namespace splat
