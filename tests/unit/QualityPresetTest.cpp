// The quality presets (case/QualityPreset.h): what `splatsph check` quotes for each is the committed
// study's measurement (docs/accuracy-speed/presets.json, written by scripts/accuracy_speed_report.py):
// a rerun of the study that moves a number makes this test name it.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "CheckReport.h"
#include "case/CaseReader.h"
#include "case/QualityPreset.h"

namespace splat {
namespace {

TEST(QualityPreset, QuotesTheCommittedStudy) {
  for (int dim : {2, 3}) {
    const std::string file = dim == 2 ? "presets.json" : "presets-3d.json";
    std::ifstream in(std::string(SPLAT_SOURCE_DIR) + "/docs/accuracy-speed/" + file);
    ASSERT_TRUE(in) << "docs/accuracy-speed/" << file
                    << " is missing (bash scripts/accuracy_speed.sh writes it)";
    const nlohmann::json j = nlohmann::json::parse(in);
    int checked = 0;
    double finest = 0.0;
    for (const auto& p : j["presets"])
      if (p["run"] == j["finest"].get<std::string>()) finest = p["spacing"].get<double>();
    for (const auto& p : j["presets"]) {
      const std::string name = std::to_string(dim) + "D " + p["preset"].get<std::string>();
      const QualityMeasurement* m = qualityMeasurement(p["preset"], dim);
      ASSERT_NE(m, nullptr) << name;
      EXPECT_DOUBLE_EQ(m->spacing, p["spacing"].get<double>()) << name;
      EXPECT_DOUBLE_EQ(qualityPresetSpacing(p["preset"], dim), m->spacing) << name;
      if (finest > 0) {
        EXPECT_DOUBLE_EQ(m->reference_spacing, finest) << name;
      }
      // The quoted values are rounded to 3 significant digits.
      auto near = [&](double quoted, double measured, const std::string& what) {
        EXPECT_NEAR(quoted, measured, 5e-3 * std::abs(measured) + 1e-3) << name << ": " << what;
      };
      near(m->cpu_seconds, p["cpu_time_s"].get<double>(), "CPU time");
      near(m->peak_memory_bytes, p["peak_memory_bytes"].get<double>(), "peak memory");
      near(m->disk_bytes, p["disk_bytes"].get<double>(), "disk");
      EXPECT_EQ(m->reference(), p["run"] == j["finest"].get<std::string>()) << name;
      for (int k = 0; k < 5; ++k) {
        const std::string key = kQualityMetrics[k];
        const nlohmann::json none;
        const auto& e = p["error_vs_finest"].contains(key) ? p["error_vs_finest"][key] : none;
        const auto& n = p["noise_floor_relative"].contains(key) ? p["noise_floor_relative"][key] : none;
        if (m->reference() || e.is_null()) {
          EXPECT_TRUE(std::isnan(m->error[k])) << name << ": " << key << " is not measured";
        } else {
          near(m->error[k], e.get<double>(), "error of " + key);
        }
        if (!n.is_null()) near(m->noise[k], n.get<double>(), "noise of " + key);
      }
      ++checked;
    }
    EXPECT_EQ(checked, 3) << file;
  }
  EXPECT_EQ(qualityMeasurement("custom", 2), nullptr);
  EXPECT_EQ(qualityMeasurement("custom", 3), nullptr);
}

TEST(QualityPreset, CheckPrintsThePresetsMeasurementOrWhyItDoesNotApply) {
  RunEstimate e;
  std::ostringstream draft, overridden, three;
  printCheckReport(draft, readCaseString("name = \"t\"\nquality = \"draft\"\n", "t.toml"), e, false);
  EXPECT_NE(draft.str().find("quality               \"draft\": dx = 3 um; on the 2D reference case"),
            std::string::npos)
      << draft.str();
  EXPECT_NE(draft.str().find("measured error against dx = 0.375 um (one run's noise):\n"), std::string::npos)
      << draft.str();
  EXPECT_NE(draft.str().find("xi final -50 % (52.1 %), xi max -4 % (0.3 %),\n"), std::string::npos)
      << draft.str();
  EXPECT_EQ(draft.str().find("aspect ratio"), std::string::npos) << "not measured in 2D\n" << draft.str();
  printCheckReport(
      overridden, readCaseString("name = \"t\"\nquality = \"draft\"\n[numerics]\nspacing = 2e-6\n", "t.toml"),
      e, false);
  EXPECT_NE(overridden.str().find("\"draft\" (dx = 3 um) is not used: the case sets numerics.spacing"),
            std::string::npos)
      << overridden.str();
  printCheckReport(three, readCaseString("name = \"t\"\nquality = \"fine\"\ndimension = 3\n", "t.toml"), e,
                   false);
  EXPECT_NE(three.str().find("\"fine\": dx = 1.5 um; on the 3D reference case"), std::string::npos)
      << three.str();
  EXPECT_NE(three.str().find("the study's finest run: its own error is not measured"), std::string::npos)
      << three.str();
  std::ostringstream standard3;
  printCheckReport(
      standard3, readCaseString("name = \"t\"\nquality = \"standard\"\ndimension = 3\n", "t.toml"), e, false);
  EXPECT_NE(standard3.str().find("measured error against dx = 1.5 um (one run's noise):\n"),
            std::string::npos)
      << standard3.str();
  EXPECT_NE(standard3.str().find("deposited mass -1 % (0.5 %), aspect ratio -10 % (0.6 %)\n"),
            std::string::npos)
      << standard3.str();
  EXPECT_EQ(standard3.str().find("frozen layer"), std::string::npos) << "not measured in 3D\n"
                                                                     << standard3.str();
}

}  // namespace
}  // namespace splat
