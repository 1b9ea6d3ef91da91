// Continuum surface force (physics/surface/ContinuumSurfaceForce.h) with sigma = 0.45 N/m
// as given, no calibration; 2D YSZ drops, Wendland C2 at h = 1.5 dx, dx = 1.5 um, continuity density
// (the model needs it) with delta-SPH 0.1 and artificial viscosity alpha = 0.02 (docs/physics-models.md).
//  - Flat surface: the colour gradient of a half-lattice summed over its rows is 1/2 (the basis of
//    the model's factor 2); a model without it gives half the Laplace pressure.
//  - Laplace: `splatsph calibrate`'s static drops (solver/app/Calibration.h) of 10, 15 and 20
//    spacings. A body force puts the capillary jump into the EOS pressure, so the interior pressure
//    itself (r < R/2, time-averaged) must be sigma/R within 10 %, the fitted C = sigma/strength within
//    10 % of 1 (for CSF the strength is sigma) and the fit's flat-interface pressure p0 near 0.
//  - Laplace 3D: one drop of 8 spacings, interior pressure 2 sigma/R within 10 %.
//  - Mode 2: the period of a 30 um drop against Rayleigh's omega^2 = n(n^2 - 1) sigma/(rho R^3), n = 2,
//    within 10 % (the pairwise forces ring 2.5x too fast: SurfaceTensionTest.cpp).
// Cost on one core: ~0 s, ~17 s, ~27 s and ~24 s.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "Calibration.h"
#include "ThermalScenes.h"
#include "case/CaseReader.h"
#include "kernel/CubicSpline.h"
#include "kernel/WendlandC2.h"
#include "physics/surface/ContinuumSurfaceForce.h"

