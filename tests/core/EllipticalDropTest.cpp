// Monaghan's elliptical drop (Monaghan 1994, JCP 110, 399-406, Sec. 5): a free 2D disk of radius R
// with the velocity field u = -A0 x, w = +A0 z (internal axes (x, z)), no walls, viscosity, gravity
// or surface tension. The incompressible solution stays an ellipse x^2/a^2 + z^2/b^2 = 1 with
// a b = R^2 and u = -A x, w = A z; the pressure P(t) (1 - x^2/a^2 - z^2/b^2) in Euler's equations
// gives (A^2 - A') a^2 = (A^2 + A') b^2 = 2 P / rho, so
//   a' = -A a,   A' = A^2 (a^4 - R^4) / (a^4 + R^4)            (integrated here with RK4),
// and the kinetic energy rho pi a b A^2 (a^2 + b^2) / 8 is conserved: A^2 (a^2 + b^2) = 2 A0^2 R^2.
// Standard setting (PySPH examples/elliptical_drop.py): R = 1 m, A0 = 100 1/s, c0 = 1400 m/s, to
// t = 0.0076 s, where b = 1.944 R.
//
// It judges the free-surface stretching of the coherent-film formulation (CoherentNumerics.h):
// semi-axes within 2 % and no break-up at the tips. The survey suite (DISABLED_, run it with
// --gtest_also_run_disabled_tests --gtest_filter='*Survey*') runs the same probe for summation
// versus continuity + delta-SPH with Wendland C2 at h = 1.3 and 1.5 dx and the cubic spline at h = dx.
// Semi-axes two ways: the extent of the centres over their initial extent (the affine exact map
// carries the initial outermost particles to the tips, so no dx/2 surface offset is guessed; it sees
// the tips) and the second moments over the initial lattice's (the bulk; a stray tip particle moves
// them little). Dx = R/25, 1976 particles, ~3 s on one thread.
// Measured with delta+-SPH shifting (the default here, t = 0.0076 s): a -0.58 / +0.44 %, b +0.83 /
// +0.20 %, volume -0.02 %, one cluster at the fixed 1.5 dx link at every sample.
// Measured before particle shifting (t = 0.0076 s, a: extent / moment, b: extent / moment):
// continuity + delta 0.1, Wendland C2 h = 1.5 dx (the default here): a +3.8 / +4.7 %, b +1.5 / +0.4 %,
// volume -0.06 %, tips intact: it FAILS on a (within 2 % up to t = 0.006 s). The minor axis is the
// one every configuration misses (survey: +3.7 to +20 %), with the volume kept, so the outline is
// no longer the ellipse of the exact flow.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "CoherentNumerics.h"
#include "KernelDispatch.h"
#include "PhysicsScenes.h"
#include "particles/ConnectedClusters.h"

namespace splat {
namespace {

constexpr double kR = 1.0;     // m
constexpr double kA0 = 100.0;  // 1/s
constexpr double kRho0 = 1000.0;
constexpr double kC0 = 1400.0;       // m/s: 14 A0 R (Ma <= 0.14 while |v| <= 2 A0 R)
constexpr double kDx = kR / 25;      // 1976 particles
constexpr double kTolerance = 0.02;  // semi-axes, relative
const std::array<double, 4> kTimes = {0.002, 0.004, 0.006, 0.0076};

/// The exact (incompressible) semi-axes a (along x), b = R^2 / a (along z) and A at time t.
struct Ellipse {
  double a, b, A;
};
Ellipse exactEllipse(double t) {
  auto rate = [](double A, double a) {
    const double a4 = std::pow(a / kR, 4);
    return std::array<double, 2>{A * A * (a4 - 1) / (a4 + 1), -A * a};
  };
  const int n = 20000;
  const double h = t / n;
  double A = kA0, a = kR;
  for (int k = 0; k < n; ++k) {
    const auto k1 = rate(A, a);
    const auto k2 = rate(A + 0.5 * h * k1[0], a + 0.5 * h * k1[1]);
    const auto k3 = rate(A + 0.5 * h * k2[0], a + 0.5 * h * k2[1]);
    const auto k4 = rate(A + h * k3[0], a + h * k3[1]);
    A += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]);
    a += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]);
  }
  return {a, kR * kR / a, A};
}

TEST(EllipticalDrop, ExactSolutionConservesEnergyAndMatchesPySph) {
  const Ellipse e = exactEllipse(0.0076);
  EXPECT_NEAR(e.A * e.A * (e.a * e.a + e.b * e.b), 2 * kA0 * kA0 * kR * kR, 1e-9 * kA0 * kA0);
  // PySPH's exact_solution (forward Euler, dt = 1e-4, to t = 0.0076): a = 0.5152, b = 1.9408, A = 70.75;
  // first order in dt, so within 0.5 % of RK4 (here: a = 0.5143, b = 1.9445, A = 70.31).
  EXPECT_NEAR(e.a, 0.5152, 0.005 * 0.5152);
  EXPECT_NEAR(e.b, 1.9408, 0.005 * 1.9408);
  EXPECT_NEAR(e.A, 70.75, 0.01 * 70.75);
}

