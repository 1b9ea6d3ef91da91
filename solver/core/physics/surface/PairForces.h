#pragma once
// Pair formulas of the surface-tension models, on plain numbers (tested on hand-built pairs).
//
// Tartakovsky & Meakin (2005) pairwise force: F_ij = s cos(3 pi r / (2 R)) x_ij/r for r < R
// (repulsive below R/3, attractive between R/3 and R); R = physics.lj_cutoff_ratio x h, at most the
// kernel support. Continuum estimate of the surface tension it produces, for number density n:
//   2D: sigma = -n^2 int_0^R phi(r) r^2 dr,   3D: sigma = -(pi/2) n^2 int_0^R phi(r) r^3 dr,
// phi(r) = int_r^R F dr' (half the interaction energy of two half-spaces, per area, pair-correlation 1).
//
// The study's Lennard-Jones potential, Eq. 4: phi(r) = 4 eps [(s_r/r)^12 - (s_r/r)^6].
#include <cmath>

#include "kernel/KernelConstants.h"

namespace splat {

/// The per-particle field of the pairwise-cosine model's virial pressure correction, Pa
/// (PairwiseCosine.h): the mechanical pressure is the EOS pressure plus it.
inline constexpr const char* kPairVirialPressureField = "PairVirialPressure";

/// Signed magnitude of the pairwise-cosine force per unit strength (positive: repulsive).
inline double cosinePairForce(double r, double range) {
  return r < range ? std::cos(1.5 * kPi * r / range) : 0.0;
}
/// Its potential per unit strength, phi(r) = int_r^R cos(3 pi r'/2R) dr' = (2R/3pi)(-1 - sin(3 pi r/2R)).
inline double cosinePairPotential(double r, double range) {
  if (r >= range) return 0.0;
  return 2.0 * range / (3.0 * kPi) * (-1.0 - std::sin(1.5 * kPi * r / range));
}

/// The continuum estimate of sigma per unit strength s for spacing dx (see above).
inline double cosineContinuumSigma(int dimension, double range, double dx) {
  const int n = 2000;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double r = (k + 0.5) * range / n;
    const double phi = cosinePairPotential(r, range);
    sum += phi * (dimension == 2 ? r * r : r * r * r);
  }
  sum *= range / n;
  const double n_density = 1.0 / std::pow(dx, dimension);
  return dimension == 2 ? -n_density * n_density * sum : -0.5 * kPi * n_density * n_density * sum;
}

/// Eq. 4.
inline double ljPotential(double r, double sigma_r, double epsilon) {
  const double s = sigma_r / r;
  const double s6 = s * s * s * s * s * s;
  return 4.0 * epsilon * (s6 * s6 - s6);
}

}  // namespace splat
