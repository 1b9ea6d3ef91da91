// Surface tension after calibration in 3D (docs/physics-models.md): the Tartakovsky-Meakin pairwise force,
// Wendland C2 at h = 1.5 dx, YSZ at the study's 3D spacing dx = 3 um, with the shipped 3D relation of
// cases/calibration/pairwise-cosine.toml (`splatsph calibrate`, static drops of 8, 10 and 12 spacings
// at c0 = 30 m/s, command in docs/physics-models.md, "Calibration").
//  - Laplace: a drop of 8.5 spacings (none of the fitted radii) with the strength for sigma = 0.45 N/m
//    must hold p_in - p0 = 2 sigma/R within 10 %; p is the interior (r < R/2) mechanical pressure (EOS
//    pressure plus the pair force's virial), averaged over 4-6 capillary times, p0 the relation's
//    flat-interface value refitted from its radii and pressures (p = p0 + 2 sigma/R, least squares in 1/R).
//  - The virial must cancel >= 85 % of the EOS pressure (a wrong or missing virial fails).
// Why 4-6 tc (measured, docs/validation.md "The pairwise Laplace tests"): the drop settles into one of
// a few static lattice states, and round-off picks which: permuting the particles
// (numerics.reorder_interval 50 / 37 / 0) gave -3.6 / -7.8 / -2.0 % (-3.4 / -8.0 % over 6-8 tc, so a
// longer window does not help), the canonical neighbour order -5.5 %, while 0.8 x the calibrated
// strength gives -19.4 %. The bound stays the 10 % the test has always had: the worst round-off
// state (-8.0 %) is inside it with 2 points of margin, which is thin. Over 2-4 tc (the old window) the
// lattice still rings; at other radii the lattice residual stress differs (+11.4 % at 11 dx, once).
// Averaging realisations (CalibrationSettings::realisations, as the 2D test does) would narrow the
// round-off spread but costs a full drop each.
// Why the relation file and not calibrateSurfaceTension here: the calibration of 8, 10, 12 costs
// ~300 s of CPU. This drop: ~110 s of CPU on a loaded 2-core machine (one thread, 2,930 steps).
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

Case calibrationCase3D() {
  Case c = thermal::surfaceDropCase(SurfaceTensionModel::PairwiseCosine, 3, 3e-6);
  c.physics.calibration_file = "calibration/pairwise-cosine.toml";  // relative to the case
  return c;
}

TEST(SurfaceTension, LaplacePressureWithin10PercentAfterCalibration3D) {
  const Case c = calibrationCase3D();
  const CalibrationRelation rel = findRelation(c, calibrationPath(c));
  ASSERT_EQ(rel.dimension, 3);
  ASSERT_GE(rel.radii.size(), 3u);
  ASSERT_EQ(rel.radii.size(), rel.pressures.size());
  const auto [p0, slope] = thermal::relationFit(rel);  // at the relation's strength
  std::printf("relation 3D: C = %.4g, fitted sigma %.3f N/m at strength %.4g, p0 = %.0f Pa\n",
              rel.sigmaPerStrengthAt(c.numerics.spacing), slope / 2.0, rel.strength, p0);
  EXPECT_NEAR(slope / 2.0 / rel.strength, rel.sigma_per_strength, 1e-6 * rel.sigma_per_strength);

  CalibrationSettings s;  // the calibration's static-drop settings, settled longer
  s.target_sigma = 0.45;
  s.sound_speed = 30;
  s.settle_times = 4;
  s.average_times = 2;
  const double strength = s.target_sigma / rel.sigmaPerStrengthAt(c.numerics.spacing);
  const LaplaceSample drop = measureStaticDrop(c, 8.5 * c.numerics.spacing, strength, s);
  const double dp = drop.pressure - p0 * strength / rel.strength;
  const double want = 2.0 * s.target_sigma / drop.radius;
  std::printf(
      "Laplace 3D (pairwise): R = %.2f um, p_in = %.0f Pa (+- %.0f over the window, EOS part %.0f "
      "Pa), p_in - p0 = %.0f Pa, 2 sigma/R = %.0f Pa, error %+.1f %%, %ld steps\n",
      drop.radius * 1e6, drop.pressure, drop.spread, drop.eos_pressure, dp, want, 100 * (dp - want) / want,
      drop.steps);
  EXPECT_LT(std::abs(dp - want) / want, 0.10);
  EXPECT_LT(std::abs(drop.pressure), 0.15 * drop.eos_pressure);
}

// Issue 13, item 3: the same drop (R = 25.5 um, 8.5 spacings at the study's 3 um) with the shipped relation
// at dx = 3, 2 and 1.5 um, the strength from the relation's sigmaPerStrengthAt(dx). Characterisation, not
// a bound: the relation was fitted at 3 um (docs/validation.md, "Convergence of the exact-solution tests").
TEST(SurfaceTension, DISABLED_ConvergenceSurvey3D) {
  const double dxs[3] = {3e-6, 2e-6, 1.5e-6};
  double err[3];
  CalibrationSettings s;
  s.target_sigma = 0.45;
  s.sound_speed = 30;
  s.settle_times = 4;
  s.average_times = 2;
  for (int k = 0; k < 3; ++k) err[k] = thermal::laplaceAtSpacing(3, dxs[k], 25.5e-6, s).error;
  std::printf("observed order: %.2f, %.2f (spacing ratios 1.5, 1.33)\n",
              std::log(std::abs(err[0] / err[1])) / std::log(1.5),
              std::log(std::abs(err[1] / err[2])) / std::log(4.0 / 3.0));
}

}  // namespace
}  // namespace splat
