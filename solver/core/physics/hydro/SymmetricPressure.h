#pragma once
// The study's pressure term, Eq. 2: a_i -= sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij.
// By default a wall only pushes: in a fluid-wall pair negative pressures count as 0, so that tension
// (a free-surface deficit of summation density, a rebounding drop) never pulls fluid into the
// substrate. numerics.wall_tension = true: the pair carries the fluid's tension as a wetted wall does
// (the tension is bounded by numerics.cavitation_pressure). Without it the film that the impact's rarefaction
// puts under tension lifts off the substrate (docs/physics-models.md, "Coherent film").
// numerics.pressure_term = "tensile_control": the tensile instability control of Sun et al. (2018,
// CPC 224:63): a bulk particle under tension uses |p_i| in its own share, (|p_i|/rho_i^2 + p_j/rho_j^2),
// so that tension pulls particles towards the tension-free state instead of pairing them; near the
// free surface (SurfaceIndicator < 0.75, ParticleShifting.h) the conservative form stays.
#include <algorithm>
#include <vector>

#include "case/Case.h"
#include "physics/PairLoop.h"
#include "physics/TaitEos.h"
#include "physics/hydro/FreeSurfaceRegion.h"
#include "physics/hydro/MomentumTerm.h"

namespace splat {

template <int D, class K>
class SymmetricPressure : public MomentumTerm<D> {
 public:
  static constexpr double kBulk = kBulkLambda;  ///< SurfaceIndicator from which a particle is in the bulk

  void configure(const Case& c, const TaitEos&, const K&) {
    this->on = c.numerics.pressure_term == PressureTerm::Symmetric ||
               c.numerics.pressure_term == PressureTerm::TensileControl;
    tensile_control_ = c.numerics.pressure_term == PressureTerm::TensileControl;
    wall_floor_ = c.numerics.wall_tension ? -1e300 : 0.0;
  }
  void prepare(const MomentumInputs<D>& in) {
    const auto& ps = in.ps;
    pr2_.resize(ps.size());  // once per particle, not per pair
    forEachParticle(0, static_cast<long>(ps.size()),
                    [&](std::size_t j) { pr2_[j] = ps.p[j] / (ps.rho[j] * ps.rho[j]); });
    own_ = &pr2_;
    if (!tensile_control_) return;
    const int f = ps.fields.find("SurfaceIndicator");
    if (f < 0) return;  // validation requires the shifting model; without it the form is the symmetric one
    const auto& lambda = ps.fields.values(f);
    own2_.resize(ps.fluidCount());
    forEachParticle(0, static_cast<long>(ps.fluidCount()),
                    [&](std::size_t i) { own2_[i] = lambda[i] >= kBulk ? std::abs(pr2_[i]) : pr2_[i]; });
    own_ = &own2_;
  }
  SPLAT_INLINE void pair(const MomentumPair<D>& p, double& s, VecD<D>&) const {
    if (!p.wall) {
      s += (*own_)[p.i] + pr2_[p.j];
      return;
    }
    s += std::max(pr2_[p.i], wall_floor_) + std::max(pr2_[p.j], wall_floor_);
  }

 private:
  bool tensile_control_ = false;
  double wall_floor_ = 0.0;   ///< lowest p/rho^2 a fluid-wall pair uses
  std::vector<double> pr2_;   ///< p/rho^2
  std::vector<double> own2_;  ///< particle i's share with the tensile control
  const std::vector<double>* own_ = &pr2_;
};

}  // namespace splat
