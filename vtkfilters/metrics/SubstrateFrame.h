#pragma once
// Orthonormal axes attached to the substrate: t1 along the tangential impact direction
// (+x projected onto the plane), t2 = n x t1, n the substrate normal.
#include <array>

#include "metrics/FrameDroplets.h"

namespace splat::metrics {

using Vec3 = std::array<double, 3>;

double dot(const Vec3& a, const Vec3& b);
Vec3 cross(const Vec3& a, const Vec3& b);
Vec3 normalized(const Vec3& a);  ///< throws std::invalid_argument for a zero vector

class SubstrateFrame {
 public:
  explicit SubstrateFrame(const FrameInfo& info);

  double height(const double* p) const;  ///< signed distance above the substrate plane
  double u(const double* p) const;       ///< coordinate along t1
  double v(const double* p) const;       ///< coordinate along t2
  /// The point origin + u t1 + v t2 + z n.
  Vec3 toWorld(double u, double v, double z) const;

  const Vec3& origin() const { return origin_; }
  const Vec3& t1() const { return t1_; }
  const Vec3& t2() const { return t2_; }
  const Vec3& normal() const { return n_; }

 private:
  Vec3 origin_;  ///< a point of the substrate plane
  Vec3 t1_;      ///< tangential impact direction
  Vec3 t2_;      ///< perpendicular in-plane direction
  Vec3 n_;       ///< unit normal pointing into the droplet side
};

}  // namespace splat::metrics
