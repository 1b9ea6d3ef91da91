// Surface tension after calibration, 2D: the Tartakovsky-Meakin pairwise force, Wendland C2
// at h = 1.5 dx, YSZ at dx = 1.5 um, with the shipped 2D relation of cases/calibration/pairwise-cosine.toml
// (C = sigma/strength, and p0, the flat-interface pressure refitted from its radii and pressures).
// A drop of 13 spacings with the strength for sigma = 0.45 N/m must hold p_in - p0 = sigma/R within
// 10 %; p is the interior (r < R/2) mechanical pressure (EOS pressure plus the pair force's virial,
// PairwiseCosine.h), averaged over 4-6 capillary times and over 3 realisations (the unperturbed
// lattice and two fixed-seed velocity kicks of 1e-4 c0; CalibrationSettings::realisations).
// Why these settings (measured, docs/validation.md "The pairwise Laplace tests"):
//  - For ~4 capillary times the settling lattice rings by +-30 kPa; an average over 2-4 tc (the old
//    test) was decided by round-off (0.1 % or 27.9 % on a neighbour-order change). From ~4 tc the
//    drop is static and its pressure is an attractor: permuting the particles
//    (numerics.reorder_interval 50 / 37 / 0) gives +0.7 / +1.0 / +0.7 % here.
//  - The static drop is an elastic solid whose interior pressure carries a lattice residual stress
//    (+-1 kPa between realisations here, +-10 kPa between radii of 10-20 dx): p_in - p0 = sigma/R
//    holds to ~25 % across radii, and at this radius 0.8 x the calibrated strength still gives -7.5 %.
//    So the test also records its number: p_in - p0 must stay within 3 % of sigma/R of the measured
//    value (round-off moves it by 0.3 %, 0.9 x / 0.8 x the strength by 5.6 % / 8.2 %), the virial
//    must cancel >= 90 % of the EOS pressure (a wrong or missing virial fails), and the realisations'
//    standard error must stay below 10 % of sigma/R.
// Cost 41-43 s of CPU (one thread, 2-core machine under load; 3 x 7,700 steps).
// Wendland C2 at h = 1.5 dx: with the cubic spline at h = dx the pair force locks the particles into
// a lattice whose pressure swamps the capillary one (docs/physics-models.md, "Calibration").
// The mode-2 oscillation is a recorded characterisation, not a test: the pairwise drop rings ~2.5x
// faster than Rayleigh (an elastic lattice: 19.3 vs 48.4 us at R = 30 um); `splatsph calibrate`
// measures it and writes period_rel_error into the relation file (0.60 in the shipped one).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "Calibration.h"
#include "LaplaceSurvey.h"
#include "ThermalScenes.h"
#include "case/CaseReader.h"
#include "physics/surface/CalibrationFile.h"

namespace splat {
namespace {

/// The static drop's settings: sigma = 0.45 N/m, c0 = 60 m/s, settled 4 capillary times, averaged over
/// 2 more, 3 realisations (why: the head of this file).
CalibrationSettings laplaceSettings() {
  CalibrationSettings s;
  s.target_sigma = 0.45;
  s.sound_speed = 60;
  s.settle_times = 4;
  s.average_times = 2;
  s.realisations = 3;
  return s;
}

TEST(SurfaceTension, LaplacePressureWithin10PercentAfterCalibration2D) {
  Case c = thermal::surfaceDropCase(SurfaceTensionModel::PairwiseCosine, 2, 1.5e-6);
  c.physics.calibration_file = "calibration/pairwise-cosine.toml";  // relative to the case
  const CalibrationRelation rel = findRelation(c, calibrationPath(c));
  ASSERT_EQ(rel.dimension, 2);
  const auto [p0, slope] = thermal::relationFit(rel);  // at the relation's strength
  EXPECT_NEAR(slope / rel.strength, rel.sigma_per_strength, 1e-6 * rel.sigma_per_strength);

  const CalibrationSettings s = laplaceSettings();
  const double strength = s.target_sigma / rel.sigmaPerStrengthAt(c.numerics.spacing);
  const LaplaceSample drop = measureStaticDrop(c, 13 * c.numerics.spacing, strength, s);
  const double dp = drop.pressure - p0 * strength / rel.strength;
  const double want = s.target_sigma / drop.radius;
  std::printf("Laplace 2D (pairwise): R = %.2f um, realisations p =", drop.radius * 1e6);
  for (double p : drop.realisation_pressures) std::printf(" %.0f", p);
  std::printf(
      " Pa, mean %.0f +- %.0f Pa (EOS part %.0f Pa), p0 at this strength %.0f Pa; p_in - p0 = %.0f "
      "Pa vs sigma/R = %.0f Pa (%+.1f %%), %ld steps\n",
      drop.pressure, drop.error, drop.eos_pressure, p0 * strength / rel.strength, dp, want,
      100 * (dp - want) / want, drop.steps);
  const double recorded = 23033;  // Pa, p_in - p0 measured 2026-12-16 (docs/validation.md)
  EXPECT_LT(std::abs(dp - want), 0.10 * want);
  EXPECT_LT(std::abs(dp - recorded), 0.03 * want);
  EXPECT_LT(std::abs(drop.pressure), 0.10 * drop.eos_pressure);
  EXPECT_LT(drop.error, 0.10 * want);
}

// Characterisation (issue 13, item 3), run by hand: the same drop (R = 19.5 um, 13 spacings at 1.5 um)
// with the shipped relation at dx = 3, 1.5 and 0.75 um, the strength from the relation's C(dx) and p0
// scaled with the strength as above: how the calibration carries to other resolutions, with the observed
// order where the errors shrink. docs/validation.md has the numbers.
//   build/bin/splat_surface_physics_tests --gtest_also_run_disabled_tests
//   --gtest_filter='*ConvergenceSurvey*'
TEST(SurfaceTension, DISABLED_ConvergenceSurvey2D) {
  const double dxs[3] = {3e-6, 1.5e-6, 0.75e-6};
  double err[3];
  for (int k = 0; k < 3; ++k) err[k] = thermal::laplaceAtSpacing(2, dxs[k], 19.5e-6, laplaceSettings()).error;
  std::printf("observed order: %.2f, %.2f\n", std::log2(std::abs(err[0] / err[1])),
              std::log2(std::abs(err[1] / err[2])));
}

}  // namespace
}  // namespace splat
