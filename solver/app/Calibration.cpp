#include "Calibration.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <ostream>
#include <random>
#include <stdexcept>
#include <string>

#include "common/Error.h"
#include "kernel/KernelConstants.h"
#include "physics/surface/PairForces.h"
#include "physics/surface/SurfaceStrength.h"
#include "sim/Simulation.h"

namespace splat {

namespace {

SurfaceTensionModel modelOf(const Case& c) {
  return c.physics.surface_tension == SurfaceTensionModel::None ? SurfaceTensionModel::PairwiseCosine
                                                                : c.physics.surface_tension;
}

/// A drop of radius R at rest, alone (no substrate, no heat), with pair strength s given directly.
Case dropCase(const Case& base, double radius, double strength, const CalibrationSettings& s) {
  Case c = base;
  c.name = base.name + "-calibration";
  c.droplet.enabled = true;
  c.droplet.shape = DropletShape::Auto;
  c.droplet.diameter = 2.0 * radius;
  c.droplet.speed = 0.0;
  c.droplet.impact_angle = 0.0;
  c.fluid_boxes.clear();
  c.wall_boxes.clear();
  c.substrate.enabled = false;
  c.numerics.sound_speed = s.sound_speed;
  c.physics.gravity = {0, 0, 0};
  c.physics.heat = HeatModel::None;
  c.physics.phase = PhaseModelType::None;
  c.physics.solid_is_wall = false;
  c.physics.stop_when_solid = false;
  c.physics.freeze_quiescent = false;
  c.physics.surface_tension = modelOf(base);
  c.physics.lj_epsilon_source = LjEpsilonSource::Direct;
  c.physics.lj_epsilon = strength;
  if (c.physics.surface_tension == SurfaceTensionModel::Csf) c.material.surface_tension = strength;  // C = 1
  c.physics.calibration_file.clear();
  c.time.mode = TimeStepMode::Adaptive;
  c.time.end = 1.0;
  c.time.max_steps = 0;
  c.time.max_dt = 0.0;
  return c;
}

// Positions are in frame axes (Simulation::fluidSample): z is vertical, and 2D runs have y = 0.

/// Centre of mass of the fluid particles (plain array: Eigen temporaries here trip GCC 12's
/// -Wmaybe-uninitialized).
std::array<double, 3> centroid(const FluidSample& s) {
  std::array<double, 3> c{0, 0, 0};
  for (std::size_t i = 0; i < s.size(); ++i)
    for (int a = 0; a < 3; ++a) c[a] += s.positions[3 * i + a];
  for (auto& v : c) v /= static_cast<double>(s.size());
  return c;
}

/// Offset of particle i from the point c.
std::array<double, 3> offset(const FluidSample& s, std::size_t i, const std::array<double, 3>& c) {
  std::array<double, 3> d{0, 0, 0};
  for (int a = 0; a < 3; ++a) d[a] = s.positions[3 * i + a] - c[a];
  return d;
}
inline double norm(const std::array<double, 3>& d) {
  return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

/// Radius of the disk/sphere with the fluid's particle volume N V, V = dx^D on the square lattice,
/// (sqrt 3/2) dx^2 hexagonal (2D), dx^3/sqrt 2 face-centred cubic (3D), as SceneBuilder places them.
double equivalentRadius(int D, std::size_t n, double dx, Lattice lattice) {
  const double V =
      std::pow(dx, D) *
      (lattice == Lattice::Square ? 1.0 : (D == 2 ? std::sqrt(3.0) / 2.0 : 1.0 / std::sqrt(2.0)));
  const double vol = static_cast<double>(n) * V;
  return D == 2 ? std::sqrt(vol / kPi) : std::cbrt(3.0 * vol / (4.0 * kPi));
}

double capillaryTime(const Case& c, double radius, double sigma) {
  return std::sqrt(c.material.density * radius * radius * radius / sigma);
}

void advance(Simulation& sim, double t) {
  sim.setStepLimit(t);
  while (sim.time() < t * (1 - 1e-12)) {
    sim.step();
    if (!std::isfinite(sim.lastDt()) || !(sim.lastDt() > 0))
      throw std::runtime_error("calibration run went unstable at t = " + std::to_string(sim.time()));
  }
}

/// Fixed-seed random velocities of amplitude a per component (frame axes; 2D: y = 0), portable
/// (std::mt19937 is specified bit for bit; the distributions are not).
std::vector<double> randomVelocities(std::size_t n, int dimension, double a, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<double> v(3 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      if (dimension == 2 && k == 1) continue;
      v[3 * i + k] = a * (2.0 * static_cast<double>(rng()) / 4294967295.0 - 1.0);  // uniform in [-a, a]
    }
  return v;
}

/// One static drop: the time-averaged interior mechanical pressure (and its EOS part) of realisation k.
LaplaceSample staticDropRun(const Case& c, double tc, const CalibrationSettings& s, int k) {
  LaplaceSample out;
  const std::unique_ptr<Simulation> sim = makeSimulation(c);
  const std::size_t n_fluid = sim->fluidSample().size();
  out.radius = equivalentRadius(c.dimension, n_fluid, c.numerics.spacing, c.droplet.lattice);
  if (k > 0)
    sim->setFluidMotion(
        randomVelocities(n_fluid, c.dimension, s.perturbation * s.sound_speed, static_cast<unsigned>(k)),
        c.material.viscosity);
  advance(*sim, s.settle_times * tc);
  const double t_end = (s.settle_times + s.average_times) * tc;
  double sw = 0, sp = 0, sp2 = 0, se = 0;
  // Mechanical pressure = EOS pressure + the pairwise-cosine force's own virial (its field
  // PairVirialPressure, PairwiseCosine.h): the lattice pressure the pair force induces in the EOS
  // is cancelled by its virial, and what remains is the capillary jump. CSF and LJ: EOS pressure.
  const bool cosine = modelOf(c) == SurfaceTensionModel::PairwiseCosine;
  std::vector<std::string> fields{"Pressure"};
  if (cosine) fields.push_back(kPairVirialPressureField);
  while (sim->time() < t_end * (1 - 1e-12)) {
    sim->setStepLimit(t_end);
    sim->step();
    const FluidSample fs = sim->fluidSample(fields);
    const std::vector<double>& eos = fs.fields[0];
    const auto ctr = centroid(fs);
    double p = 0, pe = 0;
    long n = 0;
    for (std::size_t i = 0; i < fs.size(); ++i)
      if (norm(offset(fs, i, ctr)) < 0.5 * out.radius) {
        p += eos[i] + (cosine ? fs.fields[1][i] : 0.0);
        pe += eos[i];
        ++n;
      }
    if (n == 0) continue;
    p /= static_cast<double>(n);
    if (!std::isfinite(p)) throw std::runtime_error("calibration drop went unstable");
    const double w = sim->lastDt();
    sw += w;
    sp += w * p;
    sp2 += w * p * p;
    se += w * pe / static_cast<double>(n);
  }
  out.pressure = sp / sw;
  out.spread = std::sqrt(std::max(0.0, sp2 / sw - out.pressure * out.pressure));
  out.eos_pressure = se / sw;
  out.steps = sim->stepCount();
  return out;
}

}  // namespace

double rayleighOmega(int dimension, int n, double sigma, double rho, double radius) {
  const double k = dimension == 2 ? n * (n * n - 1.0) : n * (n - 1.0) * (n + 2.0);
  return std::sqrt(k * sigma / (rho * radius * radius * radius));
}

LaplaceSample measureStaticDrop(const Case& base, double radius, double strength,
                                const CalibrationSettings& s) {
  Case c = dropCase(base, radius, strength, s);
  c.material.viscosity *= s.settle_viscosity_factor;
  const double tc = capillaryTime(c, radius, std::max(estimatedSigma(c, strength), 1e-6));
  const int runs = std::max(1, s.realisations);
  LaplaceSample out;
  double sum = 0, sum2 = 0, eos = 0;
  long steps = 0;
  for (int k = 0; k < runs; ++k) {
    const LaplaceSample r = staticDropRun(c, tc, s, k);
    if (k == 0) out = r;
    out.realisation_pressures.push_back(r.pressure);
    sum += r.pressure;
    sum2 += r.pressure * r.pressure;
    eos += r.eos_pressure;
    steps += r.steps;
  }
  if (runs > 1) {
    const double m = sum / runs;
    out.pressure = m;
    out.eos_pressure = eos / runs;
    out.error = std::sqrt(std::max(0.0, (sum2 - runs * m * m) / (runs - 1)) / runs);
  }
  out.steps = steps;
  return out;
}

ModeTwoResult measureModeTwo(const Case& base, double radius, double strength, const CalibrationSettings& s,
                             std::ostream* log) {
  Case c = dropCase(base, radius, strength, s);
  const double sigma = s.target_sigma > 0 ? s.target_sigma : estimatedSigma(c, strength);
  const double mu = c.material.viscosity;
  c.material.viscosity *= s.settle_viscosity_factor;  // settle the lattice first (its own modes)
  ModeTwoResult out;
  const std::unique_ptr<Simulation> sim = makeSimulation(c);
  const int D = c.dimension;
  const double R = equivalentRadius(D, sim->fluidSample().size(), c.numerics.spacing, c.droplet.lattice);
  const double omega = rayleighOmega(D, 2, sigma, c.material.density, R);
  const double T = 2 * kPi / omega;
  out.radius = R;
  out.rayleigh_period = T;
  advance(*sim, s.settle_times * capillaryTime(c, R, sigma));
  const double t0 = sim->time();
  const double A = s.amplitude * omega;  // surface speed eps R omega of the mode
  {
    const FluidSample fs = sim->fluidSample();
    const auto ctr = centroid(fs);
    // Mode-2 potential flow on the settled drop, real viscosity from here on:
    // 2D v = A (x, -z); 3D v = A (-x/2, -y/2, z) (radial surface speed A R P2(cos theta)).
    std::vector<double> v(3 * fs.size(), 0.0);
    for (std::size_t i = 0; i < fs.size(); ++i) {
      const auto d = offset(fs, i, ctr);
      double* vi = &v[3 * i];
      if (D == 2) {
        vi[0] = A * d[0];
      } else {
        for (int a = 0; a < 2; ++a) vi[a] = -0.5 * A * d[a];
      }
      vi[2] = (D == 2 ? -A : A) * d[2];
    }
    sim->setFluidMotion(v, mu);
  }
  // Q = <x^2 - z^2> (2D), <z^2 - (x^2 + y^2)/2> (3D): starts at its equilibrium value with the
  // largest rate, so its crossings of Q(t0) are half a period apart.
  auto moment = [&] {
    const FluidSample fs = sim->fluidSample();
    const auto cc = centroid(fs);
    double q = 0;
    for (std::size_t i = 0; i < fs.size(); ++i) {
      const auto d = offset(fs, i, cc);
      double lat = 0;
      for (int a = 0; a < D - 1; ++a) lat += d[a] * d[a];
      q += D == 2 ? lat - d[2] * d[2] : d[2] * d[2] - 0.5 * lat;
    }
    return q / static_cast<double>(fs.size());
  };
  const double q0 = moment();
  std::vector<double> ts{t0}, qs{0.0};
  const int samples = static_cast<int>(std::lround(150 * s.oscillation_periods));  // 240 at 1.6 periods
  for (int k = 1; k <= samples; ++k) {
    advance(*sim, t0 + k * s.oscillation_periods * T / samples);
    ts.push_back(sim->time());
    qs.push_back(moment() - q0);
  }
  // Crossings with hysteresis: the lattice adds a small fast ringing that crosses zero several
  // times near each true crossing; a crossing counts once |Q| has passed 30 % of its largest
  // excursion on the other side, and its time is the last zero crossing before that.
  double amp = 0;
  for (double q : qs) amp = std::max(amp, std::abs(q));
  std::vector<double> cross;
  int state = 0;
  double last_zero = t0;
  for (std::size_t k = 1; k < qs.size(); ++k) {
    if (qs[k - 1] * qs[k] < 0) last_zero = ts[k - 1] + (ts[k] - ts[k - 1]) * qs[k - 1] / (qs[k - 1] - qs[k]);
    const int now = qs[k] > 0.3 * amp ? 1 : (qs[k] < -0.3 * amp ? -1 : 0);
    if (now != 0 && now != state) {
      if (state != 0) cross.push_back(last_zero);
      state = now;
    }
  }
  if (log) {
    *log << "  mode 2: R = " << R * 1e6 << " um, Rayleigh period " << T * 1e6 << " us, crossings at";
    for (double e : cross) *log << " " << (e - t0) * 1e6;
    *log << " us after the kick\n";
  }
  // The crossings at T/2, T, 3T/2 (the first one is t0 itself and is not recorded).
  if (cross.size() >= 2)
    out.period = 2.0 * (cross.back() - cross.front()) / static_cast<double>(cross.size() - 1);
  else if (cross.size() == 1)
    out.period = 2.0 * (cross.front() - t0);
  return out;
}

double measureContactAngle(const Case& base, double radius, double strength, const CalibrationSettings& s) {
  Case c = dropCase(base, radius, strength, s);
  c.substrate.enabled = true;
  c.substrate.adhesion = base.substrate.adhesion;
  c.substrate.thermal = SubstrateThermal::Isothermal;
  c.substrate.length = 8.0 * radius;
  c.substrate.width = 8.0 * radius;
  c.droplet.gap = 0.5 * c.numerics.spacing;
  c.material.viscosity *= s.settle_viscosity_factor;
  const double tc = capillaryTime(c, radius, std::max(estimatedSigma(c, strength), 1e-6));
  double angle = -1.0;
  const std::unique_ptr<Simulation> sim = makeSimulation(c);
  const int D = c.dimension;
  const double dx = c.numerics.spacing;
  const double t_end = (s.settle_times + s.average_times) * tc;
  advance(*sim, s.settle_times * tc);
  double sum = 0;
  int n = 0;
  for (int k = 1; k <= 10; ++k) {
    advance(*sim, s.settle_times * tc + k * (t_end - s.settle_times * tc) / 10);
    const FluidSample fs = sim->fluidSample();
    const auto ctr = centroid(fs);
    double top = -1e300, base_r = 0;
    for (std::size_t i = 0; i < fs.size(); ++i) {
      const double* x = &fs.positions[3 * i];
      top = std::max(top, x[2]);
      if (x[2] < dx) {
        double r2 = 0;
        for (int a = 0; a < D - 1; ++a) r2 += (x[a] - ctr[a]) * (x[a] - ctr[a]);
        base_r = std::max(base_r, std::sqrt(r2));
      }
    }
    const double H = top + 0.5 * dx, b = base_r + 0.5 * dx;
    if (base_r > 0) {
      sum += 2.0 * std::atan(H / b) * 180.0 / kPi;
      ++n;
    }
  }
  if (n) angle = sum / n;
  return angle;
}

CalibrationResult calibrateSurfaceTension(const Case& base, const CalibrationSettings& settings,
                                          std::ostream& log) {
  CalibrationSettings s = settings;
  const int D = base.dimension;
  const double dx = base.numerics.spacing;
  if (s.radii_dx.empty())
    s.radii_dx = D == 2 ? std::vector<double>{8, 11, 15} : std::vector<double>{5, 6.5, 8};
  if (!(s.target_sigma > 0)) s.target_sigma = base.material.surface_tension;
  if (!(s.target_sigma > 0))
    throw CaseError(base.source_file, 0, "material.surface_tension", "calibration needs a target sigma > 0");
  const SurfaceTensionModel model = modelOf(base);
  Case probe = base;
  probe.physics.surface_tension = model;
  const double trial = s.target_sigma / estimatedSigma(probe, 1.0);
  const double k = D == 2 ? 1.0 : 2.0;

  CalibrationResult res;
  auto& r = res.relation;
  r.model = surfaceModelKey(model);
  r.dimension = D;
  r.kernel = kernelKey(base.numerics.kernel);
  r.smoothing_ratio = base.numerics.smoothing_ratio;
  r.cutoff_ratio = base.physics.lj_cutoff_ratio;
  r.sigma_ratio = base.physics.lj_sigma_ratio;
  r.spacing = dx;
  r.spacing_exponent = strengthSpacingExponent(model, D);
  r.strength = trial;
  log << "calibrating " << r.model << " in " << D << "D, kernel " << r.kernel << ", h/dx "
      << r.smoothing_ratio << ", cut-off " << r.cutoff_ratio << " h, dx " << dx * 1e6 << " um, c0 "
      << s.sound_speed << " m/s, trial strength " << trial << "\n";

  // 1. Laplace pressure at the trial strength; least squares p = p0 + b/R.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (double rdx : s.radii_dx) {
    const LaplaceSample smp = measureStaticDrop(probe, rdx * dx, trial, s);
    res.laplace.push_back(smp);
    r.radii.push_back(smp.radius);
    r.pressures.push_back(smp.pressure);
    const double x = 1.0 / smp.radius;
    sx += x, sy += smp.pressure, sxx += x * x, sxy += x * smp.pressure;
    log << "  static drop R = " << smp.radius * 1e6 << " um: interior p = " << smp.pressure << " Pa (+- "
        << smp.spread << ")";
    if (smp.realisation_pressures.size() > 1)
      log << ", standard error " << smp.error << " Pa over " << smp.realisation_pressures.size()
          << " realisations";
    log << std::endl;
  }
  const double n = static_cast<double>(res.laplace.size());
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  res.p0 = (sy - slope * sx) / n;
  const double sigma_trial = slope / k;
  if (!(sigma_trial > 0))
    throw std::runtime_error("calibration: the interior pressure does not fall with the radius (slope " +
                             std::to_string(slope) + " Pa m)");
  r.sigma_per_strength = sigma_trial / trial;
  double worst = 0;
  for (const auto& smp : res.laplace) {
    const double want = k * sigma_trial / smp.radius;
    worst = std::max(worst, std::abs(smp.pressure - res.p0 - want) / want);
  }
  log << "  fit: p0 = " << res.p0 << " Pa, sigma = " << sigma_trial << " N/m at strength " << trial
      << " -> C = sigma/strength = " << r.sigma_per_strength << " (continuum estimate "
      << estimatedSigma(probe, 1.0) << "), worst fit residual " << 100 * worst << " %\n";

