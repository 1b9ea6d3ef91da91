#include "metrics/CrossSection.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace splat::metrics {

SectionPlane sectionXX(const SubstrateFrame& frame, const Vec3& centroid) { return {centroid, frame.t2()}; }

SectionPlane sectionYY(const SubstrateFrame& frame, const Vec3& centroid) { return {centroid, frame.t1()}; }

SectionProfile computeSection(const FrameDroplets& set, const SectionPlane& plane, double halfWidth,
                              double binSize) {
  if (!(binSize > 0.0)) throw std::invalid_argument("section: the bin size must be positive");
  const SubstrateFrame frame(set.info);
  const Vec3 m = normalized(plane.normal);
  const Vec3 axisRaw = cross(m, frame.normal());
  if (std::sqrt(dot(axisRaw, axisRaw)) < 1e-6)
    throw std::invalid_argument("section: the plane is parallel to the substrate; give a vertical plane");
  SectionProfile s;
  s.axis = normalized(axisRaw);
  const double h0 = frame.height(plane.origin.data());
  for (int k = 0; k < 3; ++k) s.foot[k] = plane.origin[k] - h0 * frame.normal()[k];

  std::map<long, double> top;  // bin index -> highest top
  for (std::size_t i = 0; i < set.size(); ++i) {
    const double* p = set.point(i);
    const Vec3 d{p[0] - plane.origin[0], p[1] - plane.origin[1], p[2] - plane.origin[2]};
    if (std::abs(dot(d, m)) > halfWidth) continue;
    s.members.push_back(i);
    const double along = dot(d, s.axis);
    const long bin = static_cast<long>(std::floor(along / binSize + 0.5));
    const double t = frame.height(p) + 0.5 * set.info.spacing;
    auto it = top.find(bin);
    if (it == top.end())
      top.emplace(bin, t);
    else
      it->second = std::max(it->second, t);
  }
  for (const auto& [bin, t] : top) s.samples.push_back({static_cast<double>(bin) * binSize, t});
  return s;
}

}  // namespace splat::metrics
