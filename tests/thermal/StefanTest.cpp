// Two-phase Stefan problem (Neumann) against a cold isothermal wall (docs/validation.md): the enthalpy
// rule with conduction, YSZ on a 500 K wall and an aluminium-like metal on a 300 K wall.
#include <gtest/gtest.h>

#include <cstdio>

#include "ThermalScenes.h"

namespace splat::thermal {
namespace {

/// Worst relative front error over 10-100 us; the front is the solidified thickness sum (1 - f) dx^2 / W.
double stefanError(const Material& m, double T_wall, double T_liquid, double dx, double height,
                   double* s100) {
  Case c = heatOnlyCase(dx);
  c.material = m;
  c.physics.phase = PhaseModelType::Enthalpy;
  const double W = 8 * dx;
  FluidBox col;
  col.min = {-0.5 * W, 0, 0};
  col.max = {0.5 * W, 0, height};
  col.temperature = T_liquid;
  c.fluid_boxes.push_back(col);
  c.substrate.enabled = true;
  c.substrate.thermal = SubstrateThermal::Isothermal;
  c.substrate.temperature = T_wall;
  c.substrate.length = W;
  auto sim = frozenColumn(c, W);
  const Neumann exact{m, T_wall, T_liquid};
  const auto& ps = sim->particles();
  double worst = 0.0;
  for (double t = 10e-6; t <= 100e-6 + 1e-12; t += 10e-6) {
    runTo(*sim, t);
    const auto& f = ps.fields.values(ps.fields.find("LiquidFraction"));
    double s = 0.0;
    for (std::size_t i = 0; i < ps.fluidCount(); ++i) s += (1.0 - f[i]) * dx * dx / W;
    const double se = exact.front(t);
    worst = std::max(worst, std::abs(s - se) / se);
    if (s100) *s100 = s;
  }
  std::printf("%s: lambda %.4f, s(100 us) exact %.3f um, SPH %.3f um, worst error over 10-100 us %.2f %%\n",
              m.name.c_str(), exact.lambda(), 1e6 * exact.front(100e-6), s100 ? 1e6 * *s100 : 0.0,
              100 * worst);
  return worst;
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
  Material al;
  al.name = "aluminium";
  al.density = 2700;
  al.conductivity_solid = 211;
  al.conductivity_liquid = 91;
  al.specific_heat_solid = 1190;
  al.specific_heat_liquid = 1180;
  al.melting_temperature = 933.5;
  al.latent_heat = 3.97e5;
  double s = 0;
  EXPECT_LT(stefanError(al, 300.0, 1000.0, 4e-6, 480e-6, &s), 0.05);
}

}  // namespace
}  // namespace splat::thermal
