#pragma once
// Continuum surface force (CSF; Brackbill, Kothe & Zemach 1992; in SPH Morris 2000) for the free
// surface of a single-phase fluid, with sigma = material.surface_tension as given (no calibration):
//   a_i = 2 sigma kappa_i g_i / rho0,   g_i = grad c_i = sum_j V_j grad_i W_ij,   V_j = m_j/rho0.
// - Colour c_i = sum_j V_j W_ij (1 inside, falling to 0 outside the particles); its gradient g_i
//   points into the fluid and is the surface delta times the inward normal (Brackbill Eq. 11).
//   V_j = m_j/rho0 (SceneBuilder's masses make c = 1 exactly in an unperturbed lattice), not
//   m_j/rho_j. Wall neighbours enter g with the factor substrate.adhesion: 0 treats the wall as
//   vapour (non-wetting), 1 as liquid (the free surface meets it as a mirror would); not validated.
// - Why the 2: with no outer phase the particles carry only the inner half of the smoothed colour
//   step. Summed across a flat surface, sum V_i |g_i| = 1 - c(surface) = 1/2 (c of a half-space at
//   its edge is 1/2 for any symmetric kernel), so 2|g| is the delta that integrates to 1 and the
//   drop's interior pressure is sigma kappa. For uniform kappa the force is momentum-conserving
//   (sum_i V_i g_i = 0: grad_i W_ij is antisymmetric).
// - Curvature kappa = div n_hat (n_hat = -g/|g|, outward), from the surface row only: each particle
//   has the weight w = ramp of |g|/g_flat from 0.55 to 1, g_flat = |g| of the top row of a flat
//   square lattice (2D Wendland C2 h = 1.5 dx: g_flat h = 0.63, second row 0.12, so the top row of
//   a drop has w ~ 1 and the second none). This is Morris 2000's "reliable normal" filter (Eqs. 20-22)
//   made continuous: with a hard |g| h > 0.1 or 0.2 cut the second row flickered in and out, its
//   tilted normals gave kappa h ~ 1 and the drop blew up within 20 us; a ramp starting at 0.4 still
//   let the 2D mode-2 drop (real viscosity) eject particles after a period, 0.45-0.6 all passed. Divergence
//   renormalised as in Adami, Hu & Adams (2010) Eq. 20 (a linear field gets its exact divergence), with the
//   tangential part only (n_hat has no normal gradient, and a one-row band is flat along the normal):
//     kappa_i = (D - 1) sum_j w_j V_j (n_j - n_i).grad_i W_ij / sum_j w_j V_j [P_i x_ji].[P_i grad_i W_ij],
//   P_i = I - n_i n_i^T: exactly (D - 1)/R on a circle/sphere of radius R. A particle whose
//   denominator is below a quarter of the flat row's (too few surface neighbours) has no kappa.
// - kappa is then averaged with weights w_j V_j W_ij (Morris 2000 Eqs. 23-24), moved from the surface
//   row to the surface the particles fill, dx/2 further out (the parallel surface of a circle/sphere:
//   kappa_s = kappa/(1 + kappa dx/(2(D - 1))); it took the 2D Laplace error from +5..8 % to +2 %), and
//   applied to every particle within a support of the surface row: deeper particles have a small g
//   that still belongs to the delta; without it the force would miss part of its integral.
// Needs numerics.density = "continuity": with summation density the free-surface clamp
// (SphSolverImpl.h) leaves the outer rows without pressure and the force pulls them into the drop.
// A small artificial viscosity (alpha ~ 0.02) keeps the square-lattice drop stable at the real
// viscosity (docs/physics-models.md, "Continuum surface force").
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "physics/PhysicsModel.h"
#include "physics/surface/SurfaceStrength.h"

namespace splat {

template <int D, class K>
class ContinuumSurfaceForce final : public PhysicsModel<D, K> {
 public:
  using Context = ModelContext<D, K>;
  using Vec = VecD<D>;

  /// The surface-row weight ramps from 0 to 1 between these fractions of g_flat.
  static constexpr double kWeightFrom = 0.55, kWeightTo = 1.0;
  /// Smallest curvature denominator, as a fraction of the flat top row's.
  static constexpr double kMinDenominator = 0.25;

  explicit ContinuumSurfaceForce(const Case& c)
      : sigma_(c.material.surface_tension),
        adhesion_(c.substrate.adhesion),
        coef_(c.time.capillary_coefficient),
        rho0_(c.material.density),
        h_(c.smoothingLength()),
        offset_(0.5 * c.numerics.spacing) {
    if (!(sigma_ > 0))
      throw CaseError(c.source_file, 0, "material.surface_tension",
                      "surface_tension = \"csf\" needs sigma > 0");
    if (c.numerics.density != DensityModel::Continuity)
      throw CaseError(
          c.source_file, 0, "numerics.density",
          "surface_tension = \"csf\" needs numerics.density = \"continuity\" (with summation density "
          "the free-surface clamp leaves the outer rows without pressure)");
    flatSurfaceReference(K(h_), c.numerics.spacing);
  }

