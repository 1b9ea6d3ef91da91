#pragma once
// Frames, diagnostics and estimates of SphSolver<D, K> (frame contract: docs/output-format.md), and
// the fluid sample / motion access of drivers (Simulation::fluidSample, setFluidMotion).
#include <cmath>
#include <stdexcept>
#include <tuple>

#include "particles/Axes.h"
#include "sim/SphSolver.h"

namespace splat {

namespace {
NamedArray scalarArray(const std::string& name, std::size_t n, ArrayType t = ArrayType::Float64) {
  NamedArray a;
  a.name = name;
  a.type = t;
  a.values.reserve(n);
  return a;
}
bool isContractField(const std::string& n) {
  return n == "Temperature" || n == "InternalEnergy" || n == "LiquidFraction" || n == "Phase";
}
}  // namespace

template <int D, class K>
Frame SphSolver<D, K>::frame() const {
  Frame f;
  f.time = time_;
  f.step = steps_;
  const std::size_t n = case_.output.write_wall ? ps_.size() : ps_.fluidCount();
  f.points.resize(3 * n);
  NamedArray vel = scalarArray("Velocity", 3 * n);
  vel.components = 3;
  vel.values.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    toFrame<D>(ps_.x[i], &f.points[3 * i]);
    toFrame<D>(i < ps_.fluidCount() ? ps_.v[i] : ps_.vwall[i], &vel.values[3 * i]);
  }
  f.point_data.push_back(std::move(vel));
  auto add = [&](const std::string& name, const std::vector<double>& src) {
    NamedArray a = scalarArray(name, n);
    a.values.assign(src.begin(), src.begin() + n);
    f.point_data.push_back(std::move(a));
  };
  add("Density", ps_.rho);
  add("Pressure", ps_.p);
  add("Mass", ps_.m);
  for (const char* name : {"Temperature", "InternalEnergy", "LiquidFraction", "Phase"}) {
    const int k = ps_.fields.find(name);
    const Field& fld = ps_.fields[k];
    NamedArray a = scalarArray(name, n, fld.export_type);
    a.values.assign(fld.values.begin(), fld.values.begin() + n);
    f.point_data.push_back(std::move(a));
  }
  NamedArray kind = scalarArray("Kind", n, ArrayType::Int32);
  NamedArray id = scalarArray("Id", n, ArrayType::Int64);
  for (std::size_t i = 0; i < n; ++i) {
    kind.values.push_back(i < ps_.fluidCount() ? 0.0 : 1.0);
    id.values.push_back(static_cast<double>(ps_.id[i]));
  }
  f.point_data.push_back(std::move(kind));
  f.point_data.push_back(std::move(id));
  for (const Field& fld : ps_.fields.all()) {
    if (!fld.exported || isContractField(fld.name)) continue;
    NamedArray a = scalarArray(fld.name, n * fld.components, fld.export_type);
    a.components = fld.components;
    a.values.assign(fld.values.begin(), fld.values.begin() + n * fld.components);
    f.point_data.push_back(std::move(a));
  }
  auto field = [&](const std::string& name, std::vector<double> v) {
    NamedArray a;
    a.name = name;
    a.components = static_cast<int>(v.size());
    a.values = std::move(v);
    f.field_data.push_back(std::move(a));
  };
  field("TimeValue", {time_});
  field("Step", {static_cast<double>(steps_)});
  field("Dimension", {static_cast<double>(D)});
  field("ParticleSpacing", {case_.numerics.spacing});
  field("SmoothingLength", {kernel_.h()});
  field("DropletDiameter", {case_.droplet.enabled ? case_.droplet.diameter : 0.0});
  field("ImpactAngle", {case_.droplet.impact_angle * 180.0 / kPi});
  field("ImpactSpeed", {case_.droplet.enabled ? case_.droplet.speed : 0.0});
  field("MeltingTemperature", {case_.material.melting_temperature});
  field("SubstrateOrigin", {0.0, 0.0, 0.0});
  field("SubstrateNormal", {0.0, 0.0, 1.0});
  for (auto& a : f.field_data)
    if (a.name == "Step")
      a.type = ArrayType::Int64;
    else if (a.name == "Dimension")
      a.type = ArrayType::Int32;
  return f;
}

