#pragma once
// Particle state as one contiguous array per field (structure of arrays), double precision.
// Fluid particles occupy [0, fluidCount()), fixed wall particles [fluidCount(), size()).
#include <Eigen/Core>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "particles/FieldRegistry.h"

namespace splat {

template <int D>
using VecD = Eigen::Matrix<double, D, 1>;
template <int D>
using MatD = Eigen::Matrix<double, D, D>;

enum class ParticleKind : std::int32_t { Fluid = 0, Wall = 1 };

template <int D>
class ParticleSet {
 public:
  using Vec = VecD<D>;

  // The hydrodynamic core's fields.
  std::vector<Vec> x;                ///< position, m (internal axes: 2D is (x, z))
  std::vector<Vec> v;                ///< velocity, m/s (walls: the extrapolated ghost velocity)
  std::vector<Vec> a;                ///< acceleration of the last force evaluation, m/s^2
  std::vector<Vec> vwall;            ///< prescribed velocity of a wall particle (0 for fluid), m/s
  std::vector<double> rho;           ///< density, kg/m^3
  std::vector<double> drho;          ///< continuity rate d rho/dt, kg/(m^3 s)
  std::vector<double> p;             ///< pressure, Pa
  std::vector<double> m;             ///< mass, kg (per unit depth in 2D)
  std::vector<double> mu;            ///< dynamic viscosity, Pa s (models may vary it: mushy ramp)
  std::vector<std::uint8_t> frozen;  ///< 1: a fluid particle held fixed (e.g. solid acting as wall)
  /// 1: a fluid particle a bookkeeping rule took out of the flow (ejecta, EnthalpyPhase.h): held
  /// fixed like a frozen one, and in no neighbour list (NeighbourSearch.h), so it acts on nothing.
  std::vector<std::uint8_t> retired;
  std::vector<std::int64_t> id;  ///< stable identity across re-sorts
  FieldRegistry fields;          ///< model fields (Temperature, InternalEnergy, ...)

  std::size_t size() const { return x.size(); }
  std::size_t fluidCount() const { return fluid_count_; }
  std::size_t wallCount() const { return size() - fluid_count_; }

  /// Appends one particle; all fluid particles must be added before any wall particle.
  void add(ParticleKind k, const Vec& pos, const Vec& vel, double mass, double density, double viscosity) {
    if (k == ParticleKind::Fluid && wallCount() > 0)
      throw std::logic_error("ParticleSet: fluid particles must be added before wall particles");
    x.push_back(pos);
    v.push_back(k == ParticleKind::Wall ? Vec::Zero() : vel);
    a.push_back(Vec::Zero());
    vwall.push_back(k == ParticleKind::Wall ? vel : Vec::Zero());
    rho.push_back(density);
    drho.push_back(0.0);
    p.push_back(0.0);
    m.push_back(mass);
    mu.push_back(viscosity);
    frozen.push_back(0);
    retired.push_back(0);
    id.push_back(static_cast<std::int64_t>(x.size()) - 1);
    if (k == ParticleKind::Fluid) ++fluid_count_;
    for (auto& f : fields.all()) f.values.resize(size() * f.components, 0.0);
  }

  /// Registers a model field with an initial value for every particle; returns its index.
  int addField(const std::string& name, double initial = 0.0, int components = 1,
               ArrayType type = ArrayType::Float64, bool exported = true) {
    return fields.add(name, size(), initial, components, type, exported);
  }

  /// Reorders every field: new particle k is old particle order[k]. The permutation must map the
  /// fluid block onto itself (order[k] < fluidCount() for k < fluidCount()).
  void permute(const std::vector<std::uint32_t>& order) {
    permuteOne(x, order);
    permuteOne(v, order);
    permuteOne(a, order);
    permuteOne(vwall, order);
    permuteOne(rho, order);
    permuteOne(drho, order);
    permuteOne(p, order);
    permuteOne(m, order);
    permuteOne(mu, order);
    permuteOne(frozen, order);
    permuteOne(retired, order);
    permuteOne(id, order);
    for (auto& f : fields.all()) {
      std::vector<double> out(f.values.size());
      const int c = f.components;
      for (std::size_t k = 0; k < order.size(); ++k)
        for (int q = 0; q < c; ++q) out[k * c + q] = f.values[order[k] * c + q];
      f.values.swap(out);
    }
  }

  /// Bytes held per particle by all fields (for memory estimates).
  double bytesPerParticle() const {
    double b = 4.0 * sizeof(Vec) + 5.0 * sizeof(double) + 2.0 * sizeof(std::uint8_t) + sizeof(std::int64_t);
    for (const auto& f : fields.all()) b += f.components * sizeof(double);
    return b;
  }

 private:
  template <class T>
  static void permuteOne(std::vector<T>& a, const std::vector<std::uint32_t>& order) {
    std::vector<T> out(a.size());
    for (std::size_t k = 0; k < order.size(); ++k) out[k] = a[order[k]];
    a.swap(out);
  }
  std::size_t fluid_count_ = 0;
};

}  // namespace splat
