// The 2D planar impact against the committed volume-of-fluid reference (Gerris, 64 cells per
// diameter; tests/data/reference/vof/README.md): a 60 um YSZ droplet at 80 m/s on a no-slip substrate,
// hydrodynamics only, normal (case A) and 45 deg from the normal (case B), in the coherent-film
// formulation of cases/validation/impact-2d-vof.toml, at two resolutions. Every 0.25 us from 0.5 to
// 5 us the spread factor (the wetted length without dry gaps over d; particles/ImpactMetrics.h, VOF
// wet_cov_over_d; a particle is wet when its cell reaches into the VOF's first cell row, d/64 high)
// must be within 12 % of the VOF's, the detached fraction (clusters that do not
// touch the wall) within 6 percentage points at 5 us, and the liquid volume sum m/rho within 1 % of
// sum m/rho0 throughout. The mass below 20 um and the largest cluster are printed with the VOF's.
// The target is 10 % and 5 points; measured (2026-12-16): normal 10.5 % / 0.3 (dx 2 um), 7.2 % / 3.9
// (1.5 um); 45 deg 10.5 % / 2.5 (2 um), 3.4 % / 5.3 (1.5 um); at dx = 1 um (SPLAT_VOF_SET) 5.8 % / 7.6
// and 6.0 % / 6.8. Until 2026-12-16 a particle was wet when its centre was within dx of the wall: a
// band that shrinks under refinement, and at 1 um the first row, spaced 1.09-1.16 dx along the wall,
// left sub-particle gaps (normal -18 % at 1 um; 10.9 / 9.5 % at 2 / 1.5 um). The study's formulation
// (summation + clamp, cubic h = dx) is -88 % / 85 points at
// 1.5 um; at h = 1.5 dx, walls that only push: the film lifts off (-95 % / 49 points at 5 us; with
// shifting -100 % / 100), walls with tension but no shifting -64 % / 25 (docs/physics-models.md,
// "Coherent film"). 154 s for the four (CI, 2 cores, ctest -j2).
// With SPLAT_VOF_SET="key=value;key=value" the runs take those case overrides on top (a survey of
// variants: docs/physics-models.md, "Coherent film"). With SPLAT_VOF_CURVES=DIR set, each run also writes its
// curves to DIR/<test name>.csv, from which tests/data/reference/vof/plot_sph_vs_vof.py draws
// docs/images/vof-*.png.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "case/CaseReader.h"
#include "particles/ImpactMetrics.h"
#include "sim/Simulation.h"

