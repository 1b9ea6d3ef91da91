// A YSZ liquid film sliding on a no-slip substrate: the sheet a splat spreads as, without the
// impact. 6 particles thick (dx = 1.5 um, 9 um), periodic along x over 90 um, starting at 60 m/s
// over a stationary substrate; hydrodynamics only (no heat, phase or surface tension),
// rho = 5890 kg/m^3, mu = 0.008 Pa s (viscous time H^2/nu = 60 us). Periodic, because a finite film
// on a no-slip wall is laid down by its own shear: its top overtakes its bottom and the sheet thins
// physically (measured: 90 um -> 1.1 mm long, 0.5 dx thick at 20 us), which no link length can keep
// one cluster; the periodic sheet only decelerates (Stokes layer), so any tearing is numerical.
// A coherent-film formulation (CoherentNumerics.h) must keep it one sheet: one connected cluster
// (link 1.5 dx) for 20 us, no particle through the wall, and its volume sum m/rho within 1 % of
// sum m/rho0. The survey suite (DISABLED_, run it with --gtest_also_run_disabled_tests
// --gtest_filter='*Survey*') runs the same probe for summation versus continuity + delta-SPH with
// Wendland C2 at h = 1.3 and 1.5 dx and the cubic spline at h = dx, and prints what the film does.
// 360 fluid and ~2.7k wall particles, ~23k steps: ~14 s on one thread.
// Measured before particle shifting: continuity + delta 0.1, Wendland C2 h = 1.5 dx (the default
// here) FAILS: one cluster until 1.86 us, then the largest cluster holds 0.25 of the mass at 4 us,
// 0.07 at 10 us, 0.06 at 20 us (45 clusters); fragments rise to 105 dx; volume within 0.01 %, no
// crossing. Every other configuration tears earlier (survey: 0.45-1.1 us); summation also swells
// like a gas (volume +78 to +190 %).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "CoherentNumerics.h"
#include "KernelDispatch.h"
#include "PhysicsScenes.h"
#include "common/Error.h"
#include "particles/ConnectedClusters.h"

namespace splat {
namespace {

constexpr double kDx = 1.5e-6;       // m
constexpr int kLayers = 6;           // film thickness in particles
constexpr double kLength = 90e-6;    // film length, m
constexpr double kSpeed = 60.0;      // initial film speed, m/s
constexpr double kRho0 = 5890.0;     // YSZ liquid, kg/m^3
constexpr double kMu = 0.008;        // Pa s
constexpr double kC0 = 10 * kSpeed;  // m/s: Ma = 0.1
constexpr double kEnd = 20e-6;       // s
constexpr double kSample = 2e-6;     // s between printed samples
constexpr int kCheckEvery = 10;      // steps between cluster checks

struct FilmRun {
  std::size_t max_clusters = 1;  ///< most clusters seen at a check
  double min_largest = 1.0;      ///< smallest mass fraction of the largest cluster at a check
  double first_split = -1.0;     ///< time of the first check with more than one cluster (-1: none)
  double min_z = 1e300;          ///< lowest fluid centre over all steps, m
  long crossings = 0;            ///< particle-steps at z <= 0
  double worst_volume = 0.0;     ///< worst |sum m/rho / sum m/rho0 - 1|
  bool stable = true;
  double final_mean_u = 0.0;  ///< mass-averaged x velocity at kEnd, m/s
};

/// The mean speed of a film of thickness H released at U over a no-slip wall, free top (the Stokes
/// layer's series): u/U = sum_k 8/((2k+1)^2 pi^2) exp(-(2k+1)^2 pi^2 nu t / (4 H^2)).
double analyticMeanSpeed(double U, double H, double nu, double t) {
  double s = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double n = (2 * k + 1) * M_PI;
    s += 8.0 / (n * n) * std::exp(-n * n * nu * t / (4 * H * H));
  }
  return U * s;
}

/// 3 coordinates per fluid particle in frame axes (x, 0, z), for ConnectedClusters.h.
template <class PS>
void framePositions(const PS& ps, std::vector<double>& x, std::vector<double>& m) {
  x.resize(3 * ps.fluidCount());
  m.resize(ps.fluidCount());
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    x[3 * i] = ps.x[i][0], x[3 * i + 1] = 0.0, x[3 * i + 2] = ps.x[i][1];
    m[i] = ps.m[i];
  }
}

