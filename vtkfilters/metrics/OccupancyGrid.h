#pragma once
// A 2D occupancy grid on the substrate plane (cells of one particle spacing), holding per
// cell whether particles project into it and the highest particle top above it.
#include <cstddef>
#include <vector>

#include "metrics/FrameDroplets.h"
#include "metrics/SubstrateFrame.h"

namespace splat::metrics {

class OccupancyGrid {
 public:
  /// A grid whose cell centres fall on the projected particles' lattice, with `padding` empty
  /// rings of cells around the bounding box (needed by closing).
  static OccupancyGrid covering(const FrameDroplets& set, const std::vector<std::size_t>& members,
                                const SubstrateFrame& frame, double cell, std::size_t padding);

  void deposit(double u, double v, double top);
  /// 3x3 closing (dilate, then erode) and filling of enclosed holes: a splat made of
  /// particles about one spacing apart leaves empty cells that belong to the footprint.
  void closeAndFillHoles();

  std::size_t nx() const { return nx_; }
  std::size_t ny() const { return ny_; }
  bool filled(std::size_t i, std::size_t j) const { return filled_[j * nx_ + i] != 0; }
  bool hasParticles(std::size_t i, std::size_t j) const { return count_[j * nx_ + i] > 0; }
  double top(std::size_t i, std::size_t j) const { return top_[j * nx_ + i]; }
  double centreU(std::size_t i) const { return u0_ + (static_cast<double>(i) + 0.5) * cell_; }
  double centreV(std::size_t j) const { return v0_ + (static_cast<double>(j) + 0.5) * cell_; }

 private:
  std::vector<char> dilate(const std::vector<char>& in) const;
  std::vector<char> erode(const std::vector<char>& in) const;

  double u0_ = 0.0, v0_ = 0.0;   ///< lower corner of the grid
  double cell_ = 1.0;            ///< cell edge
  std::size_t nx_ = 0, ny_ = 0;  ///< cells along t1 and t2
  std::vector<char> filled_;     ///< footprint membership
  std::vector<int> count_;       ///< particles per cell
  std::vector<double> top_;      ///< highest particle top per cell
};

}  // namespace splat::metrics
