// Pair formulas of the heat and surface-tension models on hand-built particle pairs.
#include <gtest/gtest.h>

#include <cmath>

#include "kernel/CubicSpline.h"
#include "physics/heat/HeatPairs.h"
#include "physics/surface/PairForces.h"

namespace splat {
namespace {

TEST(HeatPairs, ConductanceIsTwiceTheHarmonicMean) {
  EXPECT_DOUBLE_EQ(pairConductance(2.0, 2.0, 1e-6, 0.0), 4.0);
  EXPECT_DOUBLE_EQ(pairConductance(1.0, 3.0, 1e-6, 0.0), 4.0 * 3.0 / 4.0);
  // a very poor conductor dominates: harmonic mean -> 2 k_min
  EXPECT_NEAR(pairConductance(1e-3, 1e3, 1e-6, 0.0), 4e-3, 1e-8);
  // R_c = 0 reproduces the plain formula through the series form as well
  const double r = 1.5e-6;
  EXPECT_NEAR(2.0 * r / (0.5 * r / 2.0 + 0.5 * r / 5.0), pairConductance(2.0, 5.0, r, 0.0), 1e-12);
}

TEST(HeatPairs, ContactResistanceAddsInSeries) {
  const double r = 1.5e-6, k = 2.0, Rc = 1e-6;  // r/k = 7.5e-7 m^2K/W: R_c larger than the material's
  const double C = pairConductance(k, k, r, Rc);
  // effective conductivity over the pair: r / (r/k + R_c)
  EXPECT_NEAR(C, 2.0 * r / (r / k + Rc), 1e-12);
  EXPECT_LT(C, pairConductance(k, k, r, 0.0));
  EXPECT_NEAR(pairConductance(k, k, r, 1e6), 0.0, 1e-11);
}

TEST(HeatPairs, PairExchangeIsAntisymmetricAndFlowsDownhill) {
  const CubicSpline<2> W(1.5e-6);
  const double r = 1.5e-6, r2 = r * r, eta2 = 0.01 * W.h() * W.h();
  const double mi = 5890 * 2.25e-12, mj = 1.2 * mi, rhoi = 5890, rhoj = 5800;
  const double C = pairConductance(2.0, 2.32, r, 0.0);
  const double Ti = 3000, Tj = 500;
  const double dui = heatPairFactor(mj, rhoi, rhoj, C, W.gradFactor(r), r2, eta2) * (Ti - Tj);
  const double duj = heatPairFactor(mi, rhoj, rhoi, C, W.gradFactor(r), r2, eta2) * (Tj - Ti);
  EXPECT_LT(dui, 0.0);  // the hot particle cools
  EXPECT_GT(duj, 0.0);
  EXPECT_NEAR(mi * dui + mj * duj, 0.0, 1e-12 * std::abs(mi * dui));
}

TEST(HeatPairs, ArtificialHeatVanishesWithoutCompression) {
  EXPECT_DOUBLE_EQ(artificialHeatQ(1.0, 1.0, 1.5e-6, 5890, 800, 0.0), 0.0);
  const double q = artificialHeatQ(1.0, 1.0, 1.5e-6, 5890, 800, -1e6);
  EXPECT_DOUBLE_EQ(q, 1.5e-6 * 5890 * 800 * 1e6 + 1.5e-6 * 1.5e-6 * 5890 * 1e12);
  EXPECT_DOUBLE_EQ(artificialHeatQ(1.0, 1.0, 1.5e-6, 5890, 800, 1e6), q);  // |div v|
  // Eq. 11: mean c_p times q_i + q_j
  EXPECT_DOUBLE_EQ(artificialHeatConductance(580, 713, 2.0, 3.0), 0.5 * (580 + 713) * 5.0);
}

TEST(SurfacePairs, CosineForceChangesSignAtAThirdOfItsRange) {
  const double R = 3e-6;
  EXPECT_GT(cosinePairForce(0.9e-6, R), 0.0);  // repulsive below R/3
  EXPECT_NEAR(cosinePairForce(1e-6, R), 0.0, 1e-12);
  EXPECT_LT(cosinePairForce(1.5e-6, R), 0.0);  // attractive beyond
  EXPECT_DOUBLE_EQ(cosinePairForce(3e-6, R), 0.0);
  // the potential is the integral of the force: -dphi/dr = F
  for (double r : {0.3e-6, 1.0e-6, 2.2e-6}) {
    const double e = 1e-10;
    const double dphi = (cosinePairPotential(r + e, R) - cosinePairPotential(r - e, R)) / (2 * e);
    EXPECT_NEAR(-dphi, cosinePairForce(r, R), 1e-5);
  }
}

TEST(SurfacePairs, CosineContinuumSigmaMatchesClosedForm) {
  // 2D: sigma = -n^2 int phi r^2 dr with phi = (2R/3pi)(-1 - sin(3 pi r/2R)):
  // int_0^R (1 + sin(a r)) r^2 dr, a = 3pi/2R, = R^3/3 + [2r sin/a^2 - (r^2/a - 2/a^3) cos ... ]
  const double R = 3e-6, dx = 1.5e-6, a = 1.5 * kPi / R;
  auto F = [&](double r) {  // antiderivative of r^2 sin(a r)
    return -r * r * std::cos(a * r) / a + 2 * r * std::sin(a * r) / (a * a) +
           2 * std::cos(a * r) / (a * a * a);
  };
  const double integral = R * R * R / 3.0 + F(R) - F(0);
  const double expect = (1.0 / (dx * dx * dx * dx)) * (2 * R / (3 * kPi)) * integral;
  EXPECT_NEAR(cosineContinuumSigma(2, R, dx), expect, 1e-6 * expect);
}

TEST(SurfacePairs, LennardJonesEq4) {
  const double s = 1.5e-6, eps = 1e-12;
  EXPECT_NEAR(ljPotential(s, s, eps), 0.0, 1e-24);
  const double rmin = std::pow(2.0, 1.0 / 6.0) * s;
  EXPECT_NEAR(ljPotential(rmin, s, eps), -eps, 1e-20);
  EXPECT_GT(ljPotential(0.9 * s, s, eps), 0.0);
  EXPECT_NEAR(ljPotential(std::sqrt(2.0) * s, s, eps), -0.4375 * eps, 1e-20);
}

}  // namespace
}  // namespace splat
