#pragma once
// The dimensionless groups of an impact, seed paper Eqs. 14-18 and 20.
// We and Re use the normal velocity V cos(theta), as the study does.
#include "case/Case.h"

namespace splat {

struct ImpactNumbers {
  double reynolds = 0;            ///< Re = rho d V cos(theta) / mu (Eq. 16)
  double weber = 0;               ///< We = rho d V^2 cos^2(theta) / sigma (Eq. 15)
  double ohnesorge = 0;           ///< Oh = mu / sqrt(rho sigma d)
  double sommerfeld = 0;          ///< K = We^1/2 Re^1/4 (Eq. 14)
  bool splash_predicted = false;  ///< K > 58 (Eq. 17)
  double critical_angle = 0;      ///< theta_c of Eq. 18, rad (0 when no angle splashes, pi/2 when all do)
  double stefan = 0;              ///< Ste = c_s (T_m - T_sub) / L
  double prandtl = 0;             ///< Pr = mu c_l / k_l
  double madejski_jones_flattening = 0;  ///< xi = 1.2941 Re^0.125 (Eq. 20, alpha = 0.125)
};

/// The groups from the case's own properties; never a hard-coded 44 degrees (docs/physics-models.md).
ImpactNumbers impactNumbers(const Case& c);

}  // namespace splat
