// The impact curves' definitions (particles/ImpactMetrics.h) on hand-made point sets whose answers
// can be counted by hand.
#include <gtest/gtest.h>

#include <vector>

#include "particles/ImpactMetrics.h"

namespace splat {
namespace {

constexpr double kDx = 1.0e-6;

/// Appends a 2D particle (frame axes: y = 0) at (x, z) in units of dx.
void add(std::vector<double>& x, std::vector<double>& m, double px, double pz, double mass = 1.0) {
  x.insert(x.end(), {px * kDx, 0.0, pz * kDx});
  m.push_back(mass);
}

TEST(ImpactMetrics, ContiguousRowOnTheWall) {
  // 10 particles at z = dx/2, x = 0 .. 9 dx: wetted = covered = 10 dx; one cluster, nothing detached.
  std::vector<double> x, m;
  for (int i = 0; i < 10; ++i) add(x, m, i, 0.5);
  const ImpactMetrics r = impactMetrics(x, m, kDx, 5 * kDx);
  EXPECT_DOUBLE_EQ(r.wetted_length, 10 * kDx);
  EXPECT_DOUBLE_EQ(r.covered_length, 10 * kDx);
  EXPECT_DOUBLE_EQ(r.spread_factor, 2.0);
  EXPECT_DOUBLE_EQ(r.covered_spread_factor, 2.0);
  EXPECT_EQ(r.clusters, 1u);
  EXPECT_DOUBLE_EQ(r.largest_cluster_fraction, 1.0);
  EXPECT_DOUBLE_EQ(r.detached_mass_fraction, 0.0);
  EXPECT_DOUBLE_EQ(r.near_wall_mass_fraction, 1.0);
  EXPECT_DOUBLE_EQ(r.max_height, 1.0 * kDx);
}

TEST(ImpactMetrics, GapsCountInWettedButNotInCoveredLength) {
  // Wet centres at x = 0, 1, 2 and 6, 7 (dx); a particle at x = 4, z = 1.5 dx is above the wet band.
  std::vector<double> x, m;
  for (double px : {0.0, 1.0, 2.0, 6.0, 7.0}) add(x, m, px, 0.5);
  add(x, m, 4.0, 1.5);
  const ImpactMetrics r = impactMetrics(x, m, kDx, 4 * kDx);
  EXPECT_DOUBLE_EQ(r.wetted_length, 8 * kDx);   // -0.5 .. 7.5
  EXPECT_DOUBLE_EQ(r.covered_length, 5 * kDx);  // [-0.5, 2.5] and [5.5, 7.5]
  EXPECT_DOUBLE_EQ(r.spread_factor, 2.0);
  EXPECT_DOUBLE_EQ(r.covered_spread_factor, 1.25);
  // Overlapping intervals (centres 0.5 dx apart) merge: 0 .. 1 in steps of 0.5 covers 2 dx.
  std::vector<double> y, n;
  for (double px : {0.0, 0.5, 1.0}) add(y, n, px, 0.0);
  EXPECT_DOUBLE_EQ(impactMetrics(y, n, kDx, kDx).covered_length, 2 * kDx);
  // The band is a parameter: with 2 dx the particle at z = 1.5 dx is wet and closes part of the gap.
  ImpactMetricOptions o;
  o.wet_band = 2.0;
  EXPECT_DOUBLE_EQ(impactMetrics(x, m, kDx, 4 * kDx, o).covered_length, 6 * kDx);
}

TEST(ImpactMetrics, WetCellIsAFixedHeightTheParticleCellReachesInto) {
  // wet_cell = 0.94 dx (a VOF's first cell row): the cell [z - dx/2, z + dx/2] of the particle at
  // z = 1.2 dx reaches to 0.7 dx (wet), that of z = 1.5 dx only to 1.0 dx (dry). The centre band
  // (z <= 1.0 dx) would count neither.
  std::vector<double> x, m;
  add(x, m, 0.0, 0.5);
  add(x, m, 1.0, 1.2);
  add(x, m, 2.0, 1.5);
  add(x, m, 3.0, 0.5);
  EXPECT_DOUBLE_EQ(impactMetrics(x, m, kDx, 4 * kDx).covered_length, 2 * kDx);
  ImpactMetricOptions o;
  o.wet_cell = 0.94 * kDx;
  EXPECT_DOUBLE_EQ(impactMetrics(x, m, kDx, 4 * kDx, o).covered_length, 3 * kDx);
  // The height is in metres, not in units of the spacing: with cells of 2 dx, z = 1.9 dx reaches down
  // to 0.9 dx (wet) and z = 2.4 dx only to 1.4 dx (dry).
  std::vector<double> y, n;
  add(y, n, 0.0, 1.9);
  add(y, n, 4.0, 2.4);
  const ImpactMetrics r = impactMetrics(y, n, 2 * kDx, 4 * kDx, o);
  EXPECT_DOUBLE_EQ(r.covered_length, 2 * kDx);  // one wet particle, one cell of 2 dx
}

TEST(ImpactMetrics, DetachedDropletNearWallMassAndHeight) {
  // A wall row of 4 (mass 1 each) and a 2-particle droplet at z = 30 dx (mass 2 each): dx = 1 um,
  // so the droplet is above the 20 um near-wall height and 28.5 dx from the row.
  std::vector<double> x, m;
  for (int i = 0; i < 4; ++i) add(x, m, i, 0.5);
  add(x, m, 1.0, 30.0, 2.0);
  add(x, m, 2.0, 30.0, 2.0);
  const ImpactMetrics r = impactMetrics(x, m, kDx, 2 * kDx);
  EXPECT_EQ(r.clusters, 2u);
  EXPECT_DOUBLE_EQ(r.largest_cluster_fraction, 0.5);
  EXPECT_DOUBLE_EQ(r.detached_mass_fraction, 0.5);
  EXPECT_DOUBLE_EQ(r.near_wall_mass_fraction, 0.5);
  EXPECT_DOUBLE_EQ(r.max_height, 30.5 * kDx);
  EXPECT_DOUBLE_EQ(r.wetted_length, 4 * kDx);
  // A droplet within the detachment distance of the wall is attached: lower it to z = 1.4 dx
  // (1.5 dx above the row would link it to the row, so move it along x out of reach first).
  x[3 * 4] = x[3 * 5] = 20 * kDx;
  x[3 * 5] = 21 * kDx;
  x[3 * 4 + 2] = x[3 * 5 + 2] = 1.4 * kDx;
  const ImpactMetrics low = impactMetrics(x, m, kDx, 2 * kDx);
  EXPECT_EQ(low.clusters, 2u);
  EXPECT_DOUBLE_EQ(low.detached_mass_fraction, 0.0);
  ImpactMetricOptions o;
  o.detached_wall_distance = 1.0;
  EXPECT_DOUBLE_EQ(impactMetrics(x, m, kDx, 2 * kDx, o).detached_mass_fraction, 0.5);
}

}  // namespace
}  // namespace splat