  std::string name() const override { return "surface/csf"; }
  double sigma() const { return sigma_; }
  /// |g| and the curvature denominator of the top row of a flat square lattice (the weights' scale).
  double flatRowGradient() const { return g_flat_; }
  double flatRowDenominator() const { return den_flat_; }

  void addForces(Context& ctx) override {
    auto& ps = ctx.particles;
    const PairLoop<D> loop(ps, ctx.search);
    const long nf = loop.fluidCount();
    const double inv_rho0 = 1.0 / rho0_;
    g_.resize(nf);
    n_.resize(nf);
    w_.assign(nf, 0.0);
    wk_.assign(nf, 0.0);
    kappa_.assign(nf, 0.0);
    // 1. Colour gradient g_i, outward unit normal and surface-row weight.
    loop.forEachFluid([&](std::size_t i) {
      Vec g = Vec::Zero();
      loop.forEachNeighbour(i, [&](const Pair<D>& p) {
        const double Vj = ps.m[p.j] * inv_rho0 * (p.wall ? adhesion_ : 1.0);
        g += (Vj * ctx.kernel.gradFactor(p.r)) * p.d;
      });
      g_[i] = g;
      const double gn = g.norm();
      w_[i] = std::clamp((gn / g_flat_ - kWeightFrom) / (kWeightTo - kWeightFrom), 0.0, 1.0);
      n_[i] = w_[i] > 0.0 ? Vec(-g / gn) : Vec::Zero();
    });
    // 2. Curvature of the surface row (renormalised tangential divergence of n_hat).
    loop.forEachFluid([&](std::size_t i) {
      if (w_[i] == 0.0) return;
      double num = 0.0, den = 0.0;
      loop.forEachNeighbour(i, [&](const Pair<D>& p) {
        if (p.wall || w_[p.j] == 0.0) return;
        const double wVF = w_[p.j] * ps.m[p.j] * inv_rho0 * ctx.kernel.gradFactor(p.r);  // grad_i W = F x_ij
        const double dn = n_[i].dot(p.d);
        num += wVF * (n_[p.j] - n_[i]).dot(p.d);
        den -= wVF * (p.r2 - dn * dn);  // [P x_ji].[P F x_ij] = -F |P x_ij|^2
      });
      if (den > kMinDenominator * den_flat_) {  // else too few surface neighbours: no curvature of its own
        kappa_[i] = (D - 1) * num / den;
        wk_[i] = w_[i];
      }
    });
    // 3. Weighted average of kappa over the surface row within a support, and the force.
    const double w0 = ctx.kernel.W(0.0);
    loop.forEachFluid([&](std::size_t i) {
      double sk = wk_[i] * ps.m[i] * w0 * kappa_[i], sw = wk_[i] * ps.m[i] * w0;
      loop.forEachNeighbour(i, [&](const Pair<D>& p) {
        if (p.wall || wk_[p.j] == 0.0) return;
        const double wW = wk_[p.j] * ps.m[p.j] * ctx.kernel.W(p.r);
        sk += wW * kappa_[p.j];
        sw += wW;
      });
      if (sw == 0.0) return;
      const double k_row = sk / sw, k_surface = k_row / (1.0 + k_row * offset_ / (D - 1));
      ps.a[i] += (2.0 * sigma_ * k_surface * inv_rho0) * g_[i];
    });
  }

  DtLimit dtLimit(const Context& ctx) const override {
    if (allFluidFrozen(ctx.particles)) return {"capillary", std::numeric_limits<double>::infinity()};
    return {"capillary", capillaryDtLimit(coef_, rho0_, h_, sigma_)};
  }

 private:
  /// g_flat_ and den_flat_ for the particle at the origin of the half-lattice z <= 0, spacing dx.
  void flatSurfaceReference(const K& kernel, double dx) {
    const int m = static_cast<int>(std::ceil(kernel.support() / dx));
    const double V = std::pow(dx, D);
    Vec g = Vec::Zero();
    double den = 0.0;
    std::array<int, 3> k{-m, -m, -m};
    for (k[0] = -m; k[0] <= m; ++k[0])
      for (k[1] = -m; k[1] <= (D == 2 ? 0 : m); ++k[1])
        for (k[2] = (D == 2 ? 0 : -m); k[2] <= 0; ++k[2]) {
          Vec d;  // x_ij = x_i - x_j with x_i at the origin; the last axis is the normal
          for (int a = 0; a < D; ++a) d[a] = -k[a] * dx;
          if (d.squaredNorm() == 0.0) continue;
          const double F = kernel.gradFactor(d.norm());
          g += (V * F) * d;
          if (d[D - 1] == 0.0) den -= V * F * d.squaredNorm();  // same row: P x = x
        }
    g_flat_ = g.norm();
    den_flat_ = den;
  }

  double sigma_, adhesion_, coef_, rho0_, h_;
  double offset_;  ///< dx/2: from the surface row to the surface the particles fill
  double g_flat_ = 0.0, den_flat_ = 0.0;
  std::vector<Vec> g_, n_;      ///< colour gradient, outward unit normal (0 off the surface row)
  std::vector<double> kappa_;   ///< curvature of the surface row, 1/m
  std::vector<double> w_, wk_;  ///< surface-row weight in [0, 1]; the same where kappa_ is set, else 0
};

}  // namespace splat
