#include "case/QualityPreset.h"

#include <cstdio>

namespace splat {

const std::vector<std::string>& qualityPresetNames() {
  static const std::vector<std::string> names{"custom", "draft", "standard", "fine"};
  return names;
}

double qualityPresetSpacing(const std::string& name, int dimension) {
  const bool three = dimension == 3;
  if (name == "draft") return 3e-6;
  if (name == "standard") return three ? 2e-6 : 1.5e-6;
  if (name == "fine") return three ? 1.5e-6 : 0.75e-6;
  return 0.0;
}

std::vector<KeyOverride> qualityPresetKeys(const std::string& name, int dimension) {
  const double dx = qualityPresetSpacing(name, dimension);
  if (dx <= 0) return {};
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", dx);
  return {{"numerics.spacing", text}};
}

const QualityMeasurement* qualityMeasurement(const std::string& name, int dimension) {
  // docs/accuracy-speed/presets.json (bash scripts/accuracy_speed.sh, 2026-12-18): the reference case at
  // 45 deg to 10 us, one thread per run, on the 2-core reference machine.
  static const QualityMeasurement draft{
      3e-6, 4.33, 53.0e6, 1.87e6, {-0.598, 0.165, -0.335, -0.319}, {0.554, 0.120, 0.431, 0.065}, false};
  static const QualityMeasurement standard{
      1.5e-6, 34.8, 59.2e6, 4.29e6, {-0.506, 0.072, -0.405, -0.165}, {0.554, 0.120, 0.431, 0.065}, false};
  static const QualityMeasurement fine{
      0.75e-6, 435.0, 74.1e6, 11.2e6, {0, 0, 0, 0}, {0.554, 0.120, 0.431, 0.065}, true};
  if (dimension != 2) return nullptr;
  if (name == "draft") return &draft;
  if (name == "standard") return &standard;
  if (name == "fine") return &fine;
  return nullptr;
}

}  // namespace splat
