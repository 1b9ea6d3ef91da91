#pragma once
// Definitions of SphSolver<D, K>; included only by the files that instantiate it.
#include <algorithm>
#include <cmath>
#include <limits>

#include "common/Error.h"
#include "particles/Axes.h"
#include "particles/ParticleState.h"
#include "physics/ModelFactory.h"
#include "physics/PairLoop.h"
#include "sim/SphSolver.h"

namespace splat {

template <int D, class K>
SphSolver<D, K>::SphSolver(const Case& c)
    : SphSolver(c, buildScene<D>(
                       c, [k = K(c.smoothingLength())](double r) { return k.W(r); },
                       K(c.smoothingLength()).support())) {}

template <int D, class K>
SphSolver<D, K>::SphSolver(const Case& c, Scene<D> scene, const std::function<void(CellGrid<D>&)>& configure)
    : case_(c),
      kernel_(c.smoothingLength()),
      eos_(c.material.density, 1.0, 7.0, 0.0),
      search_(kernel_.support()),
      control_(c.time) {
  search_.grid().setCellsPerSupport(c.numerics.cells_per_support);
  search_.setSkin(c.numerics.neighbour_skin * kernel_.support());
  if (configure) configure(search_.grid());
  setUp(std::move(scene));
}

template <int D, class K>
void SphSolver<D, K>::setUp(Scene<D> scene) {
  const Case& c = case_;
  if (c.dimension != D)
    throw CaseError(c.source_file, 0, "dimension", "solver built for dimension " + std::to_string(D));
  ps_ = std::move(scene.particles);
  if (ps_.fluidCount() == 0)
    throw CaseError(c.source_file, 0, "droplet.enabled", "the scene has no fluid particles");
  double zlo = 1e300, zhi = -1e300;
  for (std::size_t i = 0; i < ps_.fluidCount(); ++i) {
    zlo = std::min(zlo, ps_.x[i][D - 1]);
    zhi = std::max(zhi, ps_.x[i][D - 1]);
  }
  const double c0 = resolveSoundSpeed(c, scene.max_speed, zhi - zlo + c.numerics.spacing);
  eos_ = TaitEos(c.material.density, c0, c.numerics.eos_gamma, c.numerics.background_pressure);
  gravity_ = toInternal<D>(c.physics.gravity);
  for (std::size_t w = ps_.fluidCount(); w < ps_.size(); ++w)
    if (ps_.vwall[w].squaredNorm() > 0) moving_walls_ = true;
  slab_ = scene.slab;
  hydro_ = std::make_unique<Hydrodynamics<D, K>>(c, eos_, kernel_, gravity_, slab_);
  hydro_->initialise(ps_, eos_);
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
  hydro_->afterStep(ps_, PairLoop<D>(ps_, search_), kernel_, eos_);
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
    ps_.fields.values(fU)[i] =
        liquid ? mat.specific_heat_solid * Tm + mat.latent_heat + mat.specific_heat_liquid * (T - Tm)
               : mat.specific_heat_solid * T;
    ps_.fields.values(fF)[i] = liquid ? 1.0 : 0.0;
    ps_.fields.values(fP)[i] = liquid ? 2.0 : 0.0;
  }
}

template <int D, class K>
typename SphSolver<D, K>::Context SphSolver<D, K>::context(double dt) const {
  // Models get the particles to change; the const stages (dtLimit, finished, diagnostics) do not.
  return Context{
      const_cast<ParticleSet<D>&>(ps_), search_, kernel_, eos_, case_, time_, dt, steps_, hydro_->stress()};
}

template <int D, class K>
void SphSolver<D, K>::evaluate(double half_dt) {
  // Blow-up checks before the search (an escaped particle would make the cell grid absurd).
  StabilityGuard::checkKinematics(ps_, eos_.soundSpeed(), slab_, steps_);
  search_.update(ps_);
  const PairLoop<D> loop(ps_, search_);
  hydro_->densityAndPressure(ps_, loop, kernel_, eos_, half_dt);
  Context ctx = context(last_dt_);
  for (auto& m : models_) m->beforeForces(ctx);
  hydro_->forces(ps_, loop, kernel_, eos_);
  for (auto& m : models_) m->addForces(ctx);
  for (auto& m : models_) m->afterForces(ctx);
  const long nf = static_cast<long>(ps_.fluidCount());
  pair_evaluations_ += search_.pairCount(0, nf);
  // Maxima for the next dt and a blow-up check; a frozen particle's acceleration moves nothing.
  const auto m = maxesOverParticles<3>(0, nf, [&](std::size_t i) {
    return std::array<double, 3>{ps_.v[i].squaredNorm(), ps_.frozen[i] ? 0.0 : ps_.a[i].squaredNorm(),
                                 ps_.mu[i]};
  });
  max_speed_ = std::sqrt(m[0]);
  max_accel_ = std::sqrt(m[1]);
  const double mumax = m[2];
  max_nu_ = case_.numerics.viscosity == ViscosityModel::None ? 0.0 : mumax / eos_.rho0();
  StabilityGuard::checkFields(ps_, steps_);
}

template <int D, class K>
std::vector<std::pair<std::string, double>> SphSolver<D, K>::dtLimits() const {
  DtInputs in;
  in.h = kernel_.h();
  in.sound_speed = eos_.soundSpeed();
  in.max_speed = max_speed_;
  in.max_acceleration = max_accel_;
  in.max_kinematic_viscosity = max_nu_;
  auto limits = control_.coreLimits(in);
  const Context ctx = context(0.0);
  for (const auto& m : models_)
    if (m->hydrodynamicsStopped(ctx)) limits.clear();  // nothing moves: only model limits remain
  for (const auto& m : models_) {
    const DtLimit l = m->dtLimit(ctx);
    limits.emplace_back(l.name, l.dt);
  }
  return limits;
}

