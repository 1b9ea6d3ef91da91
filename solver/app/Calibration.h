#pragma once
// `splatsph calibrate` (VTK-free): the strength <-> sigma relation of a pairwise surface-tension
// model at one resolution and kernel, from static drops (docs/physics-models.md, "Calibration").
// For the continuum surface force ("csf") the strength is sigma itself, so the same runs check it:
// C = sigma/strength should come out 1 (it needs no relation file).
//  1. Laplace: free drops of several radii R at rest with a trial strength s; the time-averaged
//     interior pressure follows p(R) = p0 + k sigma/R (k = 1 in 2D, 2 in 3D; p0 is the lattice
//     pressure the pair force adds everywhere), so a least-squares line in 1/R gives sigma = slope/k
//     and C = sigma/s (CalibrationFile.h).
//  2. Mode 2: a drop with the calibrated strength for the target sigma, started with the mode-2
//     potential flow; the period of its second moment (x^2 - z^2) against Rayleigh:
//     omega^2 = n(n^2 - 1) sigma/(rho R^3) (2D), n(n - 1)(n + 2) sigma/(rho R^3) (3D), n = 2.
//  3. Contact angle: a drop at rest on the substrate with substrate.adhesion; spherical cap
//     tan(theta/2) = height / base half-width.
// Each drop runs the real solver through the dimension-erased Simulation (makeSimulation) and reads
// the fluid through Simulation::fluidSample; the physics it needs (the pair virial, a model's
// a-priori sigma and spacing exponent) lives with the models (PairwiseCosine.h, SurfaceStrength.h).
#include <iosfwd>
#include <vector>

#include "case/Case.h"
#include "physics/surface/CalibrationFile.h"

namespace splat {

struct CalibrationSettings {
  std::vector<double> radii_dx;  ///< drop radii in spacings (empty: 8, 11, 15 in 2D; 5, 6.5, 8 in 3D)
  double target_sigma = 0.0;     ///< N/m (0: material.surface_tension)
  double sound_speed = 30.0;     ///< c0 of the static runs, m/s (20-60 m/s; docs/physics-models.md)
  double settle_viscosity_factor = 10.0;  ///< extra viscosity that damps the static drops' shape modes
  double settle_times = 2.0;              ///< capillary times sqrt(rho R^3/sigma) before averaging ...
  double average_times = 2.0;             ///< ... and averaged over
  /// Static drops: independent runs averaged (realisation 0 is the unperturbed lattice, k >= 1 start
  /// with fixed-seed random velocities of amplitude `perturbation` x c0 per component, seed k).
  int realisations = 1;
  double perturbation = 1e-4;
  double amplitude = 0.05;           ///< mode-2 deformation amplitude / R
  double oscillation_periods = 1.6;  ///< mode-2 run length after the kick, in Rayleigh periods
  double oscillation_radius_dx = 0;  ///< 0: the largest Laplace radius
  bool oscillation = true;
  bool contact_angle = true;
};

struct LaplaceSample {
  double radius = 0.0;    ///< m (equivalent radius from the particle volume)
  double pressure = 0.0;  ///< time-averaged interior (mechanical) pressure, mean over the realisations, Pa
  double spread = 0.0;    ///< its standard deviation over the window (realisation 0), Pa
  double error = 0.0;     ///< standard error of `pressure` over the realisations (0 for one), Pa
  double eos_pressure = 0.0;  ///< the EOS part of `pressure` (pairwise cosine: the rest is its virial), Pa
  std::vector<double> realisation_pressures;  ///< each realisation's time average, Pa
  long steps = 0;                             ///< steps of all realisations
};

struct CalibrationResult {
  CalibrationRelation relation;                ///< what the file holds
  std::vector<LaplaceSample> laplace;          ///< at the trial strength
  double p0 = 0.0;                             ///< intercept of the fit, Pa
  double period = 0.0, rayleigh_period = 0.0;  ///< mode 2, s
  double contact_angle_deg = -1.0;
};

/// The interior pressure of a free static drop of radius R (m) with pair strength s, time-averaged.
LaplaceSample measureStaticDrop(const Case& base, double radius, double strength,
                                const CalibrationSettings& s);
struct ModeTwoResult {
  double radius = 0.0;           ///< equivalent radius, m
  double period = 0.0;           ///< measured (0: fewer than two extrema), s
  double rayleigh_period = 0.0;  ///< 2 pi/omega at CalibrationSettings::target_sigma (else the estimate), s
};
/// Mode-2 oscillation of a free drop of radius R with pair strength s.
ModeTwoResult measureModeTwo(const Case& base, double radius, double strength, const CalibrationSettings& s,
                             std::ostream* log = nullptr);
/// Static contact angle (degrees) of a drop of radius R at rest on the substrate (substrate.adhesion).
double measureContactAngle(const Case& base, double radius, double strength, const CalibrationSettings& s);

/// The whole calibration for the case's model, dimension, kernel, h/dx, cut-off and spacing.
CalibrationResult calibrateSurfaceTension(const Case& base, const CalibrationSettings& s, std::ostream& log);

/// Rayleigh's mode-n angular frequency (rad/s) of a drop (2D cylinder or 3D sphere).
double rayleighOmega(int dimension, int n, double sigma, double rho, double radius);

}  // namespace splat