namespace splat {
namespace {

Case csfCase() {
  Case c = thermal::surfaceDropCase(SurfaceTensionModel::Csf, 2, 1.5e-6);
  c.numerics.density = DensityModel::Continuity;
  c.numerics.density_diffusion = 0.1;
  c.numerics.artificial_viscosity_alpha = 0.02;
  return c;
}

CalibrationSettings settings() {
  CalibrationSettings s;
  s.target_sigma = 0.45;
  s.sound_speed = 60;
  s.oscillation = false;
  s.contact_angle = false;
  return s;
}

/// sum over the rows k of a flat 2D square half-lattice (rows z = -k dx) of dx g_k.z, and g_0.
template <class K>
std::pair<double, double> halfLatticeColourGradient(const K& kernel, double dx) {
  const int m = static_cast<int>(std::ceil(kernel.support() / dx)) + 1;
  double sum = 0.0, top = 0.0;
  for (int k = 0; k <= 2 * m; ++k) {
    double gz = 0.0;
    for (int i = -m; i <= m; ++i)
      for (int j = 0; j <= k + m; ++j) {
        const Eigen::Vector2d d(-i * dx, (j - k) * dx);  // x_ij, particle i in row k, j in row j
        if (d.squaredNorm() > 0) gz += dx * dx * kernel.gradFactor(d.norm()) * d.y();
      }
    if (k == 0) top = std::abs(gz);
    sum += dx * gz;
  }
  return {std::abs(sum), top};
}

TEST(ContinuumSurfaceForce, ColourGradientOfAFlatSurfaceSumsToOneHalf) {
  const double dx = 1.5e-6;
  const auto [wc2, wc2_top] = halfLatticeColourGradient(WendlandC2<2>(1.5 * dx), dx);
  const auto [cs, cs_top] = halfLatticeColourGradient(CubicSpline<2>(dx), dx);
  std::printf("sum_k dx |g_k|: Wendland C2 h = 1.5 dx %.4f, cubic spline h = dx %.4f (continuum 1/2)\n", wc2,
              cs);
  EXPECT_NEAR(wc2, 0.5, 0.01);
  EXPECT_NEAR(cs, 0.5, 0.01);
  // The model's reference for its surface-row weight is that top row.
  const ContinuumSurfaceForce<2, WendlandC2<2>> model(csfCase());
  EXPECT_NEAR(model.flatRowGradient(), wc2_top, 1e-9 * wc2_top);
}

TEST(ContinuumSurfaceForce, LaplacePressureWithin10PercentOfSigmaOverR2D) {
  const Case c = csfCase();
  CalibrationSettings s = settings();
  s.radii_dx = {10, 15, 20};
  std::ostringstream log;
  const CalibrationResult res = calibrateSurfaceTension(c, s, log);
  std::printf("%s", log.str().c_str());
  for (const LaplaceSample& d : res.laplace) {
    const double want = s.target_sigma / d.radius;
    std::printf("Laplace 2D CSF: R = %.2f um, p_in = %.0f Pa (+- %.0f), sigma/R = %.0f Pa, error %+.1f %%\n",
                d.radius * 1e6, d.pressure, d.spread, want, 100 * (d.pressure - want) / want);
    EXPECT_LT(std::abs(d.pressure - want) / want, 0.10);
  }
  std::printf("fit: C = %.3f, p0 = %.0f Pa\n", res.relation.sigma_per_strength, res.p0);
  EXPECT_NEAR(res.relation.sigma_per_strength, 1.0, 0.10);
  EXPECT_LT(std::abs(res.p0), 0.10 * s.target_sigma / res.laplace.back().radius);
  EXPECT_LT(res.relation.laplace_rel_error, 0.10);
}

TEST(ContinuumSurfaceForce, LaplacePressureWithin10PercentOfTwoSigmaOverR3D) {
  Case c = csfCase();
  c.dimension = 3;
  const LaplaceSample d = measureStaticDrop(c, 8 * c.numerics.spacing, 0.45, settings());
  const double want = 2 * 0.45 / d.radius;
  std::printf("Laplace 3D CSF: R = %.2f um, p_in = %.0f Pa (+- %.0f), 2 sigma/R = %.0f Pa, error %+.1f %%\n",
              d.radius * 1e6, d.pressure, d.spread, want, 100 * (d.pressure - want) / want);
  EXPECT_LT(std::abs(d.pressure - want) / want, 0.10);
}

TEST(ContinuumSurfaceForce, ModeTwoPeriodWithin10PercentOfRayleigh2D) {
  const Case c = csfCase();
  CalibrationSettings s = settings();
  // 2.3 periods: three crossings, so the period is taken over whole periods (the settled drop's
  // second moment is offset from its equilibrium by a lattice amount, which biases half periods
  // alternately by +-6 %).
  s.oscillation_periods = 2.3;
  std::ostringstream log;
  const ModeTwoResult m = measureModeTwo(c, 20 * c.numerics.spacing, s.target_sigma, s, &log);
  std::printf("%smode 2 CSF: R = %.2f um, period %.2f us, Rayleigh %.2f us, error %+.1f %%\n",
              log.str().c_str(), m.radius * 1e6, m.period * 1e6, m.rayleigh_period * 1e6,
              100 * (m.period - m.rayleigh_period) / m.rayleigh_period);
  EXPECT_GT(m.period, 0.0);
  EXPECT_LT(std::abs(m.period - m.rayleigh_period) / m.rayleigh_period, 0.10);
}

// Characterisation (issue 13, item 3), run by hand: the Laplace pressure of a 22.5 um drop and the
// mode-2 period of a 30 um drop at dx = 3, 1.5 and 0.75 um (the drop fixed, dx halved), with the
// observed order where the errors shrink. docs/validation.md has the numbers.
//   build/bin/splat_csf_physics_tests --gtest_also_run_disabled_tests --gtest_filter='*ConvergenceSurvey*'
TEST(ContinuumSurfaceForce, DISABLED_ConvergenceSurvey) {
  const double dxs[3] = {3e-6, 1.5e-6, 0.75e-6};
  double laplace[3], period[3];
  for (int k = 0; k < 3; ++k) {
    Case c = csfCase();
    c.numerics.spacing = dxs[k];
    const CalibrationSettings s = settings();
    const LaplaceSample d = measureStaticDrop(c, 22.5e-6, s.target_sigma, s);
    laplace[k] = (d.pressure - s.target_sigma / d.radius) / (s.target_sigma / d.radius);
    CalibrationSettings so = s;
    so.oscillation_periods = 2.3;
    const ModeTwoResult m = measureModeTwo(c, 30e-6, s.target_sigma, so, nullptr);
    period[k] = (m.period - m.rayleigh_period) / m.rayleigh_period;
    std::printf("dx = %.2f um: Laplace R = %.2f um %+.2f %% (fluctuation +- %.2f %%); mode 2 %+.2f %%\n",
                dxs[k] * 1e6, d.radius * 1e6, 100 * laplace[k], 100 * d.spread / (s.target_sigma / d.radius),
                100 * period[k]);
  }
  std::printf("observed order: Laplace %.2f, %.2f; mode 2 %.2f, %.2f\n",
              std::log2(std::abs(laplace[0] / laplace[1])), std::log2(std::abs(laplace[1] / laplace[2])),
              std::log2(std::abs(period[0] / period[1])), std::log2(std::abs(period[1] / period[2])));
}

// Characterisation (issue 13, item 3), run by hand: the 3D Laplace pressure of a 15 um drop at dx = 3,
// 1.5 and 0.75 um (5, 10 and 20 spacings; 524, 4,189 and 33,510 particles), with the observed order where
// the errors shrink. docs/validation.md has the numbers.
//   build/bin/splat_csf_physics_tests --gtest_also_run_disabled_tests --gtest_filter='*ConvergenceSurvey3D*'
TEST(ContinuumSurfaceForce, DISABLED_ConvergenceSurvey3D) {
  const double dxs[3] = {3e-6, 1.5e-6, 0.75e-6};
  double laplace[3];
  for (int k = 0; k < 3; ++k) {
    Case c = csfCase();
    c.dimension = 3;
    c.numerics.spacing = dxs[k];
    const CalibrationSettings s = settings();
    const LaplaceSample d = measureStaticDrop(c, 15e-6, s.target_sigma, s);
    const double want = 2 * s.target_sigma / d.radius;
    laplace[k] = (d.pressure - want) / want;
    std::printf(
        "dx = %.2f um: Laplace 3D R = %.2f um, p_in = %.0f Pa, 2 sigma/R = %.0f Pa, %+.2f %% (fluctuation "
        "+- %.2f %%)\n",
        dxs[k] * 1e6, d.radius * 1e6, d.pressure, want, 100 * laplace[k], 100 * d.spread / want);
    std::fflush(stdout);
  }
  std::printf("observed order: Laplace 3D %.2f, %.2f\n", std::log2(std::abs(laplace[0] / laplace[1])),
              std::log2(std::abs(laplace[1] / laplace[2])));
}

}  // namespace
}  // namespace splat