template <int D, class K>
std::pair<double, std::string> SphSolver<D, K>::nextDt() const {
  return control_.choose(dtLimits());
}

template <int D, class K>
void SphSolver<D, K>::kick(double dt_half) {
  forEachParticle(0, static_cast<long>(ps_.fluidCount()), [&](std::size_t i) {
    if (!ps_.frozen[i]) ps_.v[i] += dt_half * ps_.a[i];
  });
}

template <int D, class K>
void SphSolver<D, K>::step() {
  const auto next = nextDt();  // not a structured binding: the lambdas below capture dt (C++17)
  double dt = next.first;
  const std::string& governing = next.second;
  const double remaining = step_limit_ - time_;
  if (remaining > 0 && remaining < dt * (1.0 + 1e-9))
    dt = remaining;
  else if (remaining > 0 && remaining < 2.0 * dt)
    dt = 0.5 * remaining;  // no sliver step before an output
  const long nf = static_cast<long>(ps_.fluidCount());
  const long n = static_cast<long>(ps_.size());
  const int interval = case_.numerics.reorder_interval;
  if (interval > 0 && steps_ > 0 && steps_ % interval == 0) ps_.permute(search_.reorderPermutation(ps_));

  Context ctx = context(dt);
  kick(0.5 * dt);
  for (auto& m : models_) m->kick(ctx, 0.5 * dt);
  hydro_->beforeDrift(ps_, dt);
  // Drift.
  const auto& grid = search_.grid();
  forEachParticle(0, nf, [&](std::size_t i) {
    if (ps_.frozen[i]) return;
    ps_.x[i] += dt * ps_.v[i];
    if (grid.anyPeriodic()) grid.wrap(ps_.x[i]);
  });
  if (moving_walls_)
    for (long w = nf; w < n; ++w) {
      ps_.x[w] += dt * ps_.vwall[w];
      if (grid.anyPeriodic()) grid.wrap(ps_.x[w]);
    }
  time_ += dt;
  last_dt_ = dt;
  ++steps_;
  Context moved = context(dt);
  for (auto& m : models_) m->afterDrift(moved);
  evaluate(0.5 * dt);
  kick(0.5 * dt);
  Context ctx2 = context(dt);
  for (auto& m : models_) m->kick(ctx2, 0.5 * dt);
  updateContinuityRates();  // density.afterStep at x_{n+1}, v_{n+1}, a_{n+1}, for the next step
  control_.record(dt, governing);
}

// What a step reads that it does not recompute first: the particles (every field: rates such as
// drho and dudt, surface normals for the shift), the clock, the maxima of the last force evaluation
// (the next dt), the dt record, and each model's own state. The neighbour lists are rebuilt from the
// positions: they are a function of the positions and the particle order alone (NeighbourSearch.h).
template <int D, class K>
void SphSolver<D, K>::saveState(StateArchive& a) const {
  saveParticles(ps_, a, "particles/");
  a.putDoubles("solver/time_lastdt_pairs", std::vector<double>{time_, last_dt_, pair_evaluations_});
  a.putDoubles("solver/max_speed_accel_nu", std::vector<double>{max_speed_, max_accel_, max_nu_});
  a.putInt("solver/steps", steps_);
  a.putDouble("solver/sound_speed", eos_.soundSpeed());
  control_.saveState(a, "dt/");
  std::string names;
  for (const auto& m : models_) {
    names += m->name() + "\n";
    m->saveState(a, "model/" + m->name() + "/");
  }
  a.putText("solver/models", names);
}

template <int D, class K>
void SphSolver<D, K>::loadState(const StateArchive& a) {
  std::string names;
  for (const auto& m : models_) names += m->name() + "\n";
  if (a.text("solver/models") != names)
    throw StateError("the saved state was written with the models\n" + a.text("solver/models") +
                     "and this case has\n" + names);
  if (a.getDouble("solver/sound_speed") != eos_.soundSpeed())
    throw StateError("the saved state has the sound speed " +
                     std::to_string(a.getDouble("solver/sound_speed")) + " m/s where this case gives " +
                     std::to_string(eos_.soundSpeed()) + " m/s");
  loadParticles(ps_, a, "particles/");
  double t[3], mx[3];
  a.doublesInto("solver/time_lastdt_pairs", t, 3);
  a.doublesInto("solver/max_speed_accel_nu", mx, 3);
  time_ = t[0], last_dt_ = t[1], pair_evaluations_ = t[2];
  max_speed_ = mx[0], max_accel_ = mx[1], max_nu_ = mx[2];
  steps_ = a.getInt("solver/steps");
  control_.loadState(a, "dt/");
  for (auto& m : models_) m->loadState(a, "model/" + m->name() + "/");
  search_.update(ps_);
}

template <int D, class K>
double SphSolver<D, K>::endProgress() const {
  const Context ctx = context(last_dt_);
  double p = 0.0;
  for (const auto& m : models_) p = std::max(p, m->endProgress(ctx));
  return p;
}

template <int D, class K>
bool SphSolver<D, K>::finished() const {
  const Context ctx = context(last_dt_);
  for (const auto& m : models_)
    if (m->finished(ctx)) return true;
  return false;
}

}  // namespace splat