template <int D, class K>
FluidSample SphSolver<D, K>::fluidSample(const std::vector<std::string>& fields) const {
  const std::size_t nf = ps_.fluidCount();
  FluidSample s;
  s.positions.resize(3 * nf);
  for (std::size_t i = 0; i < nf; ++i) toFrame<D>(ps_.x[i], &s.positions[3 * i]);
  for (const std::string& name : fields) {
    const std::vector<double>* src = nullptr;
    if (name == "Pressure")
      src = &ps_.p;
    else if (name == "Density")
      src = &ps_.rho;
    else if (name == "Mass")
      src = &ps_.m;
    else {
      const int k = ps_.fields.find(name);
      if (k < 0 || ps_.fields[k].components != 1)
        throw std::invalid_argument("fluidSample: no scalar per-particle field '" + name + "'");
      src = &ps_.fields.values(k);
    }
    s.fields.emplace_back(src->begin(), src->begin() + static_cast<std::ptrdiff_t>(nf));
  }
  return s;
}

template <int D, class K>
void SphSolver<D, K>::setFluidMotion(const std::vector<double>& velocities, double mu) {
  const std::size_t nf = ps_.fluidCount();
  if (velocities.size() != 3 * nf)
    throw std::invalid_argument("setFluidMotion: " + std::to_string(velocities.size()) + " velocities for " +
                                std::to_string(nf) + " fluid particles (3 each)");
  for (std::size_t i = 0; i < nf; ++i) {
    const double* v = &velocities[3 * i];
    if constexpr (D == 2)
      ps_.v[i] << v[0], v[2];  // frame (x, y, z) -> internal (x, z)
    else
      ps_.v[i] << v[0], v[1], v[2];
    ps_.mu[i] = mu;
  }
  refresh();
}

template <int D, class K>
Diagnostics SphSolver<D, K>::diagnostics() const {
  Diagnostics d;
  d.time = time_;
  d.step = steps_;
  d.dt = last_dt_;
  const std::size_t nf = ps_.fluidCount();
  double mom[3] = {0, 0, 0};
  double ke = 0.0, ie = 0.0, vmax = 0.0;
  const int fU = ps_.fields.find("InternalEnergy");
  const int fP = ps_.fields.find("Phase");
  double mass_phase[3] = {0, 0, 0};
  for (std::size_t i = 0; i < nf; ++i) {
    const double m = ps_.m[i];
    d.mass += m;
    double v3[3];
    toFrame<D>(ps_.v[i], v3);
    for (int a = 0; a < 3; ++a) mom[a] += m * v3[a];
    ke += 0.5 * m * ps_.v[i].squaredNorm();
    vmax = std::max(vmax, ps_.v[i].norm());
    if (fU >= 0) ie += m * ps_.fields.values(fU)[i];
    if (fP >= 0) mass_phase[std::clamp(static_cast<int>(ps_.fields.values(fP)[i]), 0, 2)] += m;
  }
  for (int a = 0; a < 3; ++a) d.momentum[a] = mom[a];
  d.kinetic_energy = ke;
  d.internal_energy = ie;
  d.max_speed = vmax;
  if (d.mass > 0) {
    d.solid_fraction = mass_phase[0] / d.mass;
    d.mushy_fraction = mass_phase[1] / d.mass;
    d.liquid_fraction = mass_phase[2] / d.mass;
  }
  Context ctx{const_cast<ParticleSet<D>&>(ps_), search_, kernel_, eos_, case_, time_, last_dt_, steps_};
  for (const auto& m : models_) m->diagnostics(ctx, d);
  d.total_energy = d.kinetic_energy + d.internal_energy + d.substrate_heat;
  return d;
}

template <int D, class K>
RunEstimate SphSolver<D, K>::estimate() const {
  RunEstimate e;
  e.fluid_particles = static_cast<long>(ps_.fluidCount());
  e.wall_particles = static_cast<long>(ps_.wallCount());
  const auto [dt, gov] = nextDt();
  e.dt = dt;
  e.governing_limit = gov;
  std::tie(e.stable_dt, e.stable_limit) = control_.chooseAdaptive(dtLimits());
  const Frame f = frame();
  e.frame_bytes = static_cast<double>(f.points.size()) * sizeof(double);
  for (const auto& a : f.point_data)
    e.frame_bytes += static_cast<double>(a.values.size()) * (a.type == ArrayType::Int32 ? 4 : 8);
  e.state_bytes = static_cast<double>(ps_.size()) * ps_.bytesPerParticle();
  e.sound_speed = eos_.soundSpeed();
  e.steps = static_cast<long>(std::ceil(case_.time.end / dt));
  if (case_.time.max_steps > 0) e.steps = std::min(e.steps, case_.time.max_steps);
  e.memory_bytes = ps_.size() * (ps_.bytesPerParticle() + search_.bytesPerParticle() + sizeof(MatD<D>));
  return e;
}

}  // namespace splat
