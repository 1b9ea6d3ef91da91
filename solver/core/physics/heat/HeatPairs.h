#pragma once
// Pair formulas of the heat models, on plain numbers so they can be tested on hand-built pairs.
//
// Cleary & Monaghan (1999) conduction, the default heat model (docs/physics-models.md, "Decisions"):
//   du_i/dt = sum_j m_j 4 k_i k_j / (rho_i rho_j (k_i + k_j)) (T_i - T_j) x_ij . grad_i W_ij / (r^2 + eta^2)
// With a thermal contact resistance R_c (m^2 K/W) between i and j the two half-distances and the
// resistance add in series: 4 k_i k_j/(k_i + k_j) = 2 r / (r/2k_i + r/2k_j) becomes
// 2 r / (r/2k_i + r/2k_j + R_c).
//
// The study's artificial heat, Eqs. 7-11 (Fulk; modified to temperature differences):
//   q_i = alpha h rho_i c_i |div v_i| + beta h^2 rho_i |div v_i|^2   (c_i: sound speed, as in Monaghan's q)
// Eq. 10 as printed lacks m_j and one density; the dimensionally consistent form used here is
// conduction with the pair conductivity k_ij = c_p,ij (q_i + q_j)/2, c_p,ij = (c_p,i + c_p,j)/2 (Eq. 11):
//   du_i/dt = sum_j m_j 2 k_ij / (rho_i rho_j) (T_i - T_j) x_ij . grad_i W_ij / (r^2 + eta^2).
// It vanishes where div v = 0: not physical conduction (docs/physics-models.md, "Decisions").

namespace splat {

/// 4 k_i k_j/(k_i + k_j), or with a contact resistance the series form above (r = |x_ij| > 0).
inline double pairConductance(double ki, double kj, double r, double contact_resistance) {
  if (contact_resistance <= 0.0) return 4.0 * ki * kj / (ki + kj);
  return 2.0 * r / (0.5 * r / ki + 0.5 * r / kj + contact_resistance);
}

/// The series form with the interface at fraction `frac_i` of r from particle i (a fluid particle
/// facing the substrate plane z = 0: frac_i = z_i/(z_i - z_j)): 2 r/(frac_i r/k_i + (1 - frac_i) r/k_j +
/// R_c). k_j <= 0 stands for an isothermal wall: its side adds no resistance (the wall surface is at T_j), so
/// the wall temperature holds at the plane z = 0 rather than at the wall particle's centre.
inline double interfaceConductance(double ki, double kj, double r, double frac_i, double contact_resistance) {
  const double wall_side = kj > 0.0 ? (1.0 - frac_i) * r / kj : 0.0;
  return 2.0 * r / (frac_i * r / ki + wall_side + contact_resistance);
}

/// The common pair factor: du_i/dt contribution = factor (T_i - T_j) with
/// factor = m_j C_ij/(rho_i rho_j) x_ij.grad_i W/(r^2 + eta^2) = m_j C_ij F r^2 /(rho_i rho_j (r^2 + eta^2)),
/// F = gradFactor(r) (negative), so heat flows from hot to cold.
inline double heatPairFactor(double mj, double rhoi, double rhoj, double conductance, double gradFactor,
                             double r2, double eta2) {
  return mj * conductance * gradFactor * r2 / (rhoi * rhoj * (r2 + eta2));
}

/// q of Eq. 7 (units of a dynamic viscosity, kg/(m s)).
inline double artificialHeatQ(double alpha, double beta, double h, double rho, double sound_speed,
                              double div_v) {
  const double a = div_v < 0.0 ? -div_v : div_v;
  return alpha * h * rho * sound_speed * a + beta * h * h * rho * a * a;
}

/// The pair conductivity 2 k_ij of the artificial heat: c_p,ij (q_i + q_j), Eqs. 8 and 11.
inline double artificialHeatConductance(double cpi, double cpj, double qi, double qj) {
  return 0.5 * (cpi + cpj) * (qi + qj);
}

}  // namespace splat
