// The neighbour search is an implementation detail: with the lists in canonical order and the
// re-sort on a fixed grid, the search's cell size changes no bit of a run (impact scenes in 2D and
// 3D, summation and continuity density, heat, phase and surface tension, re-sorts included).
#include <gtest/gtest.h>

#include <string>

#include "case/CaseReader.h"
#include "sim/Simulation.h"

namespace splat {
namespace {

Case smokeCase(const std::vector<std::string>& overrides) {
  std::vector<KeyOverride> all = {parseOverride("numerics.reorder_interval=20")};
  for (const auto& o : overrides) all.push_back(parseOverride(o));
  return readCase(std::string(SPLAT_SOURCE_DIR) + "/cases/smoke-2d.toml", all);
}

/// Steps a case with 1 and with `k` search cells per support and compares every frame array bitwise.
void expectSameRun(Case c, int k, int steps) {
  c.numerics.cells_per_support = 1;
  auto a = makeSimulation(c);
  c.numerics.cells_per_support = k;
  auto b = makeSimulation(c);
  for (int s = 0; s < steps; ++s) {
    a->step();
    b->step();
  }
  ASSERT_EQ(a->time(), b->time());
  const Frame fa = a->frame(), fb = b->frame();
  ASSERT_EQ(fa.point_data.size(), fb.point_data.size());
  for (std::size_t q = 0; q < fa.point_data.size(); ++q) {
    ASSERT_EQ(fa.point_data[q].name, fb.point_data[q].name);
    ASSERT_EQ(fa.point_data[q].values, fb.point_data[q].values)
        << fa.point_data[q].name << " differs after " << steps << " steps";
  }
  ASSERT_EQ(fa.points, fb.points);
}

TEST(CanonicalOrder, SearchCellSizeChangesNothing2D) { expectSameRun(smokeCase({}), 2, 120); }

TEST(CanonicalOrder, SearchCellSizeChangesNothingContinuityCsf2D) {
  expectSameRun(smokeCase({"numerics.density=continuity", "numerics.density_diffusion=0.1",
                           "numerics.smoothing_ratio=1.5", "physics.surface_tension=csf",
                           "numerics.viscosity=morris", "numerics.artificial_viscosity_alpha=0.02"}),
                3, 120);
}

TEST(CanonicalOrder, SearchCellSizeChangesNothing3D) {
  expectSameRun(smokeCase({"dimension=3", "numerics.spacing=4e-6", "substrate.width=100e-6",
                           "substrate.length=100e-6", "physics.heat=artificial_heat"}),
                2, 60);
}

}  // namespace
}  // namespace splat
