// Footprint geometry against exact disks, ellipses and strips (docs/metrics.md, "Footprint").
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "SyntheticParticles.h"
#include "metrics/Footprint.h"
#include "metrics/SplatMetrics.h"

namespace splat::metrics {
namespace {

using splat::testing::addBlock;
using splat::testing::addEllipse;
using splat::testing::frameInfo;

std::vector<std::size_t> all(const FrameDroplets& s) {
  std::vector<std::size_t> v(s.size());
  std::iota(v.begin(), v.end(), 0);
  return v;
}

TEST(Footprint, FilledDiskGivesFlatteningRatioWithin2Percent) {
  const double dx = 1e-6, d = 20e-6, R = 15 * dx;  // D = 30 dx, xi = 1.5
  FrameDroplets s;
  s.info = frameInfo(3, dx, d);
  addEllipse(s, R, R, 0.0, 3);
  const std::vector<int> labels(s.size(), 0);
  const MetricsRow row = computeMetrics(s, labels, heightStats({}), MetricsOptions{});
  EXPECT_NEAR(row.footprint.effectiveDiameter / (2 * R), 1.0, 0.02);
  EXPECT_NEAR(row.flatteningRatio, 2 * R / d, 0.02 * 2 * R / d);
  EXPECT_NEAR(row.footprint.aspectRatio, 1.0, 0.02);
  EXPECT_NEAR(row.footprint.maxThickness, 3 * dx, 1e-12);
  EXPECT_NEAR(row.footprint.meanThickness, 3 * dx, 1e-12);
  EXPECT_NEAR(row.centroid[0], 0.0, 1e-12);
  EXPECT_NEAR(row.centroid[2], 1.5 * dx, 1e-12);
}

class EllipseOrientation : public ::testing::TestWithParam<double> {};

TEST_P(EllipseOrientation, AspectRatioAndDiameterWithin2Percent) {
  const double dx = 1e-6, a = 30 * dx, b = 18 * dx, angle = GetParam();  // b of 18 cells: digitisation < 1 %
  FrameDroplets s;
  s.info = frameInfo(3, dx, 20e-6);
  addEllipse(s, a, b, angle, 2, 3.3 * dx, -2.1 * dx);
  const Footprint f = computeFootprint(s, all(s), FootprintOptions{});
  EXPECT_NEAR(f.aspectRatio / (a / b), 1.0, 0.02) << "angle " << angle;
  EXPECT_NEAR(f.effectiveDiameter / (2 * std::sqrt(a * b)), 1.0, 0.02) << "angle " << angle;
  EXPECT_NEAR(f.majorAxis / (2 * a), 1.0, 0.02);
  EXPECT_NEAR(f.minorAxis / (2 * b), 1.0, 0.02);
  const double turn = std::remainder(f.majorAxisAngleDeg - angle, 180.0);  // axes are lines: mod 180
  EXPECT_NEAR(turn, 0.0, 2.0);
  EXPECT_GT(f.majorAxisAngleDeg, -90.0);
  EXPECT_LE(f.majorAxisAngleDeg, 90.0 + 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Angles, EllipseOrientation, ::testing::Values(0.0, 30.0, 45.0, 72.0, 90.0, 135.0));

TEST(Footprint, JitteredSingleLayerDiskIsClosedToItsArea) {
  // Particles one spacing apart leave empty cells; closing and hole filling recover the disk.
  const double dx = 1e-6, R = 16 * dx;
  FrameDroplets s;
  s.info = frameInfo(3, dx, 20e-6);
  addEllipse(s, R, R, 0.0, 1);
  splat::testing::jitterXY(s, 0.3 * dx, 7);
  const Footprint closed = computeFootprint(s, all(s), FootprintOptions{});
  EXPECT_NEAR(closed.effectiveDiameter / (2 * R), 1.0, 0.02);
  FootprintOptions open;
  open.closeGaps = false;
  const Footprint raw = computeFootprint(s, all(s), open);
  EXPECT_LT(raw.area, 0.95 * closed.area);  // the gaps are real: without closing about 7 % is missing
}

TEST(Footprint, TwoDimensionalFootprintIsItsLength) {
  const double dx = 2e-6;
  FrameDroplets s;
  s.info = frameInfo(2, dx, 40e-6);
  addBlock(s, {-10 * dx, 0.0, 0.5 * dx}, 40, 1, 4);  // 40 columns, 4 rows in the x-z plane
  const Footprint f = computeFootprint(s, all(s), FootprintOptions{});
  EXPECT_NEAR(f.effectiveDiameter, 40 * dx, 1e-12);
  EXPECT_NEAR(f.area, 40 * dx, 1e-12);
  EXPECT_TRUE(std::isnan(f.aspectRatio));
  EXPECT_TRUE(std::isnan(f.minorAxis));
  EXPECT_NEAR(f.maxThickness, 4 * dx, 1e-12);
}

TEST(Footprint, InclinedSubstrateUsesItsOwnAxes) {
  // The same disk on a substrate tilted about y by 30 deg: same D, thickness measured along n.
  const double dx = 1e-6, R = 12 * dx, t = 30.0 * splat::testing::kPi / 180.0;
  FrameDroplets flat;
  flat.info = frameInfo(3, dx, 20e-6);
  addEllipse(flat, R, R, 0.0, 2);
  FrameDroplets tilted = flat;
  tilted.info.substrateNormal = {std::sin(t), 0.0, std::cos(t)};
  for (std::size_t i = 0; i < tilted.size(); ++i) {
    const double x = flat.position[3 * i], z = flat.position[3 * i + 2];
    tilted.position[3 * i] = x * std::cos(t) + z * std::sin(t);
    tilted.position[3 * i + 2] = -x * std::sin(t) + z * std::cos(t);
  }
  const Footprint a = computeFootprint(flat, all(flat), FootprintOptions{});
  const Footprint b = computeFootprint(tilted, all(tilted), FootprintOptions{});
  EXPECT_NEAR(b.effectiveDiameter / a.effectiveDiameter, 1.0, 0.02);
  EXPECT_NEAR(b.maxThickness, 2 * dx, 1e-9);
}

}  // namespace
}  // namespace splat::metrics
