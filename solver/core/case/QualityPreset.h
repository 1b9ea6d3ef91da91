#pragma once
// Quality presets: `quality = "draft" | "standard" | "fine"` sets the particle spacing a case leaves
// unset -- a rung of the resolution ladder of `splatsph study`, whose measured error and cost on the
// reference case (cases/ysz-2d-45deg.toml, 45 deg, to 10 us) each preset quotes in `splatsph check`
// (docs/accuracy-speed.md; the numbers below are docs/accuracy-speed/presets.json, checked by the test
// QualityPreset.QuotesTheCommittedStudy). A preset fills in only keys the case and --set leave out, as
// the model presets do (case/ModelPreset.h).
#include <string>
#include <vector>

#include "case/CaseReader.h"

namespace splat {

/// The names `quality` accepts ("custom": no preset).
const std::vector<std::string>& qualityPresetNames();

/// The spacing of a preset in `dimension` (2D 3, 1.5, 0.75 um; 3D 3, 2, 1.5 um); 0 for "custom".
double qualityPresetSpacing(const std::string& name, int dimension);

/// The keys a preset sets, as --set would give them; empty for "custom" or an unknown name.
std::vector<KeyOverride> qualityPresetKeys(const std::string& name, int dimension);

/// What a preset was measured to cost and miss on its dimension's reference case (one thread, to 10 us;
/// 2D cases/ysz-2d-45deg.toml, 3D cases/ysz-3d-45deg.toml): each metric's relative error against the
/// finest rung of the study's ladder (2D 0.375 um, which no preset names; 3D 1.5 um, the `fine` preset
/// itself, whose own error is not measured), and one run's noise in it (the largest change two runs
/// perturbed by 1e-6 in the impact speed make, relative to the finest run's value). NaN: not measured.
struct QualityMeasurement {
  double spacing = 0.0;
  double reference_spacing = 0.0;  ///< the finest rung the errors are against
  double cpu_seconds = 0.0;        ///< one thread, the reference case to 10 us
  double peak_memory_bytes = 0.0;
  double disk_bytes = 0.0;
  /// xi final, xi max, deposited mass fraction, frozen-layer thickness at 10 us, footprint aspect ratio.
  double error[5] = {0, 0, 0, 0, 0};
  double noise[5] = {0, 0, 0, 0, 0};
  /// The finest rung itself: its error is not measured.
  bool reference() const { return spacing == reference_spacing; }
};
/// The metrics of QualityMeasurement::error, as docs/accuracy-speed/presets*.json name them.
const char* const kQualityMetrics[5] = {"flattening_ratio_final", "flattening_ratio_max",
                                        "deposited_mass_fraction", "frozen_layer", "aspect_ratio_final"};
/// The same metrics as `splatsph check` names them.
const char* const kQualityMetricLabels[5] = {"xi final", "xi max", "deposited mass", "frozen layer at 10 us",
                                             "aspect ratio"};
/// The measurement of a preset in `dimension`; nullptr for "custom".
const QualityMeasurement* qualityMeasurement(const std::string& name, int dimension);

}  // namespace splat
