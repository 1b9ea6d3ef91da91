// Connected clusters under a link distance (particles/ConnectedClusters.h) against a brute-force
// O(N^2) flood fill on random point sets, and the two helpers on hand-made sets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "particles/ConnectedClusters.h"

namespace splat {
namespace {

/// Labels by flood fill over all pairs, numbered by first appearance (as connectedClusters does).
std::vector<int> bruteForceLabels(const std::vector<double>& x, double link) {
  const std::size_t n = x.size() / 3;
  std::vector<int> label(n, -1);
  int next = 0;
  for (std::size_t s = 0; s < n; ++s) {
    if (label[s] >= 0) continue;
    std::vector<std::size_t> stack{s};
    label[s] = next;
    while (!stack.empty()) {
      const std::size_t p = stack.back();
      stack.pop_back();
      for (std::size_t q = 0; q < n; ++q) {
        if (label[q] >= 0) continue;
        double r2 = 0.0;
        for (int a = 0; a < 3; ++a) r2 += std::pow(x[3 * p + a] - x[3 * q + a], 2);
        if (r2 < link * link) {
          label[q] = next;
          stack.push_back(q);
        }
      }
    }
    ++next;
  }
  return label;
}

TEST(ConnectedClusters, MatchesBruteForceOnRandomPoints) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int dim : {2, 3}) {
    const std::size_t n = dim == 2 ? 600 : 800;
    std::vector<double> x(3 * n), m(n);
    for (std::size_t p = 0; p < n; ++p) {
      x[3 * p] = u(rng);
      x[3 * p + 1] = dim == 3 ? u(rng) : 0.0;  // 2D data: y = 0, as in FluidSample
      x[3 * p + 2] = u(rng);
      m[p] = 1.0 + 0.5 * u(rng);
    }
    // Link distances from nearly all singletons through the percolation threshold to one cluster.
    for (double link : {0.01, 0.05, 0.08, 0.1, 0.15, 0.3}) {
      const ClusterLabels c = connectedClusters(x, m, link);
      const std::vector<int> ref = bruteForceLabels(x, link);
      ASSERT_EQ(c.label, ref) << dim << "D, link " << link;
      const int count = *std::max_element(ref.begin(), ref.end()) + 1;
      ASSERT_EQ(c.count(), static_cast<std::size_t>(count));
      std::vector<std::size_t> size(count, 0);
      std::vector<double> mass(count, 0.0);
      for (std::size_t p = 0; p < n; ++p) ++size[ref[p]], mass[ref[p]] += m[p];
      EXPECT_EQ(c.size, size);
      for (int k = 0; k < count; ++k) EXPECT_NEAR(c.mass[k], mass[k], 1e-12 * mass[k]);
      std::printf("%dD, %zu points, link %.2f: %zu clusters, largest %.3f of the mass\n", dim, n, link,
                  c.count(), largestClusterMassFraction(c));
    }
  }
}

TEST(ConnectedClusters, LinkIsStrict) {
  // Two points exactly `link` apart are not linked; slightly closer they are.
  const std::vector<double> x = {0, 0, 0, 1.0, 0, 0};
  EXPECT_EQ(connectedClusters(x, {}, 1.0).count(), 2u);
  EXPECT_EQ(connectedClusters(x, {}, 1.0 + 1e-9).count(), 1u);
  EXPECT_TRUE(connectedClusters({}, {}, 1.0).label.empty());
  EXPECT_THROW(connectedClusters(x, {}, 0.0), std::invalid_argument);
  EXPECT_THROW(connectedClusters(x, {1.0}, 1.0), std::invalid_argument);
}

TEST(ConnectedClusters, LargestFractionAndDetachedMass) {
  // A row of 4 on the wall (z = 0.5, masses 1), a pair above it at z = 5 (masses 2) and a single
  // point at z = 1.2 (mass 1): link 1.1 gives three clusters.
  const std::vector<double> x = {0, 0, 0.5, 1, 0, 0.5, 2, 0, 0.5, 3, 0, 0.5, 0, 0, 5, 1, 0, 5, 10, 0, 1.2};
  const std::vector<double> m = {1, 1, 1, 1, 2, 2, 1};
  const ClusterLabels c = connectedClusters(x, m, 1.1);
  ASSERT_EQ(c.count(), 3u);
  EXPECT_EQ(c.label, (std::vector<int>{0, 0, 0, 0, 1, 1, 2}));
  EXPECT_DOUBLE_EQ(largestClusterMassFraction(c), 4.0 / 9.0);
  EXPECT_DOUBLE_EQ(detachedMass(c, x, 1.0), 5.0);  // the pair and the single point at 1.2 > 1.0
  EXPECT_DOUBLE_EQ(detachedMass(c, x, 1.5), 4.0);  // the point at 1.2 now touches
  EXPECT_DOUBLE_EQ(detachedMass(c, x, 0.4), 9.0);  // nothing is within 0.4 of the wall
}

}  // namespace
}  // namespace splat
