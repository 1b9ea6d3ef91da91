// Impact groups (seed paper Eqs. 14-18) against numbers derived by hand from the study's Table 1.
#include <gtest/gtest.h>

#include <cmath>

#include "case/ImpactNumbers.h"
#include "kernel/KernelConstants.h"

using namespace splat;

TEST(ImpactNumbers, ReferenceSceneNumbers) {
  Case c;  // default material is the study's YSZ
  c.droplet.diameter = 60e-6;
  c.droplet.speed = 80.0;
  c.droplet.impact_angle = 0.0;
  c.material.surface_tension = 0.5;
  const ImpactNumbers n = impactNumbers(c);
  EXPECT_NEAR(n.reynolds, 5890.0 * 60e-6 * 80.0 / 0.008, 1e-9);  // 3534
  EXPECT_NEAR(n.reynolds, 3534.0, 1.0);
  EXPECT_NEAR(n.weber, 4523.5, 0.5);
  EXPECT_NEAR(n.ohnesorge, 0.0190, 2e-4);
  EXPECT_NEAR(n.sommerfeld, std::sqrt(n.weber) * std::pow(n.reynolds, 0.25), 1e-9);
  EXPECT_TRUE(n.splash_predicted);
  EXPECT_NEAR(n.stefan, 580.0 * 2450.0 / 7.07e5, 1e-12);  // about 2.0
}

TEST(ImpactNumbers, CriticalAngleFollowsEq18NotTheStudysClaim) {
  Case c;
  c.material.surface_tension = 0.43;
  // Eq. 18 with the study's values: cos(theta_c) = 0.2287 sigma^0.4 -> 80.6 degrees for sigma = 0.43 N/m
  // (docs/physics-models.md, "Decisions").
  EXPECT_NEAR(impactNumbers(c).critical_angle * 180 / kPi, 80.6, 0.1);
  c.material.surface_tension = 17.5;  // the sigma that 44 degrees would need
  EXPECT_NEAR(impactNumbers(c).critical_angle * 180 / kPi, 44.0, 0.5);
  // At theta_c the Sommerfeld number is 58 (Eq. 17 boundary).
  c.droplet.impact_angle = impactNumbers(c).critical_angle;
  EXPECT_NEAR(impactNumbers(c).sommerfeld, 58.0, 1e-6);
}

TEST(ImpactNumbers, NormalComponentOnly) {
  Case c;
  c.droplet.impact_angle = kPi / 3;  // cos = 0.5
  const double re0 = 5890.0 * 60e-6 * 80.0 / 0.008;
  EXPECT_NEAR(impactNumbers(c).reynolds, 0.5 * re0, 1e-9);
  EXPECT_NEAR(impactNumbers(c).weber, 0.25 * 5890.0 * 60e-6 * 6400.0 / 0.45, 1e-6);
}
