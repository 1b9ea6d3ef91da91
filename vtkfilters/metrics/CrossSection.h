#pragma once
// A vertical section of the splat: the particles in a slab around a plane and the thickness
// profile (top surface height vs position along the section line). docs/metrics.md, "Sections".
#include <cstddef>
#include <vector>

#include "metrics/FrameDroplets.h"
#include "metrics/SubstrateFrame.h"

namespace splat::metrics {

struct SectionPlane {
  Vec3 origin{0.0, 0.0, 0.0};  ///< a point of the plane (the splat centroid for X-X' and Y-Y')
  Vec3 normal{0.0, 1.0, 0.0};  ///< must not be parallel to the substrate normal
};

/// X-X' (through `centroid`, containing the tangential impact direction t1 and the normal) or
/// Y-Y' (containing t2 and the normal).
SectionPlane sectionXX(const SubstrateFrame& frame, const Vec3& centroid);
SectionPlane sectionYY(const SubstrateFrame& frame, const Vec3& centroid);

struct ProfileSample {
  double position = 0.0;   ///< signed coordinate along the section axis from the plane origin's foot
  double thickness = 0.0;  ///< top surface height above the substrate (particle top: centre + dx/2)
};

struct SectionProfile {
  Vec3 axis{1.0, 0.0, 0.0};            ///< in-plane direction of the profile, normal x substrate normal
  Vec3 foot{0.0, 0.0, 0.0};            ///< the plane origin projected onto the substrate
  std::vector<std::size_t> members;    ///< particles inside the slab
  std::vector<ProfileSample> samples;  ///< one per occupied bin, ordered by position
};

/// Particles with |(x - origin) . n_plane| <= halfWidth; profile bins of `binSize` centred on the
/// plane origin's foot. Throws std::invalid_argument for a plane parallel to the substrate.
SectionProfile computeSection(const FrameDroplets& set, const SectionPlane& plane, double halfWidth,
                              double binSize);

}  // namespace splat::metrics
