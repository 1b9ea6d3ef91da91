#include "scene/SceneBuilder.h"

#include <cmath>

#include "common/Error.h"
#include "particles/Axes.h"

namespace splat {

template <int D>
SceneBuilder<D>::SceneBuilder(double dx, double rho0, double mu, std::function<double(double)> W,
                              double support)
    : dx_(dx), rho0_(rho0), mu_(mu), W_(std::move(W)), support_(support) {}

template <int D>
double SceneBuilder<D>::volumePerParticle(Lattice l) const {
  const double v = std::pow(dx_, D);
  if (l == Lattice::Square) return v;
  return D == 2 ? v * std::sqrt(3.0) / 2.0 : v / std::sqrt(2.0);  // hexagonal / face-centred cubic
}

namespace {
/// Lattice points (integer multiples of the basis) inside a ball of radius R around the origin.
template <int D, class F>
void forLatticePoints(double extent, double dx, Lattice l, F&& f) {
  using Vec = VecD<D>;
  const int n = static_cast<int>(std::ceil(extent / dx)) + 2;
  if (l == Lattice::Square) {
    if constexpr (D == 2) {
      for (int j = -n; j <= n; ++j)
        for (int i = -n; i <= n; ++i) f(Vec((i + 0.5) * dx, (j + 0.5) * dx));
    } else {
      for (int k = -n; k <= n; ++k)
        for (int j = -n; j <= n; ++j)
          for (int i = -n; i <= n; ++i) f(Vec((i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx));
    }
  } else if constexpr (D == 2) {
    const double dz = dx * std::sqrt(3.0) / 2.0;
    for (int j = -2 * n; j <= 2 * n; ++j)
      for (int i = -n; i <= n; ++i) f(Vec((i + ((j & 1) ? 0.5 : 0.0)) * dx, j * dz));
  } else {
    const double a = dx * std::sqrt(2.0);  // FCC cube edge, nearest neighbour distance dx
    const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
    const int m = n;
    for (int k = -m; k <= m; ++k)
      for (int j = -m; j <= m; ++j)
        for (int i = -m; i <= m; ++i)
          for (const auto& b : basis) f(Vec((i + b[0]) * a, (j + b[1]) * a, (k + b[2]) * a));
  }
}
}  // namespace

template <int D>
double SceneBuilder<D>::massScale(Lattice l) const {
  // Summation density of an infinite lattice of unit-volume particles about one site: sum_k V W(|x_k - x_0|).
  if (!W_) return 1.0;
  const double V = volumePerParticle(l);
  const double extent = support_ + 2 * dx_;
  Vec origin = Vec::Constant(1e300);
  forLatticePoints<D>(extent, dx_, l, [&](const Vec& p) {
    if (p.norm() < origin.norm()) origin = p;
  });
  double s = 0.0;
  forLatticePoints<D>(extent, dx_, l, [&](const Vec& p) { s += V * W_((p - origin).norm()); });
  return s > 0 ? 1.0 / s : 1.0;
}

template <int D>
void SceneBuilder<D>::addFluidBox(const Vec& lo, const Vec& hi, const Vec& velocity, double temperature) {
  std::array<int, D> n;
  for (int a = 0; a < D; ++a) n[a] = std::max(1, static_cast<int>(std::lround((hi[a] - lo[a]) / dx_)));
  std::array<int, D> k{};
  const double V = volumePerParticle(Lattice::Square);
  for (;;) {
    Vec x;
    for (int a = 0; a < D; ++a) x[a] = lo[a] + (k[a] + 0.5) * dx_;
    fluid_.push_back({x, velocity, V, temperature, Lattice::Square});
    int a = 0;
    while (a < D && ++k[a] == n[a]) k[a++] = 0;
    if (a == D) break;
  }
}

template <int D>
void SceneBuilder<D>::addDroplet(const Vec& centre_lateral, double bottom, double diameter, Lattice lattice,
                                 const Vec& velocity, double temperature) {
  const double R = 0.5 * diameter;
  std::vector<Vec> pts;
  forLatticePoints<D>(R, dx_, lattice, [&](const Vec& p) {
    if (p.norm() < R) pts.push_back(p);
  });
  double zmin = 1e300;
  for (const auto& p : pts) zmin = std::min(zmin, p[D - 1]);
  const double V = volumePerParticle(lattice);
  for (const auto& p : pts) {
    Vec x = p;
    for (int a = 0; a < D - 1; ++a) x[a] += centre_lateral[a];
    x[D - 1] += bottom - zmin;
    fluid_.push_back({x, velocity, V, temperature, lattice});
  }
}

template <int D>
void SceneBuilder<D>::addSubstrate(const Vec& lo, const Vec& hi, int layers, double temperature) {
  std::array<int, D> n;
  for (int a = 0; a < D - 1; ++a) n[a] = std::max(1, static_cast<int>(std::lround((hi[a] - lo[a]) / dx_)));
  n[D - 1] = layers;
  std::array<int, D> k{};
  const double V = volumePerParticle(Lattice::Square);
  for (;;) {
    Vec x;
    for (int a = 0; a < D - 1; ++a) x[a] = lo[a] + (k[a] + 0.5) * dx_;
    x[D - 1] = -(k[D - 1] + 0.5) * dx_;
    wall_.push_back({x, Vec::Zero(), V, temperature, Lattice::Square});
    int a = 0;
    while (a < D && ++k[a] == n[a]) k[a++] = 0;
    if (a == D) break;
  }
}

template <int D>
void SceneBuilder<D>::addWallBox(const Vec& lo, const Vec& hi, bool open_top, int layers,
                                 double temperature) {
  // Lattice over the outer box; keep the points outside the inner box.
  Vec olo = lo - Vec::Constant(layers * dx_);
  Vec ohi = hi + Vec::Constant(layers * dx_);
  if (open_top) ohi[D - 1] = hi[D - 1];
  std::array<int, D> n;
  for (int a = 0; a < D; ++a)
    n[a] = std::max(1, static_cast<int>(std::floor((ohi[a] - olo[a]) / dx_ + 1e-9)));
  std::array<int, D> k{};
  const double V = volumePerParticle(Lattice::Square);
  for (;;) {
    Vec x;
    bool inside = true;
    for (int a = 0; a < D; ++a) {
      x[a] = olo[a] + (k[a] + 0.5) * dx_;
      if (x[a] < lo[a] || x[a] > hi[a]) inside = false;
    }
    if (!inside) wall_.push_back({x, Vec::Zero(), V, temperature, Lattice::Square});
    int a = 0;
    while (a < D && ++k[a] == n[a]) k[a++] = 0;
    if (a == D) break;
  }
}

template <int D>
Scene<D> SceneBuilder<D>::build() const {
  Scene<D> s;
  const double scale_sq = massScale(Lattice::Square);
  const double scale_hex = massScale(Lattice::Hexagonal);
  for (const auto* list : {&fluid_, &wall_}) {
    const ParticleKind kind = list == &fluid_ ? ParticleKind::Fluid : ParticleKind::Wall;
    for (const auto& q : *list) {
      const double scale = q.lattice == Lattice::Square ? scale_sq : scale_hex;
      s.particles.add(kind, q.x, q.v, rho0_ * q.volume * scale, rho0_, mu_);
      s.temperature.push_back(q.temperature);
      s.max_speed = std::max(s.max_speed, q.v.norm());
    }
  }
  return s;
}

template <int D>
Scene<D> buildScene(const Case& c, std::function<double(double)> W, double support) {
  const double dx = c.numerics.spacing;
  const bool summation = c.numerics.density == DensityModel::Summation;
  SceneBuilder<D> b(dx, c.material.density, c.material.viscosity, summation ? W : nullptr, support);
  const int layers = wallLayers(support, dx);
  using Vec = VecD<D>;
  if (c.droplet.enabled) {
    const double th = c.droplet.impact_angle, V = c.droplet.speed;
    const Vec vel = toInternal<D>({V * std::sin(th), 0.0, -V * std::cos(th)});
    const double gap = c.droplet.gap > 0 ? c.droplet.gap : support;
    b.addDroplet(Vec::Zero(), gap, c.droplet.diameter, c.droplet.lattice, vel, c.droplet.temperature);
  }
  for (const auto& fb : c.fluid_boxes)
    b.addFluidBox(toInternal<D>(fb.min), toInternal<D>(fb.max), toInternal<D>(fb.velocity), fb.temperature);
  const SubstrateSlab<D> slab = substrateSlab<D>(c, support);
  if (slab.enabled) {
    Vec lo = Vec::Zero(), hi = Vec::Zero();
    for (int a = 0; a < D - 1; ++a) {
      lo[a] = -slab.half_extent[a];
      hi[a] = slab.half_extent[a];
    }
    b.addSubstrate(lo, hi, slab.layers, c.substrate.temperature);
  }
  for (const auto& wb : c.wall_boxes)
    b.addWallBox(toInternal<D>(wb.min), toInternal<D>(wb.max), wb.open_top, layers, wb.temperature);
  Scene<D> s = b.build();
  s.slab = slab;
  return s;
}

template class SceneBuilder<2>;
template class SceneBuilder<3>;
template Scene<2> buildScene<2>(const Case&, std::function<double(double)>, double);
template Scene<3> buildScene<3>(const Case&, std::function<double(double)>, double);

}  // namespace splat
