// Thickness profile of a spherical cap (exact surface) and the X-X'/Y-Y' section axes.
#include <gtest/gtest.h>

#include <cmath>

#include "SyntheticParticles.h"
#include "metrics/CrossSection.h"
#include "metrics/SubstrateFrame.h"

namespace splat::metrics {
namespace {

TEST(CrossSection, SphericalCapThicknessProfileWithinOneSpacing) {
  const double dx = 1e-6, R = 20 * dx, z0 = 8 * dx;  // cap height 12 dx, foot radius sqrt(R^2 - z0^2)
  FrameDroplets s;
  s.info = splat::testing::frameInfo(3, dx, 20e-6);
  splat::testing::addSphericalCap(s, R, z0);
  const SubstrateFrame frame(s.info);
  const SectionProfile p = computeSection(s, sectionXX(frame, {0.0, 0.0, 3 * dx}), 0.65 * dx, dx);
  const double foot = std::sqrt(R * R - z0 * z0);
  ASSERT_GT(p.samples.size(), 30u);
  EXPECT_NEAR(p.axis[0], 1.0, 1e-12);
  int checked = 0;
  for (const auto& sample : p.samples) {
    if (std::abs(sample.position) > 0.9 * foot) continue;  // the rim is too steep for a bin
    const double exact = std::sqrt(R * R - sample.position * sample.position) - z0;
    EXPECT_NEAR(sample.thickness, exact, dx) << "at s = " << sample.position;
    ++checked;
  }
  EXPECT_GT(checked, 25);
  for (std::size_t i : p.members) EXPECT_LE(std::abs(s.point(i)[1]), 0.65 * dx);
}

TEST(CrossSection, SectionsFollowTheImpactDirection) {
  FrameDroplets s;
  s.info = splat::testing::frameInfo(3, 1e-6, 20e-6);
  const SubstrateFrame frame(s.info);
  const SectionPlane xx = sectionXX(frame, {1.0, 2.0, 3.0});
  const SectionPlane yy = sectionYY(frame, {1.0, 2.0, 3.0});
  EXPECT_NEAR(xx.normal[1], 1.0, 1e-12);  // X-X' contains x and z
  EXPECT_NEAR(yy.normal[0], 1.0, 1e-12);  // Y-Y' contains y and z
  splat::testing::addBlock(s, {0.0, 0.0, 0.5e-6}, 3, 3, 3);
  const SectionProfile p = computeSection(s, yy, 0.5e-6, 1e-6);
  EXPECT_NEAR(std::abs(p.axis[1]), 1.0, 1e-12);
  EXPECT_THROW(computeSection(s, {{0, 0, 0}, {0, 0, 1}}, 1e-6, 1e-6), std::invalid_argument);
}

}  // namespace
}  // namespace splat::metrics