  // Check at the target sigma and a radius between the fitted ones.
  const double s_target = s.target_sigma / r.sigma_per_strength;
  const double r_check = 0.5 * (s.radii_dx.front() + s.radii_dx[1]) * dx;
  const LaplaceSample chk = measureStaticDrop(probe, r_check, s_target, s);
  const double want = k * s.target_sigma / chk.radius;
  const double chk_err = std::abs(chk.pressure - res.p0 * s_target / trial - want) / want;
  log << "  check at sigma = " << s.target_sigma << " N/m (strength " << s_target
      << "), R = " << chk.radius * 1e6 << " um: p - p0 = " << chk.pressure - res.p0 * s_target / trial
      << " Pa vs " << (D == 2 ? "sigma/R" : "2 sigma/R") << " = " << want << " Pa (" << 100 * chk_err
      << " %)\n";
  r.laplace_rel_error = std::max(worst, chk_err);

  // 2. Mode-2 period at the target sigma.
  if (s.oscillation) {
    const double R = (s.oscillation_radius_dx > 0 ? s.oscillation_radius_dx : s.radii_dx.back()) * dx;
    const ModeTwoResult m2 = measureModeTwo(probe, R, s_target, s, &log);
    res.period = m2.period;
    res.rayleigh_period = m2.rayleigh_period;
    if (res.period > 0) r.period_rel_error = std::abs(res.period - res.rayleigh_period) / res.rayleigh_period;
    log << "  mode 2 period " << res.period * 1e6 << " us vs Rayleigh " << res.rayleigh_period * 1e6
        << " us (" << 100 * r.period_rel_error << " %)\n";
  }

  // 3. Static contact angle from the case's adhesion.
  if (s.contact_angle) {
    const double R = s.radii_dx.back() * dx;
    res.contact_angle_deg = measureContactAngle(probe, R, s_target, s);
    r.adhesion = base.substrate.adhesion;
    r.contact_angle_deg = res.contact_angle_deg;
    log << "  static contact angle at adhesion " << r.adhesion << ": " << res.contact_angle_deg << " deg\n";
  }
  return res;
}

}  // namespace splat
