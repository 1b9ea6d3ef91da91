#pragma once
// The delta-SPH density diffusion of Molteni & Colagrossi (2009), a term of the continuity rate
// between fluid particles:
//   D_i = 2 delta h c0 sum_j (rho_i - rho_j) V_j x_ij . grad_i W_ij / (r^2 + eta^2),  V_j = m_j/rho_j.
namespace splat {

class DeltaSphDiffusion {
 public:
  DeltaSphDiffusion(double delta, double h, double c0) : coef_(2.0 * delta * h * c0), eta2_(0.01 * h * h) {}
  bool on() const { return coef_ > 0.0; }
  /// The pair's contribution to D_i (F: grad_i W_ij = F x_ij).
  double pair(double rhoi, double rhoj, double mj, double F, double r2) const {
    return coef_ * (rhoi - rhoj) * (mj / rhoj) * F * r2 / (r2 + eta2_);
  }

 private:
  double coef_, eta2_;
};

}  // namespace splat
