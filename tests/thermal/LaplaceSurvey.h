#pragma once
// One point of the Laplace convergence surveys (issue 13, item 3; SurfaceTension.DISABLED_ConvergenceSurvey2D
// and 3D): a resting pairwise-cosine drop at spacing dx with the shipped calibration relation, the
// strength from the relation's sigmaPerStrengthAt(dx) and the flat-interface pressure p0 scaled with the
// strength, against the Laplace pressure (D - 1) sigma / R.
#include <cstdio>

#include "Calibration.h"
#include "ThermalScenes.h"
#include "physics/surface/CalibrationFile.h"

namespace splat::thermal {

struct LaplaceSurveyPoint {
  LaplaceSample drop;
  double dp = 0.0;     ///< p_in - p0, Pa
  double want = 0.0;   ///< (D - 1) sigma / R, Pa
  double error = 0.0;  ///< (dp - want) / want
};

inline LaplaceSurveyPoint laplaceAtSpacing(int dimension, double dx, double radius,
                                           const CalibrationSettings& s) {
  Case c = surfaceDropCase(SurfaceTensionModel::PairwiseCosine, dimension, dx);
  c.physics.calibration_file = "calibration/pairwise-cosine.toml";
  const CalibrationRelation rel = findRelation(c, calibrationPath(c));
  const double p0 = relationFit(rel).first;
  const double strength = s.target_sigma / rel.sigmaPerStrengthAt(dx);
  LaplaceSurveyPoint p;
  p.drop = measureStaticDrop(c, radius, strength, s);
  p.dp = p.drop.pressure - p0 * strength / rel.strength;
  p.want = (dimension - 1) * s.target_sigma / p.drop.radius;
  p.error = (p.dp - p.want) / p.want;
  std::printf(
      "dx = %.2f um: R = %.2f um, p_in - p0 = %.0f Pa vs %s/R = %.0f Pa, %+.1f %% (+- %.1f %% between "
      "realisations), %ld steps\n",
      dx * 1e6, p.drop.radius * 1e6, p.dp, dimension == 3 ? "2 sigma" : "sigma", p.want, 100 * p.error,
      100 * p.drop.error / p.want, p.drop.steps);
  std::fflush(stdout);
  return p;
}

}  // namespace splat::thermal