template <class K>
FilmRun runFilm(const Case& c, const K& kernel) {
  SceneBuilder<2> b(kDx, kRho0, kMu,
                    c.numerics.density == DensityModel::Summation
                        ? std::function<double(double)>([&](double r) { return kernel.W(r); })
                        : std::function<double(double)>(),
                    kernel.support());
  const double x0 = -0.5 * kLength;
  b.addFluidBox(VecD<2>(x0, 0.0), VecD<2>(x0 + kLength, kLayers * kDx), VecD<2>(kSpeed, 0.0), 300.0);
  const int layers = wallLayers(kernel.support(), kDx);
  b.addSubstrate(VecD<2>(x0, 0.0), VecD<2>(x0 + kLength, 0.0), layers, 300.0);
  Scene<2> s = b.build();
  // The substrate no particle may pass, as buildScene() sets it for an impact (plane repulsion).
  s.slab.enabled = true;
  s.slab.layers = layers;
  s.slab.depth = layers * kDx;
  s.slab.half_extent[0] = kLength;  // covers the periodic domain
  SphSolver<2, K> sim(c, std::move(s), [&](CellGrid<2>& g) { g.setPeriodic(0, x0, x0 + kLength); });
  const auto& ps = sim.particles();
  const std::size_t nf = ps.fluidCount();
  FilmRun r;
  std::vector<double> x, m;
  double next_sample = 0.0;
  sim.setStepLimit(kEnd);
  try {
    for (;;) {
      const bool at_end = sim.time() >= kEnd * (1 - 1e-12);
      for (std::size_t i = 0; i < nf; ++i) {
        r.min_z = std::min(r.min_z, ps.x[i][1]);
        if (ps.x[i][1] <= 0.0) ++r.crossings;
      }
      const bool sample = sim.time() >= next_sample * (1 - 1e-12) || at_end;
      if (sim.stepCount() % kCheckEvery == 0 || sample) {
        framePositions(ps, x, m);
        const ClusterLabels cl = connectedClusters(x, m, 1.5 * kDx);
        r.max_clusters = std::max(r.max_clusters, cl.count());
        r.min_largest = std::min(r.min_largest, largestClusterMassFraction(cl));
        if (cl.count() > 1 && r.first_split < 0) r.first_split = sim.time();
        double v0 = 0.0, v = 0.0, mass = 0.0, mu = 0.0, xlo = 1e300, xhi = -1e300, top = 0.0;
        for (std::size_t i = 0; i < nf; ++i) {
          v0 += ps.m[i] / kRho0;
          v += ps.m[i] / ps.rho[i];
          mass += ps.m[i];
          mu += ps.m[i] * ps.v[i][0];
          xlo = std::min(xlo, ps.x[i][0]), xhi = std::max(xhi, ps.x[i][0]);
          top = std::max(top, ps.x[i][1]);
        }
        r.worst_volume = std::max(r.worst_volume, std::abs(v / v0 - 1));
        if (at_end) r.final_mean_u = mu / mass;
        if (sample) {
          // Mean thickness: the film's area over its length (outer edge to outer edge).
          std::printf(
              "  t = %4.1f us: mean u %5.1f m/s, length %5.1f um, mean thickness %.2f dx, top %.2f dx, "
              "clusters %zu (largest %.3f), volume %+.2f %%, lowest z %.2f dx, %ld steps\n",
              1e6 * sim.time(), mu / mass, 1e6 * (xhi - xlo + kDx), v0 / (xhi - xlo + kDx) / kDx,
              (top + 0.5 * kDx) / kDx, cl.count(), largestClusterMassFraction(cl), 100 * (v / v0 - 1),
              r.min_z / kDx, sim.stepCount());
          next_sample += kSample;
        }
      }
      if (at_end) break;
      sim.step();
    }
  } catch (const InstabilityError& e) {
    r.stable = false;
    std::printf("  unstable at t = %.2f us: %s\n", 1e6 * sim.time(), e.what());
  }
  std::printf(
      "  most clusters %zu, smallest largest-cluster fraction %.3f, first split at %.2f us, "
      "lowest z %.3f dx, %ld particle-steps at z <= 0, worst volume error %.2f %%\n",
      r.max_clusters, r.min_largest, 1e6 * r.first_split, r.min_z / kDx, r.crossings, 100 * r.worst_volume);
  return r;
}