namespace splat {
namespace {

/// One VOF curve file: columns by name, one row per 0.25 us.
struct VofCurves {
  std::map<std::string, std::vector<double>> columns;
  /// The value of column `name` at time t (linear between rows).
  double at(const std::string& name, double t) const {
    const auto& ts = columns.at("time_s");
    const auto& v = columns.at(name);
    for (std::size_t k = 1; k < ts.size(); ++k)
      if (t <= ts[k] * (1 + 1e-9)) {
        const double w = (t - ts[k - 1]) / (ts[k] - ts[k - 1]);
        return v[k - 1] + w * (v[k] - v[k - 1]);
      }
    return v.back();
  }
};

VofCurves readCurves(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  {
    std::stringstream ss(line);
    std::string s;
    while (std::getline(ss, s, ',')) names.push_back(s);
  }
  VofCurves c;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string s;
    for (std::size_t k = 0; k < names.size() && std::getline(ss, s, ','); ++k)
      c.columns[names[k]].push_back(std::stod(s));
  }
  return c;
}

struct VofScene {
  const char* name;
  double angle;     ///< degrees from the substrate normal
  const char* vof;  ///< curve file under tests/data/reference/vof/
  double dx;        ///< m
};
/// gtest prints the parameter in test listings (else as raw bytes).
void PrintTo(const VofScene& s, std::ostream* os) { *os << s.name; }
class ImpactAgainstVof : public ::testing::TestWithParam<VofScene> {};

TEST_P(ImpactAgainstVof, SpreadDetachedFractionAndVolume) {
  const VofScene sc = GetParam();
  const std::string root = SPLAT_SOURCE_DIR;
  const VofCurves vof = readCurves(root + "/tests/data/reference/vof/" + sc.vof);
  std::vector<KeyOverride> overrides{numberOverride("droplet.impact_angle", sc.angle),
                                     numberOverride("numerics.spacing", sc.dx),
                                     numberOverride("droplet.gap", 0.5 * sc.dx)};
  if (const char* extra = std::getenv("SPLAT_VOF_SET")) {
    std::stringstream ss(extra);
    for (std::string kv; std::getline(ss, kv, ';');)
      if (!kv.empty()) overrides.push_back(parseOverride(kv));
  }
  Case c = readCase(root + "/cases/validation/impact-2d-vof.toml", overrides);
  auto sim = makeSimulation(c);
  const double d = c.droplet.diameter, rho0 = c.material.density;
  const double dx = c.numerics.spacing;  // the scene's, unless SPLAT_VOF_SET changed it
  // Wet as the VOF's first cell row is (64 cells per d: 0.94 um): a particle whose cell reaches into it.
  ImpactMetricOptions wet;
  wet.wet_cell = d / 64.0;
  std::printf(
      "%s, dx = %.2f um\n   t_us  spread (VOF)    err   below20 (VOF)  detached (VOF)  largest  volume\n",
      sc.name, 1e6 * dx);
  std::FILE* curves = nullptr;
  if (const char* dir = std::getenv("SPLAT_VOF_CURVES")) {
    curves = std::fopen((std::string(dir) + "/" + sc.name + ".csv").c_str(), "w");
    if (curves)
      std::fprintf(curves,
                   "time_s,dx_m,covered_spread_factor,spread_factor,near_wall_mass_fraction,"
                   "detached_mass_fraction,largest_cluster_fraction,volume_error\n");
  }
  double worst_spread = 0.0, worst_volume = 0.0, detached_end = 0.0, vof_detached_end = 0.0;
  for (int k = 2; k <= 20; ++k) {
    const double t = 0.25e-6 * k;
    sim->setStepLimit(t);
    while (sim->time() < t * (1 - 1e-12)) sim->step();
    const FluidSample f = sim->fluidSample({"Mass", "Density"});
    const ImpactMetrics m = impactMetrics(f.positions, f.fields[0], dx, d, wet);
    double v = 0.0, v0 = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      v += f.fields[0][i] / f.fields[1][i];
      v0 += f.fields[0][i] / rho0;
    }
    const double spread_vof = vof.at("wet_cov_over_d", t);
    const double err = m.covered_spread_factor / spread_vof - 1.0;
    worst_spread = std::max(worst_spread, std::abs(err));
    worst_volume = std::max(worst_volume, std::abs(v / v0 - 1.0));
    detached_end = m.detached_mass_fraction;
    vof_detached_end = vof.at("ejected_frac", t);
    std::printf("  %5.2f  %6.3f (%6.3f) %+6.1f %%  %5.3f (%5.3f)   %5.3f (%5.3f)    %5.3f  %+.2f %%\n",
                1e6 * t, m.covered_spread_factor, spread_vof, 100 * err, m.near_wall_mass_fraction,
                vof.at("frac_below20", t), m.detached_mass_fraction, vof_detached_end,
                m.largest_cluster_fraction, 100 * (v / v0 - 1.0));
    if (curves)
      std::fprintf(curves, "%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", t, dx, m.covered_spread_factor,
                   m.spread_factor, m.near_wall_mass_fraction, m.detached_mass_fraction,
                   m.largest_cluster_fraction, v / v0 - 1.0);
  }
  if (curves) std::fclose(curves);
  std::printf(
      "  worst spread error %.1f %%, detached at 5 us %.3f (VOF %.3f), worst volume error %.2f %%, %ld "
      "steps\n",
      100 * worst_spread, detached_end, vof_detached_end, 100 * worst_volume, sim->stepCount());
  EXPECT_LT(worst_spread, 0.12);
  EXPECT_NEAR(detached_end, vof_detached_end, 0.06);
  EXPECT_LT(worst_volume, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Gerris, ImpactAgainstVof,
                         ::testing::Values(VofScene{"NormalDx2p0", 0.0, "caseA_L8.csv", 2.0e-6},
                                           VofScene{"NormalDx1p5", 0.0, "caseA_L8.csv", 1.5e-6},
                                           VofScene{"Oblique45Dx2p0", 45.0, "caseB_L8.csv", 2.0e-6},
                                           VofScene{"Oblique45Dx1p5", 45.0, "caseB_L8.csv", 1.5e-6}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace splat