struct DropSample {
  double t;
  double a_extent, b_extent;       ///< semi-axes from the particle extents (see measure())
  double a_moment, b_moment;       ///< semi-axes from the second moments
  std::size_t clusters_fixed;      ///< clusters with link 1.5 dx
  std::size_t clusters_stretched;  ///< clusters with link 1.5 dx b(t)/R
  double largest_fixed;            ///< mass fraction of the largest cluster, link 1.5 dx
};

/// Runs the drop with the numerics of c and samples it at kTimes.
template <class K>
std::vector<DropSample> runDrop(const Case& c, const K& kernel) {
  SceneBuilder<2> b(kDx, kRho0, 0.0,
                    c.numerics.density == DensityModel::Summation
                        ? std::function<double(double)>([&](double r) { return kernel.W(r); })
                        : std::function<double(double)>(),
                    kernel.support());
  b.addDroplet(VecD<2>::Zero(), 0.0, 2 * kR, Lattice::Square, VecD<2>::Zero(), 300.0);
  Scene<2> s = b.build();
  auto& ps = s.particles;
  VecD<2> centre = VecD<2>::Zero();
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) centre += ps.x[i] / static_cast<double>(ps.fluidCount());
  // Start on the exact solution: u = -A0 x, w = A0 z and (continuity) the density of the exact
  // pressure P0 (1 - r^2/R^2), P0 = rho A0^2 R^2 / 2, so no acoustic start-up transient is
  // measured. Summation density recomputes rho from the lattice and starts at p ~ 0 instead.
  const TaitEos eos(kRho0, kC0, c.numerics.eos_gamma, 0.0);
  const double P0 = 0.5 * kRho0 * kA0 * kA0 * kR * kR;
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    ps.x[i] -= centre;
    ps.v[i] = VecD<2>(-kA0 * ps.x[i][0], kA0 * ps.x[i][1]);
    ps.rho[i] = eos.density(P0 * std::max(0.0, 1.0 - ps.x[i].squaredNorm() / (kR * kR)));
  }
  s.max_speed = kA0 * kR;
  // The outermost centres of the initial disk: the tips of the affine map x -> (x a/R, z b/R) are
  // these particles, so extent(t) / extent(0) = a(t)/R exactly for the incompressible flow.
  double x0 = 0.0, z0 = 0.0, xx0 = 0.0, zz0 = 0.0;
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    x0 = std::max(x0, std::abs(ps.x[i][0]));
    z0 = std::max(z0, std::abs(ps.x[i][1]));
    xx0 += ps.x[i][0] * ps.x[i][0];
    zz0 += ps.x[i][1] * ps.x[i][1];
  }
  SphSolver<2, K> sim(c, std::move(s));
  std::vector<DropSample> out;
  for (double t : kTimes) {
    testing::runTo(sim, t);
    const FluidSample f = sim.fluidSample({"Mass", "Density"});
    const std::size_t n = f.size();
    double cx = 0.0, cz = 0.0, mass = 0.0, area = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      area += f.fields[0][i] / f.fields[1][i];
      cx += f.fields[0][i] * f.positions[3 * i];
      cz += f.fields[0][i] * f.positions[3 * i + 2];
      mass += f.fields[0][i];
    }
    cx /= mass, cz /= mass;
    double xlo = 1e300, xhi = -1e300, zlo = 1e300, zhi = -1e300, xx = 0.0, zz = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double x = f.positions[3 * i] - cx, z = f.positions[3 * i + 2] - cz;
      xlo = std::min(xlo, x), xhi = std::max(xhi, x), zlo = std::min(zlo, z), zhi = std::max(zhi, z);
      xx += x * x, zz += z * z;  // equal masses: the moments of the initial lattice compare directly
    }
    const Ellipse e = exactEllipse(t);
    DropSample d;
    d.t = t;
    d.a_extent = kR * (xhi - xlo) / (2 * x0);
    d.b_extent = kR * (zhi - zlo) / (2 * z0);
    d.a_moment = kR * std::sqrt(xx / xx0);
    d.b_moment = kR * std::sqrt(zz / zz0);
    const ClusterLabels fixed = connectedClusters(f.positions, f.fields[0], 1.5 * kDx);
    d.clusters_fixed = fixed.count();
    d.largest_fixed = largestClusterMassFraction(fixed);
    d.clusters_stretched = connectedClusters(f.positions, f.fields[0], 1.5 * kDx * e.b / kR).count();
    out.push_back(d);
    std::printf(
        "  t = %.4f s: a/a_exact - 1 = %+.2f %% (extent) %+.2f %% (moment), b/b_exact - 1 = %+.2f %% "
        "(extent) %+.2f %% (moment); clusters %zu (link 1.5 dx b/R = %.2f dx), %zu (link 1.5 dx, "
        "largest %.3f); sum m/rho / sum m/rho0 - 1 = %+.2f %%; %ld steps\n",
        t, 100 * (d.a_extent / e.a - 1), 100 * (d.a_moment / e.a - 1), 100 * (d.b_extent / e.b - 1),
        100 * (d.b_moment / e.b - 1), d.clusters_stretched, 1.5 * e.b / kR, d.clusters_fixed, d.largest_fixed,
        100 * (area / (mass / kRho0) - 1), sim.stepCount());
  }
  return out;
}

