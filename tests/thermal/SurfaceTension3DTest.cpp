// Surface tension after calibration in 3D (docs/physics-models.md): the Tartakovsky-Meakin pairwise force,
// Wendland C2 at h = 1.5 dx, YSZ at the study's 3D spacing dx = 3 um, with the shipped 3D relation of
// cases/calibration/pairwise-cosine.toml (`splatsph calibrate`, static drops of 8, 10 and 12 spacings
// at c0 = 30 m/s, command in docs/physics-models.md, "Calibration").
//  - Laplace: a drop of 8.5 spacings (none of the fitted radii, nor the calibration's own check at 9)
//    with the strength for sigma = 0.45 N/m must hold p_in - p0 = 2 sigma/R within 10 %; p is the
//    mechanical pressure (EOS pressure plus the pair force's virial), p0 the relation's flat-interface
//    value refitted from its radii and pressures (p = p0 + 2 sigma/R, least squares in 1/R).
// Why the relation file and not calibrateSurfaceTension here: in 3D the fit needs drops of >= 8
// spacings (at 5-7 spacings the interior r < R/2 lies within the 3 dx cut-off of the surface and the
// time-averaged pressure scatters by 20-60 kPa against a 2 sigma/R of 40-60 kPa), and the
// calibration of 8, 10, 12 costs ~300 s of CPU; this drop costs ~40 s (one thread).
// Measured scatter (the lattice, not the time average, dominates it): fit residual 7.9 %; at sigma =
// 0.45 N/m p_in - p0 against 2 sigma/R: -2.4 % at 8.5 dx (this test), -4.1 % at 9 dx (the
// calibration's check), +11.4 % at 11 dx (outside 10 %: the bound holds inside the fitted range's
// lower half, not everywhere). A round-off change of the strength moves the 8.5 dx result by ~0.6 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "Calibration.h"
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
  // Flat-interface pressure p0 at the calibration strength: least squares p = p0 + b/R.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < rel.radii.size(); ++k) {
    const double x = 1.0 / rel.radii[k];
    sx += x, sy += rel.pressures[k], sxx += x * x, sxy += x * rel.pressures[k];
  }
  const double n = static_cast<double>(rel.radii.size());
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double p0 = (sy - slope * sx) / n;
  std::printf("relation 3D: C = %.4g, fitted sigma %.3f N/m at strength %.4g, p0 = %.0f Pa\n",
              rel.sigmaPerStrengthAt(c.numerics.spacing), slope / 2.0, rel.strength, p0);
  EXPECT_NEAR(slope / 2.0 / rel.strength, rel.sigma_per_strength, 1e-6 * rel.sigma_per_strength);

  CalibrationSettings s;  // the calibration's static-drop settings
  s.target_sigma = 0.45;
  s.sound_speed = 30;
  s.settle_times = 2;
  s.average_times = 2;
  const double strength = s.target_sigma / rel.sigmaPerStrengthAt(c.numerics.spacing);
  const LaplaceSample drop = measureStaticDrop(c, 8.5 * c.numerics.spacing, strength, s);
  const double dp = drop.pressure - p0 * strength / rel.strength;
  const double want = 2.0 * s.target_sigma / drop.radius;
  std::printf("Laplace 3D: R = %.2f um, p_in - p0 = %.0f Pa (+- %.0f over the window), 2 sigma/R = %.0f Pa, "
              "error %.1f %%, %ld steps\n",
              drop.radius * 1e6, dp, drop.spread, want, 100 * std::abs(dp - want) / want, drop.steps);
  EXPECT_LT(std::abs(dp - want) / want, 0.10);
}

}  // namespace
}  // namespace splat
