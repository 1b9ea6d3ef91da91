#pragma once
// The strength of a pairwise surface-tension force (s of the cosine force, epsilon of LJ) for a case:
//  - physics.lj_epsilon_source = direct: physics.lj_epsilon as given (sigma follows from the
//    calibration when there is one, else from the continuum estimate, else unknown);
//  - calibrated: material.surface_tension / C, C from physics.calibration_file (CalibrationFile.h)
//    at the case's spacing, or, without a file, the model's continuum estimate where it has one.
// Also each model's a-priori sigma(strength) and the spacing scaling of its C (used by the calibration).
#include <cmath>
#include <string>

#include "case/Case.h"
#include "common/Error.h"
#include "kernel/KernelConstants.h"
#include "particles/ParticleSet.h"
#include "physics/surface/CalibrationFile.h"
#include "physics/surface/PairForces.h"

namespace splat {

struct SurfaceStrength {
  double strength = 0.0;  ///< s (N in 3D, N/m in 2D) or epsilon (J, J/m in 2D)
  double sigma = 0.0;     ///< the surface tension it gives, N/m (0: unknown)
  std::string source;     ///< "calibration file ...", "continuum estimate", "direct"
};

/// True when no fluid particle moves (the capillary limit is then moot).
template <int D>
bool allFluidFrozen(const ParticleSet<D>& ps) {
  for (std::size_t i = 0; i < ps.fluidCount(); ++i)
    if (!ps.frozen[i]) return false;
  return true;
}

/// The capillary time-step limit of every surface-tension model: dt <= C sqrt(rho0 h^3/(2 pi sigma)),
/// C = time.capillary_coefficient.
inline double capillaryDtLimit(double coefficient, double rho0, double h, double sigma) {
  return coefficient * std::sqrt(rho0 * h * h * h / (2.0 * kPi * sigma));
}

/// The surface tension (N/m) that `strength` gives before any calibration, by the case's model
/// (physics.surface_tension): pairwise cosine, its continuum estimate (PairForces.h); CSF, the
/// strength itself (it is sigma); Lennard-Jones, strength/dx^(D-1), a dimensional guess only (the
/// model has no continuum estimate: LennardJones.h). 0 without a model. For trial strengths and
/// capillary time scales, not for the force.
inline double estimatedSigma(const Case& c, double strength) {
  const double dx = c.numerics.spacing;
  switch (c.physics.surface_tension) {
    case SurfaceTensionModel::PairwiseCosine:
      return strength *
             cosineContinuumSigma(c.dimension, c.physics.lj_cutoff_ratio * c.smoothingLength(), dx);
    case SurfaceTensionModel::Csf:
      return strength;
    case SurfaceTensionModel::LennardJones:
      return strength / std::pow(dx, c.dimension - 1);
    case SurfaceTensionModel::None:
      break;
  }
  return 0.0;
}

/// The exponent of C = sigma/strength's scaling with the spacing, C(dx) = C(dx_c) (dx_c/dx)^e
/// (CalibrationFile.h), from dimensional analysis of the pair force: D - 2 for the cosine force
/// (a force), D - 1 for the LJ energy; 0 for CSF (its strength is sigma at every spacing).
inline double strengthSpacingExponent(SurfaceTensionModel m, int dimension) {
  switch (m) {
    case SurfaceTensionModel::PairwiseCosine:
      return dimension - 2.0;
    case SurfaceTensionModel::LennardJones:
      return dimension - 1.0;
    case SurfaceTensionModel::Csf:
    case SurfaceTensionModel::None:
      break;
  }
  return 0.0;
}

/// continuum_C: sigma per unit strength from theory (0 when the model has none).
inline SurfaceStrength resolveSurfaceStrength(const Case& c, double continuum_C) {
  const std::string path = calibrationPath(c);
  double C = continuum_C;
  std::string from = "continuum estimate";
  if (!path.empty()) {
    C = findRelation(c, path).sigmaPerStrengthAt(c.numerics.spacing);
    from = "calibration file " + path;
  }
  if (c.physics.lj_epsilon_source == LjEpsilonSource::Direct) {
    if (!(c.physics.lj_epsilon > 0))
      throw CaseError(c.source_file, 0, "physics.lj_epsilon",
                      "must be > 0 when lj_epsilon_source = \"direct\"");
    return {c.physics.lj_epsilon, C > 0 ? C * c.physics.lj_epsilon : 0.0, "direct"};
  }
  if (!(C > 0))
    throw CaseError(c.source_file, 0, "physics.calibration_file",
                    std::string("surface_tension = \"") + surfaceModelKey(c.physics.surface_tension) +
                        "\" needs a calibration file (splatsph calibrate) or lj_epsilon_source = \"direct\"");
  return {c.material.surface_tension / C, c.material.surface_tension, from};
}

}  // namespace splat
