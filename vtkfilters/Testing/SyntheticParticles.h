#pragma once
// Synthetic droplet particle sets with known geometry for the metric tests (VTK-free).
#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "metrics/Constants.h"
#include "metrics/FrameDroplets.h"

namespace splat::testing {

constexpr double kRho = 5890.0;  // YSZ density, kg/m^3
using metrics::kPi;

inline metrics::FrameInfo frameInfo(int dimension, double dx, double d) {
  metrics::FrameInfo info;
  info.dimension = dimension;
  info.spacing = dx;
  info.smoothingLength = 1.3 * dx;
  info.dropletDiameter = d;
  return info;
}

inline double particleMass(const metrics::FrameInfo& info) {
  return kRho * std::pow(info.spacing, info.dimension);
}

/// Lattice particles (i dx + cx, j dx + cy, (k + 1/2) dx) inside the ellipse with semi-axes a, b
/// rotated by angleDeg from x, `layers` high. Liquid unless `phase` says otherwise.
inline void addEllipse(metrics::FrameDroplets& s, double a, double b, double angleDeg, int layers,
                       double cx = 0.0, double cy = 0.0, int phase = 2) {
  const double dx = s.info.spacing, c = std::cos(angleDeg * kPi / 180.0),
               sn = std::sin(angleDeg * kPi / 180.0);
  const int n = static_cast<int>(std::ceil(std::max(a, b) / dx)) + 1;
  for (int k = 0; k < layers; ++k)
    for (int j = -n; j <= n; ++j)
      for (int i = -n; i <= n; ++i) {
        const double x = i * dx, y = j * dx;
        const double p = (x * c + y * sn) / a, q = (-x * sn + y * c) / b;
        if (p * p + q * q <= 1.0)
          s.add({x + cx, y + cy, (k + 0.5) * dx}, particleMass(s.info), kRho, phase == 2 ? 1.0 : 0.0, phase);
      }
}

/// A box of nx x ny x nz lattice particles with its first particle at `corner`.
inline void addBlock(metrics::FrameDroplets& s, const std::array<double, 3>& corner, int nx, int ny, int nz,
                     double lf = 1.0, int phase = 2) {
  const double dx = s.info.spacing;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        s.add({corner[0] + i * dx, corner[1] + j * dx, corner[2] + k * dx}, particleMass(s.info), kRho, lf,
              phase);
}

/// The part z >= 0 of a sphere of radius R centred at (0, 0, -z0), on the lattice of addEllipse.
inline void addSphericalCap(metrics::FrameDroplets& s, double R, double z0) {
  const double dx = s.info.spacing;
  const int n = static_cast<int>(std::ceil(R / dx)) + 1;
  for (int k = 0; (k + 0.5) * dx <= R - z0; ++k)
    for (int j = -n; j <= n; ++j)
      for (int i = -n; i <= n; ++i) {
        const double x = i * dx, y = j * dx, z = (k + 0.5) * dx;
        if (x * x + y * y + (z + z0) * (z + z0) <= R * R)
          s.add({x, y, z}, particleMass(s.info), kRho, 1.0, 2);
      }
}

/// Moves every particle by a uniform random offset in [-amp, amp] along x and y (fixed seed).
inline void jitterXY(metrics::FrameDroplets& s, double amp, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amp, amp);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.position[3 * i] += u(rng);
    s.position[3 * i + 1] += u(rng);
  }
}

}  // namespace splat::testing
