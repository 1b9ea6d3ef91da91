// delta+-SPH shifting (physics/hydro/ParticleShifting.h) on a resting square of fluid: the free-surface
// indicator (smallest eigenvalue of the renormalisation matrix) is 1 in the bulk, in the surface
// region (0.4-0.75, ~0.5) on a flat edge and below 0.4 at a corner; the shift moves a displaced particle back
// towards its lattice site; near the surface only along it.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "PhysicsScenes.h"
#include "kernel/WendlandC2.h"
#include "physics/hydro/ParticleShifting.h"

namespace splat {
namespace {

constexpr double kDx = 1e-3;
constexpr int kSide = 16;  // particles per side

Case shiftingCase() {
  Case c = testing::hydroCase(2, kDx);
  c.numerics.density = DensityModel::Continuity;
  c.numerics.kernel = KernelType::WendlandC2;
  c.numerics.smoothing_ratio = 2.0;
  c.numerics.sound_speed = 10.0;
  c.numerics.shifting = ShiftingModel::DeltaPlus;
  return c;
}

using Solver = SphSolver<2, WendlandC2<2>>;
constexpr double kSurface = ParticleShifting<2, WendlandC2<2>>::kSurface;
constexpr double kBulk = ParticleShifting<2, WendlandC2<2>>::kBulk;

Scene<2> square(const Case& c, const WendlandC2<2>& k, double displace) {
  SceneBuilder<2> b(kDx, c.material.density, 0.0, {}, k.support());
  b.addFluidBox(VecD<2>(0, 0), VecD<2>(kSide * kDx, kSide * kDx), VecD<2>::Zero(), 300.0);
  Scene<2> s = b.build();
  // The particle nearest the centre moves 0.2 dx along +x.
  for (std::size_t i = 0; i < s.particles.fluidCount(); ++i) {
    const VecD<2> d = s.particles.x[i] - VecD<2>(0.5 * (kSide + 1) * kDx, 0.5 * (kSide + 1) * kDx);
    if (d.norm() < 0.1 * kDx) s.particles.x[i][0] += displace * kDx;
  }
  return s;
}

/// The square's solver after its first force evaluation (the model's fields are set).
std::unique_ptr<Solver> squareSolver(double displace) {
  const Case c = shiftingCase();
  const WendlandC2<2> k(c.smoothingLength());
  return std::make_unique<Solver>(c, square(c, k, displace));
}

/// Distance of a cell centre (in dx) from the nearest edge of the square.
double inset(double x, double z) { return std::min(std::min(x, kSide - x), std::min(z, kSide - z)); }

TEST(ParticleShifting, SurfaceIndicatorIsOneInTheBulkAndLowOnTheEdges) {
  const auto sim = squareSolver(0.0);
  const auto& ps = sim->particles();
  const auto& lambda = ps.fields.values(ps.fields.find("SurfaceIndicator"));
  int bulk = 0, edge = 0;
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    const double x = ps.x[i][0] / kDx, z = ps.x[i][1] / kDx;  // cell centres at 0.5 .. kSide - 0.5
    const double in = inset(x, z);
    if (in > 4.0) {  // beyond the support (4 dx) from every edge
      EXPECT_NEAR(lambda[i], 1.0, 0.02) << "bulk particle at (" << x << ", " << z << ")";
      ++bulk;
    } else if (in < 1.0) {  // the outermost row: a flat surface reads ~0.5, a corner less
      const bool corner = std::max(std::min(x, kSide - x), std::min(z, kSide - z)) < 1.0;
      if (corner) {
        EXPECT_LT(lambda[i], kSurface) << "corner particle at (" << x << ", " << z << ")";
      } else {
        EXPECT_GT(lambda[i], kSurface) << "edge particle at (" << x << ", " << z << ")";
        EXPECT_LT(lambda[i], kBulk) << "edge particle at (" << x << ", " << z << ")";
      }
      ++edge;
    }
  }
  EXPECT_EQ(bulk, 8 * 8);
  EXPECT_EQ(edge, 4 * kSide - 4);
}

TEST(ParticleShifting, DisplacedParticleIsShiftedBackAndTheLatticeIsNot) {
  const auto sim = squareSolver(0.2);
  const auto& ps = sim->particles();
  const auto& dir = ps.fields.values(ps.fields.find("ShiftDirection"));
  // dr = -C (2h)^2 (|v|max dt/h) dir: a displaced particle's dir points along its displacement (+x).
  std::size_t moved = ps.fluidCount();
  for (std::size_t i = 0; i < ps.fluidCount(); ++i)
    if (std::abs(ps.x[i][0] / kDx - std::round(ps.x[i][0] / kDx - 0.5) - 0.5) > 0.1) moved = i;
  ASSERT_LT(moved, ps.fluidCount());
  EXPECT_GT(dir[2 * moved], 0.0);
  EXPECT_NEAR(dir[2 * moved + 1], 0.0, 1e-9 * std::abs(dir[2 * moved]));
  // A bulk particle of the undisturbed lattice (far from the displaced one and the edges) has no shift.
  const auto rest = squareSolver(0.0);
  const auto& pr = rest->particles();
  const auto& d0 = pr.fields.values(pr.fields.find("ShiftDirection"));
  for (std::size_t i = 0; i < pr.fluidCount(); ++i) {
    const double x = pr.x[i][0] / kDx, z = pr.x[i][1] / kDx;
    if (inset(x, z) > 4.0) {
      EXPECT_LT(std::hypot(d0[2 * i], d0[2 * i + 1]), 1e-9 * std::abs(dir[2 * moved]));
    }
  }
}

}  // namespace
}  // namespace splat
