// delta+-SPH shifting (physics/hydro/ParticleShifting.h) on a resting square of fluid: the free-surface
// indicator (smallest eigenvalue of the renormalisation matrix) is 1 in the bulk, in the surface
// region (0.4-0.75, ~0.5) on a flat edge and below 0.4 at a corner; the shift moves a displaced particle back
// towards its lattice site; near the surface only along it. The transport velocity's background-pressure
// acceleration (physics/hydro/TransportVelocity.h) against a brute-force sum over every particle.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "PhysicsScenes.h"
#include "kernel/WendlandC2.h"
#include "physics/hydro/ParticleShifting.h"
#include "physics/hydro/TransportVelocity.h"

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

TEST(TransportVelocity, BackgroundPressurePushesADisplacedParticleBackAsTheBruteForceSum) {
  Case c = shiftingCase();
  c.numerics.shifting = ShiftingModel::TransportVelocity;
  const WendlandC2<2> k(c.smoothingLength());
  const Solver sim(c, square(c, k, 0.2));
  const auto& ps = sim.particles();
  const auto& g = ps.fields.values(ps.fields.find("TransportAcceleration"));
  const double pb = c.material.density * c.numerics.sound_speed * c.numerics.sound_speed;  // the default
  std::size_t moved = ps.fluidCount();
  for (std::size_t i = 0; i < ps.fluidCount(); ++i)
    if (std::abs(ps.x[i][0] / kDx - std::round(ps.x[i][0] / kDx - 0.5) - 0.5) > 0.1) moved = i;
  ASSERT_LT(moved, ps.fluidCount());
  // g_i = -(p_b / m_i) sum_j (V_i^2 + V_j^2) grad_i W_ij over every other particle (no neighbour list).
  VecD<2> brute = VecD<2>::Zero();
  const double vi = ps.m[moved] / ps.rho[moved];
  for (std::size_t j = 0; j < ps.size(); ++j) {
    if (j == moved) continue;
    const VecD<2> d = ps.x[moved] - ps.x[j];
    const double vj = ps.m[j] / ps.rho[j];
    brute += (vi * vi + vj * vj) * k.gradFactor(d.norm()) * d;
  }
  brute *= -pb / ps.m[moved];
  // The particle sits in the bulk (lambda >= 0.75, no surface particle near): the full correction.
  EXPECT_GT(ps.fields.values(ps.fields.find("SurfaceIndicator"))[moved], kBulk);
  EXPECT_LT(brute[0], 0.0);  // back towards its lattice site (it was moved along +x)
  EXPECT_NEAR(g[2 * moved], brute[0], 1e-9 * std::abs(brute[0]));
  EXPECT_NEAR(g[2 * moved + 1], brute[1], 1e-9 * std::abs(brute[0]));
  // On a flat edge of the resting square only the tangential part is kept: no pull out of the liquid.
  const Solver rest(c, square(c, k, 0.0));
  const auto& pr = rest.particles();
  const auto& g0 = pr.fields.values(pr.fields.find("TransportAcceleration"));
  int edge = 0;
  for (std::size_t i = 0; i < pr.fluidCount(); ++i) {
    const double x = pr.x[i][0] / kDx, z = pr.x[i][1] / kDx;
    if (z > kSide - 1 && x > 4 && x < kSide - 4) {  // the top row, away from the corners
      ++edge;
      EXPECT_LT(std::abs(g0[2 * i + 1]), 1e-9 * std::abs(brute[0])) << "top-row particle at x = " << x;
    }
  }
  EXPECT_GT(edge, 4);
}

}  // namespace
}  // namespace splat
