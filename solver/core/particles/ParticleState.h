#pragma once
// Saves and restores every array of a ParticleSet, bit for bit, under a key prefix of a StateArchive
// (the particle half of a checkpoint: sim/SphSolverStateImpl.h).
#include <string>
#include <vector>

#include "common/StateArchive.h"
#include "particles/ParticleSet.h"

namespace splat {

namespace detail {

template <int D>
void putVectors(StateArchive& a, const std::string& key, const std::vector<VecD<D>>& v) {
  std::vector<double> flat(v.size() * D);
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < D; ++k) flat[i * D + k] = v[i][k];
  a.putDoubles(key, flat);
}

template <int D>
void getVectors(const StateArchive& a, const std::string& key, std::vector<VecD<D>>& v) {
  std::vector<double> flat(v.size() * D);
  a.doublesInto(key, flat.data(), flat.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < D; ++k) v[i][k] = flat[i * D + k];
}

}  // namespace detail

template <int D>
void saveParticles(const ParticleSet<D>& ps, StateArchive& a, const std::string& prefix) {
  a.putInt(prefix + "dimension", D);
  a.putInt(prefix + "size", static_cast<std::int64_t>(ps.size()));
  a.putInt(prefix + "fluid", static_cast<std::int64_t>(ps.fluidCount()));
  detail::putVectors<D>(a, prefix + "x", ps.x);
  detail::putVectors<D>(a, prefix + "v", ps.v);
  detail::putVectors<D>(a, prefix + "a", ps.a);
  detail::putVectors<D>(a, prefix + "vwall", ps.vwall);
  a.putDoubles(prefix + "rho", ps.rho);
  a.putDoubles(prefix + "drho", ps.drho);
  a.putDoubles(prefix + "p", ps.p);
  a.putDoubles(prefix + "m", ps.m);
  a.putDoubles(prefix + "mu", ps.mu);
  a.putBytes(prefix + "frozen", ps.frozen);
  a.putBytes(prefix + "retired", ps.retired);
  a.putInts(prefix + "id", ps.id);
  for (const Field& f : ps.fields.all()) a.putDoubles(prefix + "field/" + f.name, f.values);
}

/// Restores into a set built from the same case (same particles and fields registered); throws
/// StateError naming what differs.
template <int D>
void loadParticles(ParticleSet<D>& ps, const StateArchive& a, const std::string& prefix) {
  const auto expect = [&](const char* key, std::int64_t here, const char* what) {
    const std::int64_t saved = a.getInt(prefix + key);
    if (saved != here)
      throw StateError(std::string("the saved state has ") + std::to_string(saved) + " " + what +
                       " where this case builds " + std::to_string(here));
  };
  expect("dimension", D, "dimensions");
  expect("size", static_cast<std::int64_t>(ps.size()), "particles");
  expect("fluid", static_cast<std::int64_t>(ps.fluidCount()), "fluid particles");
  detail::getVectors<D>(a, prefix + "x", ps.x);
  detail::getVectors<D>(a, prefix + "v", ps.v);
  detail::getVectors<D>(a, prefix + "a", ps.a);
  detail::getVectors<D>(a, prefix + "vwall", ps.vwall);
  a.doublesInto(prefix + "rho", ps.rho.data(), ps.size());
  a.doublesInto(prefix + "drho", ps.drho.data(), ps.size());
  a.doublesInto(prefix + "p", ps.p.data(), ps.size());
  a.doublesInto(prefix + "m", ps.m.data(), ps.size());
  a.doublesInto(prefix + "mu", ps.mu.data(), ps.size());
  ps.frozen = a.bytes(prefix + "frozen");
  ps.retired = a.bytes(prefix + "retired");
  ps.id = a.ints(prefix + "id");
  if (ps.frozen.size() != ps.size() || ps.retired.size() != ps.size() || ps.id.size() != ps.size())
    throw StateError("the saved particle flags do not match the " + std::to_string(ps.size()) + " particles");
  for (Field& f : ps.fields.all())
    a.doublesInto(prefix + "field/" + f.name, f.values.data(), f.values.size());
  const std::string fields = prefix + "field/";
  for (const std::string& key : a.keys(fields))
    if (ps.fields.find(key.substr(fields.size())) < 0)
      throw StateError("the saved state has the field '" + key.substr(fields.size()) +
                       "', which no model of this case registers");
}

}  // namespace splat
