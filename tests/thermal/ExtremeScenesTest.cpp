// The extreme-scene matrix (issue 14, item 10): the smoke case (cases/smoke-2d.toml: YSZ, heat, phase,
// the study's summation density at h = dx) pushed to the ends of what a user may ask for. Each scene
// either runs to its end -- no unstable stop (the stepper's guard and the frame check catch NaN, absurd
// speeds and particles through the substrate), the droplet's mass exact, the total energy (kinetic +
// internal + heat taken by the substrate) not created -- or is refused by the case checks with its reason.
// Coarse (12 spacings per diameter unless the scene is about resolution) and short (1.5 d/V of flow).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "RunLoop.h"
#include "case/CaseReader.h"
#include "common/Error.h"
#include "sim/Simulation.h"

namespace splat {
namespace {

struct Scene {
  const char* name;
  std::vector<std::string> sets;  ///< --set overrides on top of the smoke case
  double diameter = 30e-6;
  double speed = 80.0;
  double spacings_across = 12.0;
  const char* refused = nullptr;  ///< the words of the refusal, when the case checks must refuse it
};

struct Recorder : FrameSink {
  std::vector<Diagnostics> rows;
  void write(const Frame&, const Diagnostics& d) override { rows.push_back(d); }
};

std::string number(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

Case sceneCase(const Scene& s) {
  std::vector<KeyOverride> o;
  const double end = 1.5 * s.diameter / s.speed;
  for (const std::string& kv : {"droplet.diameter=" + number(s.diameter), "droplet.speed=" + number(s.speed),
                                "numerics.spacing=" + number(s.diameter / s.spacings_across),
                                "time.end=" + number(end), "time.output_interval=" + number(end / 4),
                                "substrate.length=" + number(std::max(150e-6, 5 * s.diameter))})
    o.push_back(parseOverride(kv));
  for (const auto& kv : s.sets) o.push_back(parseOverride(kv));
  return readCase(std::string(SPLAT_SOURCE_DIR) + "/cases/smoke-2d.toml", o);
}

class ExtremeScene : public ::testing::TestWithParam<Scene> {};

TEST_P(ExtremeScene, RunsToItsEndOrIsRefusedWithItsReason) {
  const Scene& s = GetParam();
  if (s.refused) {
    try {
      sceneCase(s);
      ADD_FAILURE() << s.name << " must be refused (" << s.refused << ")";
    } catch (const CaseError& e) {
      EXPECT_NE(std::string(e.what()).find(s.refused), std::string::npos) << e.what();
      std::printf("%-22s refused: %s\n", s.name, e.what());
    }
    return;
  }
  const Case c = sceneCase(s);
  auto sim = makeSimulation(c);
  Recorder rec;
  const RunResult r = runSimulation(*sim, c, rec, {});
  ASSERT_TRUE(r.end == RunEnd::Completed || r.end == RunEnd::Finished)
      << s.name << ": " << runEndName(r.end) << " " << r.message;
  ASSERT_GE(rec.rows.size(), 2u);
  const Diagnostics& a = rec.rows.front();
  const Diagnostics& b = rec.rows.back();
  const double energy_change = (b.total_energy - a.total_energy) / a.total_energy;
  std::printf(
      "%-22s %-9s t = %.3g us, %ld steps, %.1f s wall, %ld fluid particles; mass %+.1e, "
      "total energy %+.2e, KE %.3f of initial, max speed %.3g m/s, solid %.2f\n",
      s.name, runEndName(r.end), 1e6 * sim->time(), sim->stepCount(), r.wall_seconds,
      sim->estimate().fluid_particles, b.mass / a.mass - 1, energy_change,
      b.kinetic_energy / a.kinetic_energy, b.max_speed, b.solid_fraction);
  EXPECT_NEAR(b.mass / a.mass, 1.0, 1e-12) << s.name;
  // Viscosity and conduction move energy between its parts and into the substrate; none is made.
  EXPECT_LT(energy_change, 1e-3) << s.name;
  // No particle runs away: nothing faster than the impact, beyond what a splash jet reaches (a few V).
  EXPECT_LT(b.max_speed, 5.0 * s.speed + 1.0) << s.name;
}

const Scene kScenes[] = {
    {"normal_0deg", {"droplet.impact_angle=0"}},
    {"grazing_89deg", {"droplet.impact_angle=89"}},
    {"slow_1mps", {}, 30e-6, 1.0},
    {"fast_400mps", {}, 30e-6, 400.0},
    {"small_10um", {}, 10e-6},
    {"large_1mm", {}, 1e-3},
    {"substrate_at_Tm_minus_1", {"substrate.temperature=2949"}},
    {"inviscid", {"material.viscosity=0"}},
    {"sigma_100x_csf",
     {"material.surface_tension=45", "physics.surface_tension=csf", "numerics.density=continuity",
      "numerics.smoothing_ratio=1.5", "numerics.kernel=wendland_c2"}},
    {"under_200_particles", {}, 30e-6, 80.0, 6.0},  // 6 spacings across: 28 particles
    {"three_d", {"dimension=3"}, 30e-6, 80.0, 8.0},
    {"already_solid", {"droplet.temperature=2000"}, 30e-6, 80.0, 12.0, "below material.melting_temperature"},
    {"angle_90", {"droplet.impact_angle=90"}, 30e-6, 80.0, 12.0, "never touches"},
    {"four_particles_across", {}, 30e-6, 80.0, 3.0, "at least 4 particle spacings"},
};

INSTANTIATE_TEST_SUITE_P(Matrix, ExtremeScene, ::testing::ValuesIn(kScenes),
                         [](const ::testing::TestParamInfo<Scene>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
}  // namespace splat
