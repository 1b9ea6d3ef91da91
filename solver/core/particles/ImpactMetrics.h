#pragma once
// The reduced quantities of an impact that a VOF reference is compared with, from one sample of the
// fluid particles (one row of the curves over time): spread factor, mass near the wall, detached
// mass, coherence (largest cluster) and height. Positions in frame axes (sim/Simulation.h,
// FluidSample): the substrate is the plane z = 0, the spread is measured along x; 2D runs have y = 0.
#include <algorithm>
#include <stdexcept>
#include <utility>
#include <vector>

#include "particles/ConnectedClusters.h"

namespace splat {

/// The definitions' parameters; lengths in units of the particle spacing dx unless stated.
struct ImpactMetricOptions {
  double wet_band = 1.0;  ///< a particle is wet when its centre is at z <= wet_band dx
  /// m; when > 0 it replaces wet_band: a particle is wet when its cell [z - dx/2, z + dx/2] reaches into
  /// a first row of this height over the wall, z - dx/2 <= wet_cell (a VOF's first cell row). Unlike a
  /// band in units of dx it does not shrink under refinement, where the first particle row, spaced a
  /// little more than dx along the wall, would leave sub-particle gaps in the covered length.
  double wet_cell = 0.0;
  double near_wall_height = 20e-6;      ///< m: the near-wall mass is the mass at z < this height
  double link = 1.5;                    ///< cluster link distance (ConnectedClusters.h), x dx
  double detached_wall_distance = 1.5;  ///< a cluster is detached when no point is within this x dx of z = 0
};

/// One sample of the impact curves.
struct ImpactMetrics {
  /// x-extent of the wet particles from outer edge to outer edge: max x - min x + dx (a particle
  /// stands for a cell of width dx, so a single wet particle wets dx; 0 when none is wet).
  double wetted_length = 0.0;
  /// The length of the union of the intervals [x - dx/2, x + dx/2] of the wet particles: wetted
  /// length less the dry gaps (a rim that lifted off and landed again leaves a gap).
  double covered_length = 0.0;
  double spread_factor = 0.0;             ///< wetted_length / d
  double covered_spread_factor = 0.0;     ///< covered_length / d
  double near_wall_mass_fraction = 0.0;   ///< mass at z < near_wall_height over the total
  double detached_mass_fraction = 0.0;    ///< mass of detached clusters over the total
  double largest_cluster_fraction = 0.0;  ///< mass of the heaviest cluster over the total
  std::size_t clusters = 0;               ///< number of clusters (link: options.link dx)
  double max_height = 0.0;                ///< highest particle centre + dx/2 (the top of its cell), m
};

/// The impact curves' quantities of the fluid `positions` (3 per particle, frame axes) with `masses`
/// (one per particle), particle spacing dx and initial drop diameter d.
inline ImpactMetrics impactMetrics(const std::vector<double>& positions, const std::vector<double>& masses,
                                   double dx, double d, const ImpactMetricOptions& o = {}) {
  const std::size_t n = positions.size() / 3;
  if (positions.size() != 3 * n || masses.size() != n)
    throw std::invalid_argument("impactMetrics: 3 coordinates and one mass per particle");
  if (!(dx > 0.0) || !(d > 0.0)) throw std::invalid_argument("impactMetrics: dx and d must be > 0");
  ImpactMetrics r;
  if (n == 0) return r;

  double total = 0.0, near = 0.0, top = -1e300;
  std::vector<double> wet_x;
  for (std::size_t p = 0; p < n; ++p) {
    const double x = positions[3 * p], z = positions[3 * p + 2];
    total += masses[p];
    if (z < o.near_wall_height) near += masses[p];
    if (o.wet_cell > 0.0 ? z - 0.5 * dx <= o.wet_cell : z <= o.wet_band * dx) wet_x.push_back(x);
    top = std::max(top, z);
  }
  r.max_height = top + 0.5 * dx;
  r.near_wall_mass_fraction = near / total;

  if (!wet_x.empty()) {
    std::sort(wet_x.begin(), wet_x.end());
    r.wetted_length = wet_x.back() - wet_x.front() + dx;
    // Union of [x - dx/2, x + dx/2] over the sorted centres: a new interval starts after a gap > dx.
    double lo = wet_x.front() - 0.5 * dx, hi = wet_x.front() + 0.5 * dx;
    for (double x : wet_x) {
      if (x - 0.5 * dx > hi) {
        r.covered_length += hi - lo;
        lo = x - 0.5 * dx;
      }
      hi = x + 0.5 * dx;
    }
    r.covered_length += hi - lo;
  }
  r.spread_factor = r.wetted_length / d;
  r.covered_spread_factor = r.covered_length / d;

  const ClusterLabels c = connectedClusters(positions, masses, o.link * dx);
  r.clusters = c.count();
  r.largest_cluster_fraction = largestClusterMassFraction(c);
  r.detached_mass_fraction = detachedMass(c, positions, o.detached_wall_distance * dx) / total;
  return r;
}

}  // namespace splat
