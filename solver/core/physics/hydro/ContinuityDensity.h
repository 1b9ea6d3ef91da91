#pragma once
// Continuity density, drho_i/dt = sum_j m_j v_ij . grad_i W_ij (fluid and wall neighbours; walls
// move with v_wall), with the optional delta-SPH diffusion (DeltaSphDiffusion.h), advanced like a
// position in the velocity Verlet (kick-drift-kick) step, so that the step stays time-reversible
// and second order:
//   rho_{n+1} = rho_n + dt/2 [R(x_n, v_{n+1/2}) + R(x_{n+1}, v_{n+1/2})] + dt Delta(x_n, rho_n),
// the trapezoidal rule for the change of sum_j m_j W_ij(x) along the drift at the drift velocity.
// R is linear in v, so R(x_n, v_{n+1/2}) = R(x_n, v_n) + dt/2 R(x_n, a_n): both are summed at the end
// of a step (afterStep), R(x_{n+1}, v_{n+1/2}) after the next search (afterSearch), before the EOS.
// numerics.cavitation_pressure floors rho at the EOS inverse of -p_cav (a tension limit).
#include <algorithm>
#include <vector>

#include "physics/hydro/DeltaSphDiffusion.h"
#include "physics/hydro/DensityFormulation.h"

namespace splat {

template <int D, class K>
class ContinuityDensity final : public DensityFormulation<D, K> {
 public:
  using Vec = VecD<D>;
  explicit ContinuityDensity(const Case& c)
      : delta_(c.numerics.density_diffusion),
        h_(c.smoothingLength()),
        p_cav_(c.numerics.cavitation_pressure) {}

  std::string name() const override { return "density/continuity"; }

  void initialise(ParticleSet<D>& ps, const TaitEos& eos) override {
    // R(x_n, a_n) and Delta at step n: fields, so that a re-sort permutes them with the particles.
    rate_a_ = ps.addField("ContinuityAccelerationRate", 0.0, 1, ArrayType::Float64, false);
    diffusion_ = ps.addField("DensityDiffusionRate", 0.0, 1, ArrayType::Float64, false);
    diffuse_ = DeltaSphDiffusion(delta_, h_, eos.soundSpeed());
    if (p_cav_ > 0.0) rho_floor_ = eos.density(-p_cav_);
    floor(ps);
  }

  void beforeDrift(ParticleSet<D>& ps, double dt) override {
    const auto& ra = ps.fields.values(rate_a_);
    const auto& rd = ps.fields.values(diffusion_);
    forEachParticle(0, static_cast<long>(ps.fluidCount()), [&](std::size_t i) {
      if (!this->skipped(ps, i)) ps.rho[i] += 0.5 * dt * (ps.drho[i] + rd[i] + 0.5 * dt * ra[i]);
    });
  }

  void afterSearch(ParticleSet<D>& ps, const PairLoop<D>& loop, const K& kernel, double half_dt) override {
    if (!(half_dt > 0.0)) return;
    loop.forEachFluid([&](std::size_t i) {
      if (this->skipped(ps, i)) return;
      const Vec vi = ps.v[i];
      double rv = 0.0;
      loop.forEachNeighbour(i, [&](const Pair<D>& p) {
        const Vec vij = vi - (p.wall ? ps.vwall[p.j] : ps.v[p.j]);
        rv += ps.m[p.j] * kernel.gradFactor(p.r) * vij.dot(p.d);
      });
      ps.rho[i] += half_dt * rv;
    });
    floor(ps);
  }

  /// At x_n: drho = R(x_n, v) + Delta, rate_a = R(x_n, a) (a = 0 for frozen fluid and walls), Delta.
  void afterStep(ParticleSet<D>& ps, const PairLoop<D>& loop, const K& kernel, const TaitEos&) override {
    auto& ra = ps.fields.values(rate_a_);
    auto& rd = ps.fields.values(diffusion_);
    auto acc = [&](std::size_t j) { return loop.isWall(j) || ps.frozen[j] ? Vec(Vec::Zero()) : ps.a[j]; };
    loop.forEachFluid([&](std::size_t i) {
      if (this->skipped(ps, i)) {  // at rest, and its density is the wall extrapolation's
        ps.drho[i] = ra[i] = rd[i] = 0.0;
        return;
      }
      const Vec vi = ps.v[i], ai = acc(i);
      const double rhoi = ps.rho[i];
      double rv = 0.0, rav = 0.0, rdv = 0.0;
      loop.forEachNeighbour(i, [&](const Pair<D>& p) {
        const double F = kernel.gradFactor(p.r);
        const double mj = ps.m[p.j];
        const Vec vij = vi - (p.wall ? ps.vwall[p.j] : ps.v[p.j]);
        rv += mj * F * vij.dot(p.d);
        rav += mj * F * (ai - acc(p.j)).dot(p.d);
        if (diffuse_.on() && !p.wall) rdv += diffuse_.pair(rhoi, ps.rho[p.j], mj, F, p.r2);
      });
      ps.drho[i] = rv + rdv;
      ra[i] = rav;
      rd[i] = rdv;
    });
  }

 private:
  void floor(ParticleSet<D>& ps) const {
    if (rho_floor_ <= 0.0) return;
    forEachParticle(0, static_cast<long>(ps.fluidCount()),
                    [&](std::size_t i) { ps.rho[i] = std::max(ps.rho[i], rho_floor_); });
  }

  double delta_, h_, p_cav_;
  DeltaSphDiffusion diffuse_{0.0, 1.0, 0.0};
  double rho_floor_ = 0.0;
  int rate_a_ = -1, diffusion_ = -1;
};

}  // namespace splat
