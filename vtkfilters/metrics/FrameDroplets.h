#pragma once
// The droplet particles of one frame, VTK-free, as the metric algorithms read them
// (docs/output-format.md: positions in metres, substrate plane through SubstrateOrigin).
#include <array>
#include <cstddef>
#include <vector>

namespace splat::metrics {

/// Frame-level values from the frame's field data (docs/output-format.md).
struct FrameInfo {
  int dimension = 3;  ///< 2 (x-z plane) or 3
  double time = 0.0;  ///< s
  long step = 0;
  double spacing = 0.0;          ///< initial particle spacing dx, m
  double smoothingLength = 0.0;  ///< h, m
  double dropletDiameter = 0.0;  ///< d, m
  double impactAngleDeg = 90.0;  ///< impact angle theta from the substrate normal, degrees (ImpactAngle)
  std::array<double, 3> substrateOrigin{0.0, 0.0, 0.0};
  std::array<double, 3> substrateNormal{0.0, 0.0, 1.0};
};

/// Droplet particles (Kind == 0) as structure of arrays; substrate particles are not included.
struct FrameDroplets {
  FrameInfo info;
  std::vector<double> position;        ///< 3 x N, m
  std::vector<double> mass;            ///< kg (per unit depth in 2D)
  std::vector<double> density;         ///< kg/m^3
  std::vector<double> liquidFraction;  ///< 0..1
  std::vector<int> phase;              ///< 0 solid, 1 mushy, 2 liquid
  std::vector<int> ejected;            ///< 1: frozen ejecta (the frame's Ejected array; 0 without it)
  bool ejectedKnown = false;           ///< the frame has the Ejected array (the solver's deposit rule)

  std::size_t size() const { return mass.size(); }
  const double* point(std::size_t i) const { return position.data() + 3 * i; }
  /// Appends one particle; used by the adaptors and the tests.
  void add(const std::array<double, 3>& x, double m, double rho, double lf, int ph, int ej = 0) {
    position.insert(position.end(), x.begin(), x.end());
    mass.push_back(m);
    density.push_back(rho);
    liquidFraction.push_back(lf);
    phase.push_back(ph);
    ejected.push_back(ej);
  }
  /// The particles [first, first + keep.size()) with keep[i - first] set (a rank's share of a mask
  /// computed on the gathered set), with the same frame info.
  FrameDroplets subset(const std::vector<char>& keep, std::size_t first = 0) const {
    FrameDroplets out;
    out.info = info;
    out.ejectedKnown = ejectedKnown;
    for (std::size_t i = 0; i < size(); ++i)
      if (i + first < keep.size() && keep[i + first]) {
        const double* x = point(i);
        out.add({x[0], x[1], x[2]}, mass[i], density[i], liquidFraction[i], phase[i], ejected[i]);
      }
    return out;
  }
};

}  // namespace splat::metrics
