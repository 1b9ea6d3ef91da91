#include "metrics/SubstrateFrame.h"

#include <cmath>
#include <stdexcept>

namespace splat::metrics {

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Vec3 normalized(const Vec3& a) {
  const double n = std::sqrt(dot(a, a));
  if (!(n > 0.0)) throw std::invalid_argument("zero-length direction vector");
  return {a[0] / n, a[1] / n, a[2] / n};
}

SubstrateFrame::SubstrateFrame(const FrameInfo& info)
    : origin_(info.substrateOrigin), n_(normalized(info.substrateNormal)) {
  // Tangential impact direction: +x projected onto the plane (contract); +y if x is the normal.
  Vec3 x{1.0, 0.0, 0.0};
  if (std::abs(dot(x, n_)) > 0.999) x = {0.0, 1.0, 0.0};
  const double xn = dot(x, n_);
  t1_ = normalized({x[0] - xn * n_[0], x[1] - xn * n_[1], x[2] - xn * n_[2]});
  t2_ = cross(n_, t1_);
}

double SubstrateFrame::height(const double* p) const {
  return (p[0] - origin_[0]) * n_[0] + (p[1] - origin_[1]) * n_[1] + (p[2] - origin_[2]) * n_[2];
}
double SubstrateFrame::u(const double* p) const {
  return (p[0] - origin_[0]) * t1_[0] + (p[1] - origin_[1]) * t1_[1] + (p[2] - origin_[2]) * t1_[2];
}
double SubstrateFrame::v(const double* p) const {
  return (p[0] - origin_[0]) * t2_[0] + (p[1] - origin_[1]) * t2_[1] + (p[2] - origin_[2]) * t2_[2];
}

Vec3 SubstrateFrame::toWorld(double a, double b, double z) const {
  Vec3 r;
  for (int k = 0; k < 3; ++k) r[k] = origin_[k] + a * t1_[k] + b * t2_[k] + z * n_[k];
  return r;
}

}  // namespace splat::metrics
