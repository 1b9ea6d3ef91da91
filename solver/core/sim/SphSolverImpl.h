#pragma once
// Definitions of SphSolver<D, K>; included only by the files that instantiate it.
#include <algorithm>
#include <cmath>
#include <limits>

#include "common/Error.h"
#include "particles/Axes.h"
#include "physics/ContinuityDensity.h"
#include "physics/DensitySummation.h"
#include "physics/ModelFactory.h"
#include "physics/MomentumEquation.h"
#include "physics/SubstrateRepulsion.h"
#include "physics/ViscousStress.h"
#include "physics/WallExtrapolation.h"
#include "sim/SphSolver.h"

namespace splat {

template <int D, class K>
SphSolver<D, K>::SphSolver(const Case& c)
    : case_(c), kernel_(c.smoothingLength()), eos_(c.material.density, 1.0, 7.0, 0.0),
      search_(kernel_.support()), control_(c.time) {
  const K& k = kernel_;
  setUp(buildScene<D>(c, [k](double r) { return k.W(r); }, kernel_.support()));
}

template <int D, class K>
SphSolver<D, K>::SphSolver(const Case& c, Scene<D> scene, const std::function<void(CellGrid<D>&)>& configure)
    : case_(c), kernel_(c.smoothingLength()), eos_(c.material.density, 1.0, 7.0, 0.0),
      search_(kernel_.support()), control_(c.time) {
  if (configure) configure(search_.grid());
  setUp(std::move(scene));
}

template <int D, class K>
void SphSolver<D, K>::setUp(Scene<D> scene) {
  const Case& c = case_;
  if (c.dimension != D)
    throw CaseError(c.source_file, 0, "dimension", "solver built for dimension " + std::to_string(D));
  ps_ = std::move(scene.particles);
  if (ps_.fluidCount() == 0) throw CaseError(c.source_file, 0, "droplet.enabled", "the scene has no fluid particles");
  double zlo = 1e300, zhi = -1e300;
  for (std::size_t i = 0; i < ps_.fluidCount(); ++i) {
    zlo = std::min(zlo, ps_.x[i][D - 1]);
    zhi = std::max(zhi, ps_.x[i][D - 1]);
  }
  const double c0 = resolveSoundSpeed(c, scene.max_speed, zhi - zlo + c.numerics.spacing);
  eos_ = TaitEos(c.material.density, c0, c.numerics.eos_gamma, c.numerics.background_pressure);
  hs_.density = c.numerics.density;
  hs_.viscosity = c.numerics.viscosity;
  hs_.no_slip = c.substrate.condition == WallCondition::NoSlip;
  hs_.delta = c.numerics.density == DensityModel::Continuity ? c.numerics.density_diffusion : 0.0;
  hs_.av_alpha = c.numerics.artificial_viscosity_alpha;
  hs_.av_beta = c.numerics.artificial_viscosity_beta;
  hs_.artificial_stress = c.numerics.artificial_stress;
  hs_.dx = c.numerics.spacing;
  hs_.gravity = toInternal<D>(c.physics.gravity);
  for (std::size_t w = ps_.fluidCount(); w < ps_.size(); ++w)
    if (ps_.vwall[w].squaredNorm() > 0) moving_walls_ = true;
  slab_ = scene.slab;
  // Tension limit p >= -p_cav (cavitation): continuity density is floored at the EOS inverse of -p_cav.
  if (c.numerics.cavitation_pressure > 0.0) rho_cavitation_ = eos_.density(-c.numerics.cavitation_pressure);
  if (hs_.density == DensityModel::Continuity) applyCavitationFloor();
  for (std::size_t i = 0; i < ps_.fluidCount(); ++i) ps_.p[i] = eos_.pressure(ps_.rho[i]);
  initialiseThermalFields(scene.temperature);
  models_ = makeModels<D, K>(c);
  {
    Context ctx = context(0.0);
    for (auto& m : models_) m->initialise(ctx);
    for (auto& m : models_) search_.setWallWallPairs(search_.wallWallPairs() || m->needsWallWallPairs());
  }
  evaluate();
  updateContinuityRates();
}

template <int D, class K>
void SphSolver<D, K>::updateContinuityRates() {
  if (hs_.density != DensityModel::Continuity) return;
  continuityRates(ps_, search_, kernel_, eos_, hs_, drho_acc_, drho_diff_);
}

template <int D, class K>
void SphSolver<D, K>::applyCavitationFloor() {
  if (rho_cavitation_ <= 0.0) return;
  const long nf = static_cast<long>(ps_.fluidCount());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < nf; ++i) ps_.rho[i] = std::max(ps_.rho[i], rho_cavitation_);
}