/// The drop's case: water-like, inviscid, c0 = 1400 m/s; numerics set by `numerics`.
Case dropCase(const std::function<void(Case&)>& numerics) {
  Case c = testing::hydroCase(2, kDx, kRho0, 0.0);
  c.numerics.viscosity = ViscosityModel::None;
  c.numerics.sound_speed = kC0;
  c.numerics.reorder_interval = 20;
  numerics(c);
  return c;
}

/// The probe's bounds. The exact flow stretches the initial lattice by b/R along z (1.94 at
/// t = 0.0076 s), so a fixed link of 1.5 dx would cut the exact affine map into rows once
/// b > 1.5 R: break-up is a gap wider than 1.5 x the exact flow's largest spacing, 1.5 dx b(t)/R.
/// Particle shifting keeps the spacing near dx, so the coherent formulation must also stay one
/// cluster at the fixed 1.5 dx link (without shifting: 36 clusters at t = 0.0076 s).
void expectEllipse(const std::vector<DropSample>& samples, const char* name, bool shifted) {
  for (const DropSample& d : samples) {
    const Ellipse e = exactEllipse(d.t);
    EXPECT_NEAR(d.a_extent, e.a, kTolerance * e.a) << name << " t = " << d.t;
    EXPECT_NEAR(d.b_extent, e.b, kTolerance * e.b) << name << " t = " << d.t;
    EXPECT_NEAR(d.a_moment, e.a, kTolerance * e.a) << name << " t = " << d.t;
    EXPECT_NEAR(d.b_moment, e.b, kTolerance * e.b) << name << " t = " << d.t;
    EXPECT_EQ(d.clusters_stretched, 1u) << name << " t = " << d.t << ": the tips broke up";
    if (shifted) {
      EXPECT_EQ(d.clusters_fixed, 1u) << name << " t = " << d.t << ": clusters at a 1.5 dx link";
    }
  }
}

std::vector<DropSample> runDropCase(const Case& c, const char* name) {
  std::printf("%s:\n", name);
  return testing::withCaseKernel<2>(c, [&](const auto& k) { return runDrop(c, k); });
}

TEST(EllipticalDrop, CoherentFilmNumericsFollowTheIncompressibleEllipse) {
  const Case c = dropCase(testing::useCoherentFilmNumerics);
  expectEllipse(runDropCase(c, "coherent-film numerics"), "coherent-film numerics", true);
}

struct DropConfig {
  const char* name;
  DensityModel density;
  KernelType kernel;
  double smoothing_ratio;
  PressureTerm pressure = PressureTerm::Symmetric;
};
class EllipticalDropSurvey : public ::testing::TestWithParam<DropConfig> {};

TEST_P(EllipticalDropSurvey, DISABLED_SemiAxesAndTips) {
  const DropConfig dc = GetParam();
  const Case c = dropCase([&](Case& k) {
    testing::useSurveyNumerics(k, dc.density, dc.kernel, dc.smoothing_ratio);
    k.numerics.pressure_term = dc.pressure;
  });
  expectEllipse(runDropCase(c, dc.name), dc.name, c.numerics.shifting != ShiftingModel::None);
}

INSTANTIATE_TEST_SUITE_P(
    Numerics, EllipticalDropSurvey,
    ::testing::Values(
        DropConfig{"SummationWendlandC2h13", DensityModel::Summation, KernelType::WendlandC2, 1.3},
        DropConfig{"SummationWendlandC2h15", DensityModel::Summation, KernelType::WendlandC2, 1.5},
        DropConfig{"SummationCubicH10", DensityModel::Summation, KernelType::CubicSpline, 1.0},
        DropConfig{"ContinuityWendlandC2h13", DensityModel::Continuity, KernelType::WendlandC2, 1.3},
        DropConfig{"ContinuityWendlandC2h15", DensityModel::Continuity, KernelType::WendlandC2, 1.5},
        DropConfig{"ContinuityCubicH10", DensityModel::Continuity, KernelType::CubicSpline, 1.0},
        DropConfig{"RiemannH20", DensityModel::Continuity, KernelType::WendlandC2, 2.0,
                   PressureTerm::Riemann}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace splat
