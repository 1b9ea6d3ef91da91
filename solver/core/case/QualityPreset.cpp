#include "case/QualityPreset.h"

#include <array>
#include <cstdio>
#include <limits>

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

namespace {

using Metrics = std::array<double, 5>;  // QualityMeasurement::error order
constexpr double na = std::numeric_limits<double>::quiet_NaN();

QualityMeasurement measured(double dx, double finest, double cpu, double memory, double disk,
                            const Metrics& error, const Metrics& noise) {
  QualityMeasurement m;
  m.spacing = dx;
  m.reference_spacing = finest;
  m.cpu_seconds = cpu;
  m.peak_memory_bytes = memory;
  m.disk_bytes = disk;
  for (std::size_t k = 0; k < error.size(); ++k) {
    m.error[k] = m.reference() ? na : error[k];
    m.noise[k] = noise[k];
  }
  return m;
}

}  // namespace

const QualityMeasurement* qualityMeasurement(const std::string& name, int dimension) {
  // docs/accuracy-speed/presets.json (bash scripts/accuracy_speed.sh, study 2d-ladder, 2026-12-22): the
  // reference case at 45 deg to 10 us, one thread per run, on the 2-core reference machine; errors against
  // the ladder's finest rung, dx = 0.375 um, which no preset names. 2D has no aspect ratio.
  static const Metrics noise2{0.521, 0.003, 0.356, 0.082, na};
  static const QualityMeasurement draft =
      measured(3e-6, 0.375e-6, 3.60, 54.5e6, 2.03e6, {-0.505, -0.040, -0.035, -0.410, na}, noise2);
  static const QualityMeasurement standard =
      measured(1.5e-6, 0.375e-6, 27.5, 61.4e6, 4.43e6, {-0.005, -0.213, 0.029, -0.303, na}, noise2);
  static const QualityMeasurement fine =
      measured(0.75e-6, 0.375e-6, 229.0, 78.1e6, 11.2e6, {0.075, -0.214, 0.113, -0.123, na}, noise2);
  // docs/accuracy-speed/presets-3d.json (study 3d-ladder, 2026-12-22): cases/ysz-3d-45deg.toml to 10 us, one
  // thread per run; errors against the ladder's finest rung, dx = 1.5 um, the `fine` preset itself, and the
  // noise of two runs at the case's dx = 2 um. The frozen layer is not measured in 3D. At 3 um the lamella
  // tears into a net, so the largest piece's aspect ratio is 14 times the splat's.
  static const Metrics noise3{0.0027, 0.00398, 0.00527, na, 0.00636};
  static const QualityMeasurement draft3 =
      measured(3e-6, 1.5e-6, 269.0, 357.6e6, 75.1e6, {-0.831, 0.0274, -0.545, na, 13.0}, noise3);
  static const QualityMeasurement standard3 =
      measured(2e-6, 1.5e-6, 1464.0, 655.3e6, 166.2e6, {-0.0145, -0.0116, -0.0136, na, -0.095}, noise3);
  static const QualityMeasurement fine3 = measured(1.5e-6, 1.5e-6, 4810.0, 1125e6, 298.6e6, {}, noise3);
  const bool three = dimension == 3;
  if (name == "draft") return three ? &draft3 : &draft;
  if (name == "standard") return three ? &standard3 : &standard;
  if (name == "fine") return three ? &fine3 : &fine;
  return nullptr;
}

}  // namespace splat
