// An 80 m/s drop fired normally onto the substrate never crosses it: every fluid particle over the
// substrate stays at z > 0 after every step (Adami wall pressure; docs/architecture.md, "No wall
// crossing"), in 2D with the study's cubic spline (h/dx = 1) and with Wendland C2, and in 3D.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "case/CaseReader.h"
#include "sim/Simulation.h"

namespace splat {
namespace {

constexpr double kLength = 160e-6;  // substrate side, m: the 300 m/s jets stay on it for ~0.25 us

struct ImpactCase {
  const char* name;
  int dimension;
  const char* kernel;
  double smoothing_ratio;
  double spacing;
};
class NormalImpact : public ::testing::TestWithParam<ImpactCase> {};

TEST_P(NormalImpact, DropAt80MetresPerSecondNeverCrossesTheSubstrate) {
  const ImpactCase ic = GetParam();
  const double t_end = 0.5e-6;  // the 30 um drop at 80 m/s flattens in d/V = 0.375 us
  Case c = readCase(
      std::string(SPLAT_SOURCE_DIR) + "/cases/smoke-2d.toml",
      {parseOverride("dimension=" + std::to_string(ic.dimension)), parseOverride("physics.heat=none"),
       parseOverride("physics.phase=none"), parseOverride("droplet.impact_angle=0"),
       parseOverride("droplet.speed=80"), parseOverride(std::string("numerics.kernel=") + ic.kernel),
       parseOverride("numerics.smoothing_ratio=" + std::to_string(ic.smoothing_ratio)),
       numberOverride("numerics.spacing", ic.spacing),
       parseOverride("substrate.length=" + std::to_string(kLength)),
       parseOverride("substrate.width=" + std::to_string(kLength))});
  auto sim = makeSimulation(c);
  sim->setStepLimit(t_end);
  double zmin = 1e9, zmin_first = 0.0;
  long crossings = 0;
  while (sim->time() < t_end * (1 - 1e-12)) {
    sim->step();
    const Frame f = sim->frame();
    const auto* kind = f.pointArray("Kind");
    for (std::size_t i = 0; i < kind->values.size(); ++i) {
      if (kind->values[i] != 0.0) continue;
      // Over the substrate only: a jet that left its edge may fall below z = 0 without crossing it.
      if (std::abs(f.points[3 * i]) > 0.5 * kLength || std::abs(f.points[3 * i + 1]) > 0.5 * kLength)
        continue;
      const double z = f.points[3 * i + 2];
      zmin = std::min(zmin, z);
      if (z <= 0.0) ++crossings;
    }
    if (sim->stepCount() == 1) zmin_first = zmin;
  }
  const Diagnostics d = sim->diagnostics();
  std::printf(
      "%s: %ld steps, lowest fluid z = %.3f dx (started at %.2f dx), %ld particle-steps at z <= 0, "
      "max speed at the end %.1f m/s\n",
      ic.name, sim->stepCount(), zmin / ic.spacing, zmin_first / ic.spacing, crossings, d.max_speed);
  EXPECT_EQ(crossings, 0);
  EXPECT_GT(zmin, 0.0);
  EXPECT_LT(zmin, 1.0 * ic.spacing);  // it did reach the wall
}

INSTANTIATE_TEST_SUITE_P(Kernels, NormalImpact,
                         ::testing::Values(ImpactCase{"Cubic2D_h1", 2, "cubic_spline", 1.0, 1.5e-6},
                                           ImpactCase{"WendlandC2_2D", 2, "wendland_c2", 1.3, 1.5e-6},
                                           ImpactCase{"WendlandC2_3D", 3, "wendland_c2", 1.3, 3e-6}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace splat
