#pragma once
// The hydrodynamic options of a case, resolved into the numbers the pair loops use.
#include "case/Case.h"
#include "particles/ParticleSet.h"

namespace splat {

template <int D>
struct HydroSettings {
  DensityModel density = DensityModel::Summation;
  ViscosityModel viscosity = ViscosityModel::NewtonianStress;
  bool no_slip = true;             ///< walls: no-slip (ghost velocity -v~) or free-slip (v~, no wall viscosity)
  double delta = 0.0;              ///< delta-SPH coefficient (continuity only)
  double av_alpha = 0.0, av_beta = 0.0;  ///< Monaghan artificial viscosity
  double artificial_stress = 0.0;  ///< epsilon of Monaghan (2000)
  double dx = 0.0;
  VecD<D> gravity = VecD<D>::Zero();  ///< internal axes
};

}  // namespace splat
