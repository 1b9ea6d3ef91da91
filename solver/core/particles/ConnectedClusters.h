#pragma once
// Connected components of a point set under a link distance (friends-of-friends): two points are in
// the same cluster when a chain of points joins them with every link shorter than `link`. Union-find
// (path halving, union by size; Tarjan 1975) over a hashed uniform cell grid of cell size `link`, so
// each point is compared only with the 27 cells around it: expected O(N).
// The probes of a coherent film read it (particles/ImpactMetrics.h): a sheet that tears shows up as
// more than one cluster long before it shows up in a spread factor.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace splat {

/// A label per point and the size and mass of each cluster.
struct ClusterLabels {
  /// Per point, in 0 .. count() - 1, numbered by first appearance in point order.
  std::vector<int> label;
  std::vector<std::size_t> size;  ///< points per cluster
  std::vector<double> mass;       ///< mass per cluster (the sum of its points' masses)

  std::size_t count() const { return size.size(); }
  double totalMass() const { return std::accumulate(mass.begin(), mass.end(), 0.0); }
  /// The cluster of largest mass (-1 when there are no points).
  int heaviest() const {
    if (mass.empty()) return -1;
    return static_cast<int>(std::max_element(mass.begin(), mass.end()) - mass.begin());
  }
};

namespace detail {

/// Disjoint sets with path halving and union by size.
class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n), size_(n, 1) {
    std::iota(parent_.begin(), parent_.end(), 0u);
  }
  std::uint32_t find(std::uint32_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a == b) return;
    if (size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
  }

 private:
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint32_t> size_;
};

/// A cell's integer coordinates packed into one key (21 bits per axis, offset to stay positive).
inline std::uint64_t cellKey(std::int64_t i, std::int64_t j, std::int64_t k) {
  constexpr std::int64_t kOffset = 1 << 20;
  constexpr std::uint64_t kMask = (1u << 21) - 1;
  return ((static_cast<std::uint64_t>(i + kOffset) & kMask) << 42) |
         ((static_cast<std::uint64_t>(j + kOffset) & kMask) << 21) |
         (static_cast<std::uint64_t>(k + kOffset) & kMask);
}

}  // namespace detail

/// Clusters of the points `positions` (3 per point, x y z; 2D data has y = 0) joined by links of
/// length < `link`; masses: one per point (empty: every point weighs 1).
/// Throws std::invalid_argument for link <= 0, a mass array of the wrong length, or a point set
/// spanning more than 2^20 link lengths from its first point along an axis.
inline ClusterLabels connectedClusters(const std::vector<double>& positions,
                                       const std::vector<double>& masses, double link) {
  if (!(link > 0.0)) throw std::invalid_argument("connectedClusters: link must be > 0");
  if (positions.size() % 3 != 0) throw std::invalid_argument("connectedClusters: 3 coordinates per point");
  const std::size_t n = positions.size() / 3;
  if (!masses.empty() && masses.size() != n)
    throw std::invalid_argument("connectedClusters: one mass per point");
  ClusterLabels out;
  out.label.assign(n, -1);
  if (n == 0) return out;

  // Cells of side `link` relative to the first point: linked points lie in the same or adjacent cells.
  std::vector<std::int64_t> cell(3 * n);
  for (std::size_t p = 0; p < n; ++p)
    for (int a = 0; a < 3; ++a) {
      const double c = std::floor((positions[3 * p + a] - positions[a]) / link);
      if (std::abs(c) >= (1 << 20))
        throw std::invalid_argument("connectedClusters: points span too many cells");
      cell[3 * p + a] = static_cast<std::int64_t>(c);
    }
  // Compressed cell lists: cell index per key, then the points of each cell contiguously.
  std::unordered_map<std::uint64_t, std::uint32_t> index;
  index.reserve(n);
  std::vector<std::uint32_t> cell_of(n);
  for (std::size_t p = 0; p < n; ++p) {
    const auto key = detail::cellKey(cell[3 * p], cell[3 * p + 1], cell[3 * p + 2]);
    cell_of[p] = index.emplace(key, static_cast<std::uint32_t>(index.size())).first->second;
  }
  std::vector<std::uint32_t> start(index.size() + 1, 0), members(n);
  for (std::size_t p = 0; p < n; ++p) ++start[cell_of[p] + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t p = 0; p < n; ++p) members[fill[cell_of[p]]++] = static_cast<std::uint32_t>(p);

  detail::UnionFind sets(n);
  const double link2 = link * link;
  for (std::size_t p = 0; p < n; ++p) {
    const double* xp = &positions[3 * p];
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj)
        for (int dk = -1; dk <= 1; ++dk) {
          const auto it =
              index.find(detail::cellKey(cell[3 * p] + di, cell[3 * p + 1] + dj, cell[3 * p + 2] + dk));
          if (it == index.end()) continue;
          for (std::uint32_t s = start[it->second]; s < start[it->second + 1]; ++s) {
            const std::uint32_t q = members[s];
            if (q <= p) continue;  // each pair once
            const double* xq = &positions[3 * q];
            const double r2 = (xp[0] - xq[0]) * (xp[0] - xq[0]) + (xp[1] - xq[1]) * (xp[1] - xq[1]) +
                              (xp[2] - xq[2]) * (xp[2] - xq[2]);
            if (r2 < link2) sets.unite(static_cast<std::uint32_t>(p), q);
          }
        }
  }

  // Labels numbered by first appearance, so that equal partitions give equal labels.
  std::vector<int> root_label(n, -1);
  for (std::size_t p = 0; p < n; ++p) {
    const std::uint32_t r = sets.find(static_cast<std::uint32_t>(p));
    if (root_label[r] < 0) {
      root_label[r] = static_cast<int>(out.size.size());
      out.size.push_back(0);
      out.mass.push_back(0.0);
    }
    const int l = root_label[r];
    out.label[p] = l;
    ++out.size[l];
    out.mass[l] += masses.empty() ? 1.0 : masses[p];
  }
  return out;
}

/// The fraction of the total mass in the heaviest cluster (1 for a single cluster, 0 for no points).
inline double largestClusterMassFraction(const ClusterLabels& c) {
  const double total = c.totalMass();
  return total > 0.0 ? c.mass[c.heaviest()] / total : 0.0;
}

/// The mass of the clusters that have no point within `wall_distance` of the plane z = 0
/// (|z| <= wall_distance): fluid that has left the wall (splashed or lifted-off sheets).
inline double detachedMass(const ClusterLabels& c, const std::vector<double>& positions,
                           double wall_distance) {
  if (positions.size() != 3 * c.label.size())
    throw std::invalid_argument("detachedMass: positions do not match the labels");
  std::vector<char> touches(c.count(), 0);
  for (std::size_t p = 0; p < c.label.size(); ++p)
    if (std::abs(positions[3 * p + 2]) <= wall_distance) touches[c.label[p]] = 1;
  double m = 0.0;
  for (std::size_t k = 0; k < c.count(); ++k)
    if (!touches[k]) m += c.mass[k];
  return m;
}

}  // namespace splat