template <int D, class K>
void SphSolver<D, K>::initialiseThermalFields(const std::vector<double>& temperature) {
  // Honest constant values until a heat/phase model makes them live: the consistent enthalpy
  // u = c_s T (T < T_m), c_s T_m + L + c_l (T - T_m) (T >= T_m); walls: substrate c_p T.
  const Material& mat = case_.material;
  const int fT = ps_.addField("Temperature");
  const int fU = ps_.addField("InternalEnergy");
  const int fF = ps_.addField("LiquidFraction");
  const int fP = ps_.addField("Phase", 0.0, 1, ArrayType::Int32);
  for (std::size_t i = 0; i < ps_.size(); ++i) {
    const double T = i < temperature.size() ? temperature[i] : 0.0;
    ps_.fields.values(fT)[i] = T;
    if (i >= ps_.fluidCount()) {
      ps_.fields.values(fU)[i] = case_.substrate.specific_heat * T;
      ps_.fields.values(fF)[i] = 0.0;
      ps_.fields.values(fP)[i] = 0.0;
      continue;
    }
    const double Tm = mat.melting_temperature;
    const bool liquid = T >= Tm;
    ps_.fields.values(fU)[i] = liquid ? mat.specific_heat_solid * Tm + mat.latent_heat +
                                           mat.specific_heat_liquid * (T - Tm)
                                      : mat.specific_heat_solid * T;
    ps_.fields.values(fF)[i] = liquid ? 1.0 : 0.0;
    ps_.fields.values(fP)[i] = liquid ? 2.0 : 0.0;
  }
}

template <int D, class K>
typename SphSolver<D, K>::Context SphSolver<D, K>::context(double dt) {
  return Context{ps_, search_, kernel_, eos_, case_, time_, dt, steps_};
}

template <int D, class K>
void SphSolver<D, K>::evaluate(double continuity_half_dt) {
  // Blow-up checks before the search (an escaped particle would make the cell grid absurd).
  StabilityGuard::checkKinematics(ps_, eos_.soundSpeed(), slab_, steps_);
  search_.update(ps_);
  const long nf = static_cast<long>(ps_.fluidCount());
  const bool summation = hs_.density == DensityModel::Summation;
  if (summation) summationDensity(ps_, search_, kernel_);
  if (!summation && continuity_half_dt > 0.0) {
    completeContinuityDensity(ps_, search_, kernel_, continuity_half_dt);
    applyCavitationFloor();
  }
  // Free-surface clamp (summation only): within a support of a free surface Eq. 1 misses the empty
  // side and gives rho < rho0 with no compression; the Tait EOS would turn that geometric deficit
  // into a tension of up to -B = -rho0 c0^2/7 that makes a drop at rest explode (measured: a 2D drop
  // at c0 = 20 m/s flew apart at 4 m/s) and pulls it into walls. The EOS sees max(rho, rho0).
  const double rho0 = eos_.rho0();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < nf; ++i) ps_.p[i] = eos_.pressure(summation ? std::max(ps_.rho[i], rho0) : ps_.rho[i]);
  // (With continuity the cavitation floor on rho already gives p >= -p_cav; with summation the clamp
  // above gives p >= p_b, so numerics.cavitation_pressure changes nothing there.)
  Context ctx = context(last_dt_);
  for (auto& m : models_) m->beforeForces(ctx);
  extrapolateToWalls(ps_, search_, kernel_, eos_, hs_);
  if (hs_.viscosity == ViscosityModel::NewtonianStress) viscousStress(ps_, search_, kernel_, tau_);
  momentumEquation(ps_, search_, kernel_, eos_, hs_, tau_, pr2_);
  substrateRepulsion(ps_, slab_, hs_.dx, eos_.soundSpeed());
  for (auto& m : models_) m->addForces(ctx);
  pair_evaluations_ += search_.pairCount(0, nf);
  // Maxima for the next dt and a blow-up check.
  double vmax2 = 0.0, amax2 = 0.0, mumax = 0.0;