Case filmCase(const std::function<void(Case&)>& numerics) {
  Case c = testing::hydroCase(2, kDx, kRho0, kMu);
  c.numerics.sound_speed = kC0;
  numerics(c);
  return c;
}

void expectCoherentFilm(const FilmRun& r, const char* name) {
  EXPECT_TRUE(r.stable) << name;
  EXPECT_EQ(r.max_clusters, 1u) << name << ": the film tore (largest cluster down to " << r.min_largest
                                << " of the mass, first at t = " << r.first_split << " s)";
  EXPECT_EQ(r.crossings, 0) << name;
  EXPECT_GT(r.min_z, 0.0) << name;
  EXPECT_LT(r.worst_volume, 0.01) << name;
  // The wall's viscous traction: the sheet slows as the Stokes layer says (the wall at z = 0, the
  // sheet kLayers dx thick). 10 %: six particles across the layer (measured +6.8 % at 20 us); a film
  // that lifts off the wall (no wall tension) is +108 % too fast, one without shifting +28 %.
  const double expected = analyticMeanSpeed(kSpeed, kLayers * kDx, kMu / kRho0, kEnd);
  std::printf("  mean speed at %.0f us: %.2f m/s, Stokes layer %.2f m/s (%+.1f %%)\n", 1e6 * kEnd,
              r.final_mean_u, expected, 100 * (r.final_mean_u / expected - 1));
  EXPECT_NEAR(r.final_mean_u, expected, 0.10 * expected) << name;
}

FilmRun runFilmCase(const Case& c, const char* name) {
  std::printf("%s:\n", name);
  return testing::withCaseKernel<2>(c, [&](const auto& k) { return runFilm(c, k); });
}

TEST(SlidingFilm, CoherentFilmNumericsKeepOneSheetFor20Microseconds) {
  const Case c = filmCase(testing::useCoherentFilmNumerics);
  expectCoherentFilm(runFilmCase(c, "coherent-film numerics"), "coherent-film numerics");
}

struct FilmConfig {
  const char* name;
  DensityModel density;
  KernelType kernel;
  double smoothing_ratio;
  bool shifting = true;
  bool wall_tension = true;
  PressureTerm pressure = PressureTerm::Symmetric;
};
class SlidingFilmSurvey : public ::testing::TestWithParam<FilmConfig> {};

TEST_P(SlidingFilmSurvey, DISABLED_OneSheetNoCrossingVolume) {
  const FilmConfig fc = GetParam();
  const Case c = filmCase([&](Case& k) {
    testing::useSurveyNumerics(k, fc.density, fc.kernel, fc.smoothing_ratio);
    k.numerics.shifting = fc.shifting ? ShiftingModel::DeltaPlus : ShiftingModel::None;
    k.numerics.wall_tension = fc.wall_tension;
    k.numerics.pressure_term = fc.pressure;
  });
  expectCoherentFilm(runFilmCase(c, fc.name), fc.name);
}

INSTANTIATE_TEST_SUITE_P(
    Numerics, SlidingFilmSurvey,
    ::testing::Values(
        FilmConfig{"SummationWendlandC2h13", DensityModel::Summation, KernelType::WendlandC2, 1.3},
        FilmConfig{"SummationWendlandC2h15", DensityModel::Summation, KernelType::WendlandC2, 1.5},
        FilmConfig{"SummationCubicH10", DensityModel::Summation, KernelType::CubicSpline, 1.0},
        FilmConfig{"ContinuityWendlandC2h13", DensityModel::Continuity, KernelType::WendlandC2, 1.3},
        FilmConfig{"ContinuityWendlandC2h15", DensityModel::Continuity, KernelType::WendlandC2, 1.5},
        FilmConfig{"ContinuityCubicH10", DensityModel::Continuity, KernelType::CubicSpline, 1.0},
        FilmConfig{"NoShifting", DensityModel::Continuity, KernelType::WendlandC2, 1.5, false},
        FilmConfig{"NoWallTension", DensityModel::Continuity, KernelType::WendlandC2, 1.5, true, false},
        FilmConfig{"TensileControl", DensityModel::Continuity, KernelType::WendlandC2, 1.5, true, true,
                   PressureTerm::TensileControl},
        FilmConfig{"RiemannH20", DensityModel::Continuity, KernelType::WendlandC2, 2.0, true, true,
                   PressureTerm::Riemann}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace splat
