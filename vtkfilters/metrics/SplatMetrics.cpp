#include "metrics/SplatMetrics.h"

#include <cmath>
#include <limits>

namespace splat::metrics {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

std::vector<char> depositMask(const FrameDroplets& set, const std::vector<int>& labels,
                              const FragmentResult& fragments) {
  // With the Ejected array the solver's rule for physics.stop_when_solid (in the box over the
  // substrate and, once the splat is frozen, chained to it by kernel supports).
  std::vector<char> mask(set.size(), 0);
  const auto& clusters = fragments.clusters;
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (set.ejectedKnown) {
      mask[i] = set.ejected[i] == 0;
    } else {
      const int l = labels[i];
      mask[i] = l >= 0 && static_cast<std::size_t>(l) < clusters.size() && clusters[l].touchesSubstrate;
    }
  }
  return mask;
}

MetricsRow computeMetrics(const FrameDroplets& set, const std::vector<int>& labels, const HeightStats& front,
                          const MetricsOptions& options) {
  MetricsRow row;
  row.time = set.info.time;
  row.step = set.info.step;
  row.fragments = analyzeFragments(set, labels, options.fragments);
  row.footprint = computeFootprint(set, row.fragments.mainMembers, options.footprint);
  row.flatteningRatio =
      set.info.dropletDiameter > 0.0 ? row.footprint.effectiveDiameter / set.info.dropletDiameter : kNaN;
  double m = 0.0;
  std::array<double, 3> c{0.0, 0.0, 0.0};
  for (std::size_t i : row.fragments.mainMembers) {
    m += set.mass[i];
    for (int k = 0; k < 3; ++k) c[k] += set.mass[i] * set.point(i)[k];
  }
  for (int k = 0; k < 3; ++k) row.centroid[k] = m > 0.0 ? c[k] / m : kNaN;
  row.phases = computePhaseFractions(set);
  const std::vector<char> deposit = depositMask(set, labels, row.fragments);
  const auto& clusters = row.fragments.clusters;
  for (std::size_t i = 0; i < set.size(); ++i)
    if (deposit[i]) {
      ++row.deposit;
      if (set.phase[i] != 0) ++row.depositUnsolid;
      const int l = labels[i];
      if (l >= 0 && static_cast<std::size_t>(l) < clusters.size() && clusters[l].touchesSubstrate) {
        ++row.splat;
        if (set.phase[i] != 0) ++row.splatUnsolid;
      }
    }
  row.front = front;
  row.spreadingSpeed = kNaN;
  return row;
}

double spreadingSpeed(double t, double d, double tPrev, double dPrev) {
  return t > tPrev ? (d - dPrev) / (t - tPrev) : kNaN;
}

void setSpreadingSpeed(MetricsRow& row, const MetricsRow* previous) {
  row.spreadingSpeed = previous ? spreadingSpeed(row.time, row.footprint.effectiveDiameter, previous->time,
                                                 previous->footprint.effectiveDiameter)
                                : kNaN;
}

std::vector<std::pair<std::string, double>> metricsColumns(const MetricsRow& r) {
  const Footprint& f = r.footprint;
  return {
      {"Time", r.time},
      {"Step", static_cast<double>(r.step)},
      {"EffectiveDiameter", f.effectiveDiameter},
      {"FlatteningRatio", r.flatteningRatio},
      {"MajorAxis", f.majorAxis},
      {"MinorAxis", f.minorAxis},
      {"AspectRatio", f.aspectRatio},
      {"MajorAxisAngle", f.majorAxisAngleDeg},
      {"MaxThickness", f.maxThickness},
      {"MeanThickness", f.meanThickness},
      {"FootprintArea", f.area},
      {"CentroidX", r.centroid[0]},
      {"CentroidY", r.centroid[1]},
      {"CentroidZ", r.centroid[2]},
      {"SolidMassFraction", r.phases.solid},
      {"MushyMassFraction", r.phases.mushy},
      {"LiquidMassFraction", r.phases.liquid},
      {"MushyParticles", static_cast<double>(r.phases.mushyCount)},
      {"LiquidParticles", static_cast<double>(r.phases.liquidCount)},
      {"FrontHeightMin", r.front.min},
      {"FrontHeightMean", r.front.mean},
      {"FrontHeightMax", r.front.max},
      {"SpreadingSpeed", r.spreadingSpeed},
      {"Fragments", static_cast<double>(r.fragments.ejecta)},
      {"EjectedMassFraction", r.fragments.ejectedMassFraction},
      {"DebrisMassFraction", r.fragments.debrisMassFraction},
      {"SauterMeanDiameter", r.fragments.sauterMeanDiameter},
      {"Splashed", r.fragments.splashed ? 1.0 : 0.0},
      {"MainSplatParticles", static_cast<double>(r.fragments.mainMembers.size())},
      {"MainTouchesSubstrate", r.fragments.mainTouchesSubstrate ? 1.0 : 0.0},
      {"DepositParticles", static_cast<double>(r.deposit)},
      {"DepositUnsolidParticles", static_cast<double>(r.depositUnsolid)},
      {"SplatParticles", static_cast<double>(r.splat)},
      {"SplatUnsolidParticles", static_cast<double>(r.splatUnsolid)},
      {"DropletMass", r.fragments.dropletMass},
  };
}

std::vector<std::string> metricsColumnNames() {
  std::vector<std::string> names;
  for (const auto& c : metricsColumns(MetricsRow{})) names.push_back(c.first);
  return names;
}

}  // namespace splat::metrics
