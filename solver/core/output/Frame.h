#pragma once
// A VTK-free snapshot of the particles in frame axes, as the writer exports it (docs/output-format.md).
#include <string>
#include <vector>

#include "particles/ArrayType.h"

namespace splat {

/// A named array; values are stored as double and converted by the writer to `type`.
struct NamedArray {
  std::string name;
  int components = 1;
  ArrayType type = ArrayType::Float64;
  std::vector<double> values;  ///< components x tuples, interleaved

  std::size_t tuples() const { return components ? values.size() / components : 0; }
};

/// One output frame: positions (3 per point, metres, frame axes: z up, 2D in x-z), point data, field data.
struct Frame {
  double time = 0.0;
  long step = 0;
  std::vector<double> points;          ///< 3 x N
  std::vector<NamedArray> point_data;  ///< Velocity, Density, Pressure, ... (contract order)
  std::vector<NamedArray> field_data;  ///< TimeValue, Step, Dimension, ...

  std::size_t size() const { return points.size() / 3; }
  const NamedArray* pointArray(const std::string& name) const {
    for (const auto& a : point_data)
      if (a.name == name) return &a;
    return nullptr;
  }
  const NamedArray* fieldArray(const std::string& name) const {
    for (const auto& a : field_data)
      if (a.name == name) return &a;
    return nullptr;
  }
};

/// Reduced quantities per output (diagnostics.csv).
struct Diagnostics {
  double time = 0.0;
  long step = 0;
  double dt = 0.0;
  double mass = 0.0;               ///< droplet/fluid mass, kg (per unit depth in 2D)
  double momentum[3] = {0, 0, 0};  ///< frame axes
  double kinetic_energy = 0.0;     ///< J
  double internal_energy = 0.0;    ///< J (thermal + latent, relative to 0 K solid)
  double total_energy = 0.0;       ///< kinetic + internal (+ heat taken by the substrate when tracked)
  double substrate_heat = 0.0;     ///< heat that left the fluid into an isothermal substrate, J
  double max_speed = 0.0;          ///< m/s
  double solid_fraction = 0.0;     ///< mass fractions of the fluid
  double mushy_fraction = 0.0;
  double liquid_fraction = 1.0;
};

}  // namespace splat
