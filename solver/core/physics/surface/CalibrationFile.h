#pragma once
// The epsilon <-> sigma relation written by `splatsph calibrate` (docs/physics-models.md) and read
// by the surface-tension models: for one model, dimension, kernel, h/dx, cut-off (and LJ sigma_r/dx),
// sigma = C strength at the calibrated spacing dx_c, and C scales as (dx_c/dx)^spacing_exponent at
// another spacing (dimensional analysis of the pair force: exponent D - 2 for the cosine force,
// D - 1 for the LJ energy).
#include <string>
#include <vector>

#include "case/Case.h"

namespace splat {

struct CalibrationRelation {
  std::string model;  ///< "pairwise_cosine" or "lennard_jones"
  int dimension = 2;
  std::string kernel;  ///< "cubic_spline", "wendland_c2", "wendland_c4"
  double smoothing_ratio = 1.0;
  double cutoff_ratio = 2.0;
  double sigma_ratio = 1.0;         ///< LJ sigma_r/dx
  double spacing = 0.0;             ///< dx_c, m
  double sigma_per_strength = 0.0;  ///< C: sigma / strength at dx_c
  double spacing_exponent = 0.0;
  // What was measured (for the record; not needed to apply the relation).
  double strength = 0.0;
  std::vector<double> radii, pressures;  ///< drop radius, m, and interior pressure, Pa
  double laplace_rel_error = 0.0;        ///< worst |dp - sigma k|/(sigma k) over the radii
  double period_rel_error = -1.0;        ///< mode-2 period vs Rayleigh (-1: not measured)
  double contact_angle_deg = -1.0;  ///< static contact angle at the calibrated adhesion (-1: not measured)
  double adhesion = 0.0;

  /// C at spacing dx.
  double sigmaPerStrengthAt(double dx) const;
};

/// The file's names of a kernel and a model: the case file's (kernelName(), surfaceTensionName()).
const char* kernelKey(KernelType k);
const char* surfaceModelKey(SurfaceTensionModel m);

/// Reads every relation of a calibration file; throws CaseError naming the file on bad input.
std::vector<CalibrationRelation> readCalibrationFile(const std::string& path);
/// Writes relations as TOML (one [[relation]] table each), with a header comment.
void writeCalibrationFile(const std::string& path, const std::vector<CalibrationRelation>& rel,
                          const std::string& header);
/// The relation of the file that matches the case (model, dimension, kernel, ratios), or throws
/// CaseError naming physics.calibration_file and what was looked for.
CalibrationRelation findRelation(const Case& c, const std::string& path);
/// physics.calibration_file resolved against the case file's folder ("" when unset).
std::string calibrationPath(const Case& c);

}  // namespace splat
