#include "metrics/FragmentAnalysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "metrics/Constants.h"
#include "metrics/SubstrateFrame.h"

namespace splat::metrics {
namespace {
double equivalentDiameter(double volume, int dimension) {
  return dimension == 2 ? std::sqrt(4.0 * volume / kPi) : std::cbrt(6.0 * volume / kPi);
}
}  // namespace

FragmentResult analyzeFragments(const FrameDroplets& set, const std::vector<int>& labels,
                                const FragmentOptions& options) {
  if (labels.size() != set.size())
    throw std::invalid_argument("fragments: " + std::to_string(labels.size()) + " labels for " +
                                std::to_string(set.size()) + " particles");
  const double contact = options.contactHeight > 0.0 ? options.contactHeight : set.info.spacing;
  const SubstrateFrame frame(set.info);
  FragmentResult r;
  int maxLabel = -1;
  for (int l : labels) {
    if (l < 0) throw std::invalid_argument("fragments: negative cluster label");
    maxLabel = std::max(maxLabel, l);
  }
  r.clusters.resize(static_cast<std::size_t>(maxLabel + 1));
  for (std::size_t k = 0; k < r.clusters.size(); ++k) r.clusters[k].label = static_cast<int>(k);
  for (std::size_t i = 0; i < set.size(); ++i) {
    ClusterSummary& c = r.clusters[static_cast<std::size_t>(labels[i])];
    ++c.particles;
    c.mass += set.mass[i];
    c.volume += set.density[i] > 0.0 ? set.mass[i] / set.density[i] : 0.0;
    // Frozen ejecta (the solver's Ejected flag) do not make a cluster part of the substrate: a lamella that
    // slides off the substrate's end piles up there, frozen as it leaves the box, in a column that touches
    // the substrate's edge and would be taken for the splat (the 2D 75 deg run: 308 particles, one cell
    // wide).
    if (frame.height(set.point(i)) <= contact && !(set.ejectedKnown && set.ejected[i] != 0))
      c.touchesSubstrate = true;
    r.dropletMass += set.mass[i];
  }
  // Main splat: most massive cluster touching the substrate, else the most massive one.
  double best = -1.0;
  for (const auto& c : r.clusters)
    if (c.touchesSubstrate && c.mass > best) {
      best = c.mass;
      r.mainLabel = c.label;
    }
  r.mainTouchesSubstrate = r.mainLabel >= 0;
  if (!r.mainTouchesSubstrate)
    for (const auto& c : r.clusters)
      if (c.particles > 0 && c.mass > best) {
        best = c.mass;
        r.mainLabel = c.label;
      }

  double ejectedMass = 0.0, debrisMass = 0.0, d3 = 0.0, d2 = 0.0;
  for (auto& c : r.clusters) {
    c.equivalentDiameter = equivalentDiameter(c.volume, set.info.dimension);
    if (c.label == r.mainLabel || c.particles == 0) continue;
    if (c.particles >= static_cast<std::size_t>(options.minFragmentParticles)) {
      ++r.ejecta;
      ejectedMass += c.mass;
      d3 += std::pow(c.equivalentDiameter, 3);
      d2 += std::pow(c.equivalentDiameter, 2);
    } else {
      debrisMass += c.mass;
    }
  }
  if (r.mainLabel >= 0)
    for (std::size_t i = 0; i < set.size(); ++i)
      if (labels[i] == r.mainLabel) r.mainMembers.push_back(i);
  if (r.dropletMass > 0.0) {
    r.ejectedMassFraction = ejectedMass / r.dropletMass;
    r.debrisMassFraction = debrisMass / r.dropletMass;
  }
  r.sauterMeanDiameter = d2 > 0.0 ? d3 / d2 : std::numeric_limits<double>::quiet_NaN();
  r.splashed = r.ejectedMassFraction > options.splashThreshold;
  return r;
}

}  // namespace splat::metrics
