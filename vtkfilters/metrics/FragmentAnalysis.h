#pragma once
// Main splat, ejecta and the splash verdict from cluster labels of the droplet particles
// (docs/metrics.md, "Fragments and splash").
#include <cstddef>
#include <vector>

#include "metrics/FrameDroplets.h"

namespace splat::metrics {

struct FragmentOptions {
  double contactHeight = 0.0;     ///< a cluster touches the substrate if a particle is this low (default: dx)
  int minFragmentParticles = 5;   ///< smaller detached clusters are debris, not ejecta
  double splashThreshold = 0.01;  ///< splash if ejected mass / droplet mass exceeds this
};

struct ClusterSummary {
  int label = -1;
  std::size_t particles = 0;
  double mass = 0.0;
  double volume = 0.0;              ///< sum m/rho (m^2 per depth in 2D)
  double equivalentDiameter = 0.0;  ///< sphere (3D) or circle (2D) of the same volume
  bool touchesSubstrate = false;    ///< a particle not marked Ejected is within contactHeight of it
};

struct FragmentResult {
  int mainLabel = -1;                    ///< label of the main splat (-1: no particles)
  bool mainTouchesSubstrate = false;     ///< false before impact: the main cluster is then the largest one
  std::vector<std::size_t> mainMembers;  ///< particle indices of the main splat
  std::vector<ClusterSummary> clusters;  ///< every cluster, by label
  int ejecta = 0;                        ///< detached clusters with >= minFragmentParticles
  double dropletMass = 0.0;              ///< total droplet mass
  double ejectedMassFraction = 0.0;      ///< ejecta mass / droplet mass
  double debrisMassFraction = 0.0;       ///< mass in detached clusters below the size limit
  double sauterMeanDiameter = 0.0;       ///< D32 = sum d^3 / sum d^2 over the ejecta (NaN if none)
  bool splashed = false;                 ///< ejectedMassFraction > splashThreshold
};

/// `labels[i]` is the cluster of particle i (0..K-1, from a Euclidean clustering with link length
/// about 1.5 dx). The main splat is the most massive cluster touching the substrate.
FragmentResult analyzeFragments(const FrameDroplets& set, const std::vector<int>& labels,
                                const FragmentOptions& options);

}  // namespace splat::metrics