#pragma omp parallel for schedule(static) reduction(max : vmax2, amax2, mumax)
  for (long i = 0; i < nf; ++i) {
    vmax2 = std::max(vmax2, ps_.v[i].squaredNorm());
    amax2 = std::max(amax2, ps_.a[i].squaredNorm());
    mumax = std::max(mumax, ps_.mu[i]);
  }
  max_speed_ = std::sqrt(vmax2);
  max_accel_ = std::sqrt(amax2);
  max_nu_ = hs_.viscosity == ViscosityModel::None ? 0.0 : mumax / eos_.rho0();
  StabilityGuard::checkFields(ps_, steps_);
}

template <int D, class K>
std::pair<double, std::string> SphSolver<D, K>::nextDt() const {
  DtInputs in;
  in.h = kernel_.h();
  in.sound_speed = eos_.soundSpeed();
  in.max_speed = max_speed_;
  in.max_acceleration = max_accel_;
  in.max_kinematic_viscosity = max_nu_;
  auto limits = control_.coreLimits(in);
  Context ctx{const_cast<ParticleSet<D>&>(ps_), search_, kernel_, eos_, case_, time_, 0.0, steps_};
  for (const auto& m : models_)
    if (m->hydrodynamicsStopped(ctx)) limits.clear();  // nothing moves: only model limits remain
  for (const auto& m : models_) {
    const DtLimit l = m->dtLimit(ctx);
    limits.emplace_back(l.name, l.dt);
  }
  return control_.choose(limits);
}

template <int D, class K>
void SphSolver<D, K>::kick(double dt_half) {
  const long nf = static_cast<long>(ps_.fluidCount());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < nf; ++i)
    if (!ps_.frozen[i]) ps_.v[i] += dt_half * ps_.a[i];
}

template <int D, class K>
void SphSolver<D, K>::step() {
  auto [dt, governing] = nextDt();
  const double remaining = step_limit_ - time_;
  if (remaining > 0 && remaining < dt * (1.0 + 1e-9)) dt = remaining;
  else if (remaining > 0 && remaining < 2.0 * dt) dt = 0.5 * remaining;  // no sliver step before an output
  const long nf = static_cast<long>(ps_.fluidCount());
  const long n = static_cast<long>(ps_.size());
  const int interval = case_.numerics.reorder_interval;
  const bool continuity = hs_.density == DensityModel::Continuity;
  if (interval > 0 && steps_ > 0 && steps_ % interval == 0) {
    const auto& order = search_.cellOrder();
    ps_.permute(order);
    if (continuity)
      for (auto* a : {&drho_acc_, &drho_diff_}) {
        std::vector<double> out(a->size());
        for (std::size_t k = 0; k < out.size(); ++k) out[k] = (*a)[order[k]];  // fluid first in the order
        a->swap(out);
      }
  }

  Context ctx = context(dt);
  kick(0.5 * dt);
  for (auto& m : models_) m->kick(ctx, 0.5 * dt);
  // Continuity (ContinuityDensity.h): first half of the trapezoid at x_n with v_{n+1/2}
  // (= drho_n - Delta_n + dt/2 R(x_n, a_n)) and the whole delta-SPH step; completed in evaluate().
  if (continuity) {
#pragma omp parallel for schedule(static)
    for (long i = 0; i < nf; ++i)
      ps_.rho[i] += 0.5 * dt * (ps_.drho[i] + drho_diff_[i] + 0.5 * dt * drho_acc_[i]);
  }
  // Drift.
  const auto& grid = search_.grid();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < nf; ++i) {
    if (ps_.frozen[i]) continue;
    ps_.x[i] += dt * ps_.v[i];
    if (grid.anyPeriodic()) grid.wrap(ps_.x[i]);
  }
  if (moving_walls_)
    for (long w = nf; w < n; ++w) {
      ps_.x[w] += dt * ps_.vwall[w];
      if (grid.anyPeriodic()) grid.wrap(ps_.x[w]);
    }
  time_ += dt;
  last_dt_ = dt;
  ++steps_;
  evaluate(continuity ? 0.5 * dt : 0.0);
  kick(0.5 * dt);
  Context ctx2 = context(dt);
  for (auto& m : models_) m->kick(ctx2, 0.5 * dt);
  updateContinuityRates();  // at x_{n+1}, v_{n+1}, a_{n+1} for the next step
  control_.record(dt, governing);
}

template <int D, class K>
bool SphSolver<D, K>::finished() const {
  Context ctx{const_cast<ParticleSet<D>&>(ps_), search_, kernel_, eos_, case_, time_, last_dt_, steps_};
  for (const auto& m : models_)
    if (m->finished(ctx)) return true;
  return false;
}

}  // namespace splat
