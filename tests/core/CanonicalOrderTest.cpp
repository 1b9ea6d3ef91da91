// The neighbour search is an implementation detail: with the lists in canonical order and the
// re-sort on a fixed grid, the search's cell size changes no bit of a run (impact scenes in 2D and
// 3D, summation and continuity density, heat, phase and surface tension, re-sorts included), and
// neither does a Verlet skin (numerics.neighbour_skin).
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

/// Steps a case with 1 and with `k` search cells per support (and a Verlet skin `skin`, in supports)
/// and compares every frame array bitwise.
void expectSameRun(Case c, int k, int steps, double skin = 0.0) {
  c.numerics.cells_per_support = 1;
  c.numerics.neighbour_skin = 0.0;
  auto a = makeSimulation(c);
  c.numerics.cells_per_support = k;
  c.numerics.neighbour_skin = skin;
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

// A Verlet skin (numerics.neighbour_skin) reuses candidate lists across steps: the same lists, the same
// run. The coherent-film numerics of the reference case (shifting, continuity, Morris, the frozen skin).
TEST(CanonicalOrder, VerletSkinChangesNothing2D) {
  expectSameRun(
      readCase(std::string(SPLAT_SOURCE_DIR) + "/cases/ysz-2d-45deg.toml",
               {parseOverride("numerics.spacing=3e-6"), parseOverride("numerics.reorder_interval=20")}),
      1, 300, 0.1);
  expectSameRun(smokeCase({}), 2, 120, 0.3);
}

TEST(CanonicalOrder, VerletSkinChangesNothing3D) {
  expectSameRun(smokeCase({"dimension=3", "numerics.spacing=4e-6", "substrate.width=100e-6",
                           "substrate.length=100e-6", "physics.heat=artificial_heat"}),
                1, 60, 0.1);
}

}  // namespace
}  // namespace splat
