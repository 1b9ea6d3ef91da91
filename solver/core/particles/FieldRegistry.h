#pragma once
// Per-particle fields that physics models add at run time (temperature, energy, phase, ...).
// Each field is one contiguous array; every field is permuted with the particles on a re-sort,
// and exported fields are written into frames by name.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "particles/ArrayType.h"

namespace splat {

struct Field {
  std::string name;  ///< frame array name when exported (e.g. "Temperature")
  int components = 1;
  ArrayType export_type = ArrayType::Float64;
  bool exported = true;
  std::vector<double> values;  ///< components x particles, interleaved
};

class FieldRegistry {
 public:
  /// Adds a field (or returns the index of an existing one with the same name and shape).
  int add(const std::string& name, std::size_t particles, double initial = 0.0, int components = 1,
          ArrayType export_type = ArrayType::Float64, bool exported = true) {
    const int existing = find(name);
    if (existing >= 0) {
      if (fields_[existing].components != components)
        throw std::logic_error("field '" + name + "' registered twice with different components");
      return existing;
    }
    fields_.push_back(
        {name, components, export_type, exported, std::vector<double>(particles * components, initial)});
    return static_cast<int>(fields_.size()) - 1;
  }
  /// Index of the field called name, or -1.
  int find(const std::string& name) const {
    for (std::size_t k = 0; k < fields_.size(); ++k)
      if (fields_[k].name == name) return static_cast<int>(k);
    return -1;
  }
  Field& operator[](int k) { return fields_[k]; }
  const Field& operator[](int k) const { return fields_[k]; }
  std::vector<double>& values(int k) { return fields_[k].values; }
  const std::vector<double>& values(int k) const { return fields_[k].values; }
  std::size_t size() const { return fields_.size(); }
  std::vector<Field>& all() { return fields_; }
  const std::vector<Field>& all() const { return fields_; }

 private:
  std::vector<Field> fields_;
};

}  // namespace splat
