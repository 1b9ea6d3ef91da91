// Two-phase Stefan problem (Neumann) against a cold isothermal wall (docs/validation.md): the enthalpy
// rule with conduction, YSZ on a 500 K wall and an aluminium-like metal on a 300 K wall.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "ThermalScenes.h"

namespace splat::thermal {
namespace {

/// A liquid column `height` tall at T_liquid on an isothermal wall at T_wall, `width` dx wide (periodic
/// in x), the cubic spline at h = h_ratio dx, every particle held still.
struct StefanColumn {
  double dx, W;
  std::unique_ptr<Solver2> sim;
  StefanColumn(const Material& m, double T_wall, double T_liquid, double dx_, double height, double h_ratio,
               double width)
      : dx(dx_), W(width * dx_) {
    Case c = heatOnlyCase(dx);
    c.material = m;
    c.physics.phase = PhaseModelType::Enthalpy;
    c.numerics.smoothing_ratio = h_ratio;
    FluidBox col;
    col.min = {-0.5 * W, 0, 0};
    col.max = {0.5 * W, 0, height};
    col.temperature = T_liquid;
    c.fluid_boxes.push_back(col);
    c.substrate.enabled = true;
    c.substrate.thermal = SubstrateThermal::Isothermal;
    c.substrate.temperature = T_wall;
    c.substrate.length = W;
    sim = frozenColumn(c, W);
  }
  /// The front at time t: the solidified thickness sum (1 - f) dx^2 / W.
  double frontAt(double t) {
    runTo(*sim, t);
    const auto& ps = sim->particles();
    const auto& f = ps.fields.values(ps.fields.find("LiquidFraction"));
    double s = 0.0;
    for (std::size_t i = 0; i < ps.fluidCount(); ++i) s += (1.0 - f[i]) * dx * dx / W;
    return s;
  }
};

/// Worst relative front error over 10-100 us.
double stefanError(const Material& m, double T_wall, double T_liquid, double dx, double height,
                   double* s100) {
  StefanColumn col(m, T_wall, T_liquid, dx, height, 1.0, 8);
  const Neumann exact{m, T_wall, T_liquid};
  double worst = 0.0;
  for (double t = 10e-6; t <= 100e-6 + 1e-12; t += 10e-6) {
    const double s = col.frontAt(t);
    const double se = exact.front(t);
    worst = std::max(worst, std::abs(s - se) / se);
    if (s100) *s100 = s;
  }
  std::printf("%s: lambda %.4f, s(100 us) exact %.3f um, SPH %.3f um, worst error over 10-100 us %.2f %%\n",
              m.name.c_str(), exact.lambda(), 1e6 * exact.front(100e-6), s100 ? 1e6 * *s100 : 0.0,
              100 * worst);
  return worst;
}

Material aluminium() {
  Material al;
  al.name = "aluminium";
  al.density = 2700;
  al.conductivity_solid = 211;
  al.conductivity_liquid = 91;
  al.specific_heat_solid = 1190;
  al.specific_heat_liquid = 1180;
  al.melting_temperature = 933.5;
  al.latent_heat = 3.97e5;
  return al;
}

TEST(Stefan, YszOn500KWallFrontWithin5Percent) {
  const Material ysz;
  const Neumann n{ysz, 500.0, 3000.0};
  EXPECT_NEAR(n.lambda(), 0.78, 0.03);  // YSZ on a 500 K wall: about 0.8, s(100 us) about 12 um
  EXPECT_NEAR(n.front(100e-6), 12e-6, 0.6e-6);
  double s = 0;
  EXPECT_LT(stefanError(ysz, 500.0, 3000.0, 0.75e-6, 50e-6, &s), 0.05);
}

TEST(Stefan, AluminiumOn300KWallFrontWithin5Percent) {
  const Material al = aluminium();
  double s = 0;
  EXPECT_LT(stefanError(al, 300.0, 1000.0, 4e-6, 480e-6, &s), 0.05);
}

/// The front's lag behind Neumann, s_exact(t) - s(t), averaged over t = 10, 20, 30, 40 us, for the
/// cubic spline at h = h_ratio dx on a column 16 dx wide (periodic in x: at least 3 supports).
double meanFrontLag(const Material& m, double T_wall, double T_liquid, double dx, double h_ratio,
                    double height) {
  StefanColumn col(m, T_wall, T_liquid, dx, height, h_ratio, 16);
  const Neumann exact{m, T_wall, T_liquid};
  double lag = 0.0;
  int n = 0;
  for (double t = 10e-6; t <= 40e-6 + 1e-12; t += 10e-6, ++n) lag += exact.front(t) - col.frontAt(t);
  return lag / n;
}

// The front error's bias (issue 13, item 3): the front lags Neumann by a fixed distance, about half a
// smoothing length, from the first wall rows -- the isothermal wall particles hold T_wall down to 2h
// under the interface, and the kernel sum sees the wall's temperature smeared over its support. The
// relative error is then about -delta/s(t): it falls as t^-1/2 at one resolution and linearly with h
// at one time. The discrete problem is self-similar (dx/2 at t/4 is dx at t), so a fixed time on a
// finer ladder is a later time on a coarser one. Aluminium on 300 K at h = 2 dx (the reference case's
// h/dx), dx = 8, 4, 2 um, a 200 um column (the front reaches 74 um at 40 us, the liquid's thermal
// layer 34 um above it): the lag is 0.3-0.6 h at each, and falls by 1.5x or more per halving.
TEST(Stefan, FrontLagsByAboutHalfASmoothingLengthAndConverges) {
  const Material al = aluminium();
  double lags[3];
  const double dxs[3] = {8e-6, 4e-6, 2e-6};
  for (int k = 0; k < 3; ++k) lags[k] = meanFrontLag(al, 300.0, 1000.0, dxs[k], 2.0, 200e-6);
  const double p = std::log((lags[0] - lags[1]) / (lags[1] - lags[2])) / std::log(2.0);
  std::printf(
      "aluminium, h = 2 dx: mean front lag over 10-40 us %.3f / %.3f / %.3f um (%.2f / %.2f / %.2f h) "
      "at dx = 8 / 4 / 2 um; ratios %.2f, %.2f; observed order %.2f\n",
      1e6 * lags[0], 1e6 * lags[1], 1e6 * lags[2], lags[0] / (2 * dxs[0]), lags[1] / (2 * dxs[1]),
      lags[2] / (2 * dxs[2]), lags[0] / lags[1], lags[1] / lags[2], p);
  for (int k = 0; k < 3; ++k) {
    EXPECT_GT(lags[k] / (2 * dxs[k]), 0.25) << k;
    EXPECT_LT(lags[k] / (2 * dxs[k]), 0.65) << k;
  }
  EXPECT_GE(lags[0] / lags[1], 1.5);
  EXPECT_GE(lags[1] / lags[2], 1.5);
}

}  // namespace
}  // namespace splat::thermal
