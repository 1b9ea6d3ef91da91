// `splatsph study` (app/StudyPlan.h, app/StudyAnalysis.h): the plan and its merged runs, the observed
// order and Richardson extrapolation against solutions with a known order, and the analysis of run
// folders written here with known metrics.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "StudyAnalysis.h"
#include "StudyPlan.h"
#include "common/Error.h"

namespace splat {
namespace {
namespace fs = std::filesystem;

TEST(StudyOrder, RecoversTheOrderAndLimitOfAKnownSeries) {
  // f(h) = 1 + 0.3 h^2 on a constant ratio 2: p = 2, the extrapolation is the limit 1 exactly.
  auto f2 = [](double h) { return 1.0 + 0.3 * h * h; };
  ObservedOrder o = observedOrder({4, 2, 1}, {f2(4), f2(2), f2(1)});
  ASSERT_TRUE(o.clean) << o.note;
  EXPECT_NEAR(o.order, 2.0, 1e-10);
  EXPECT_NEAR(*o.extrapolated, 1.0, 1e-12);
  // Ratios 1.5 and 4/3 (the 3D ladder 3, 2, 1.5) and order 1.5, given in any order: Celik's iteration.
  auto f15 = [](double h) { return 5.0 - 2.0 * std::pow(h, 1.5); };
  o = observedOrder({2, 1.5, 3}, {f15(2), f15(1.5), f15(3)});
  ASSERT_TRUE(o.clean) << o.note;
  EXPECT_NEAR(o.order, 1.5, 1e-9);
  EXPECT_NEAR(*o.extrapolated, 5.0, 1e-9);
  // A first-order error with the naive ln(e32/e21)/ln r on unequal ratios would not give 1.
  auto f1 = [](double h) { return 2.0 + 0.1 * h; };
  o = observedOrder({3, 2, 1.5}, {f1(3), f1(2), f1(1.5)});
  EXPECT_NEAR(o.order, 1.0, 1e-9);
}

TEST(StudyOrder, OscillatingSlowOrFlatSeriesAreNotClean) {
  ObservedOrder o = observedOrder({4, 2, 1}, {1.0, 2.0, 1.5});
  EXPECT_TRUE(o.defined);
  EXPECT_FALSE(o.monotone);
  EXPECT_FALSE(o.clean);
  EXPECT_FALSE(o.extrapolated.has_value());
  EXPECT_EQ(o.note, "oscillates between the rungs");
  // e32/e21 = 1.1: p = 0.14, far from any asymptotic range.
  o = observedOrder({4, 2, 1}, {3.1, 2.0, 1.0});
  EXPECT_TRUE(o.monotone);
  EXPECT_NEAR(o.order, std::log(1.1) / std::log(2.0), 1e-9);
  EXPECT_FALSE(o.clean);
  EXPECT_NE(o.note.find("below 0.5"), std::string::npos);
  o = observedOrder({4, 2, 1}, {1.0, 1.0, 1.0});
  EXPECT_FALSE(o.clean);
  EXPECT_EQ(o.note, "the same on all three rungs");
  EXPECT_FALSE(observedOrder({2, 2, 1}, {1, 2, 3}).defined);
  EXPECT_FALSE(observedOrder({4, 2, 1}, {1, std::nan(""), 3}).defined);
}

TEST(StudyOrder, RelativeErrorsAndVerdicts) {
  EXPECT_DOUBLE_EQ(relativeError(11.0, 10.0, false), 0.1);
  EXPECT_DOUBLE_EQ(relativeError(9.0, -10.0, false), 1.9);
  EXPECT_DOUBLE_EQ(relativeError(0.25, 0.0, false), 0.25);
  EXPECT_DOUBLE_EQ(relativeError(1.0, 1.0, true), 0.0);
  EXPECT_DOUBLE_EQ(relativeError(0.0, 1.0, true), 1.0);
}

TEST(StudyPlanTest, BaselineLadderThenVariationsMergedWhereTheCaseIsTheSame) {
  StudyPlan p;
  p.ladder = parseGridAxis("numerics.spacing=3e-6,1.5e-6,0.75e-6");
  p.variations = {parseGridAxis("numerics.kernel=cubic_spline,wendland_c2"), parseGridAxis("time.cfl=0.125")};
  std::vector<StudyRun> runs = planStudy(p);
  ASSERT_EQ(runs.size(), 7u);
  EXPECT_EQ(runs[0].run.name, "baseline");
  EXPECT_TRUE(runs[0].run.grid.empty());
  EXPECT_EQ(runs[1].axis, "ladder");
  EXPECT_EQ(runs[2].value, "1.5e-6");
  EXPECT_EQ(runs[2].run.grid.at(0).path, "numerics.spacing");
  EXPECT_EQ(runs[4].axis, "numerics.kernel");
  EXPECT_EQ(runs[6].run.name, "cfl=0.125");
  // A choice with the keys it needs: named by its first value, every key set.
  p.variations = {parseGridAxis("numerics.density=summation&numerics.density_diffusion=0,continuity")};
  const std::vector<StudyRun> d = planStudy(p);
  ASSERT_EQ(d.size(), 6u);
  EXPECT_EQ(d[4].run.name, "density=summation");
  EXPECT_EQ(d[4].value, "summation&numerics.density_diffusion=0");
  ASSERT_EQ(d[4].run.grid.size(), 2u);
  EXPECT_EQ(d[4].run.grid[1].path, "numerics.density_diffusion");
  EXPECT_EQ(d[4].run.grid[1].value, "0");
  EXPECT_EQ(d[5].run.grid.size(), 1u);
  p.variations = {parseGridAxis("numerics.density=summation&oops")};
  EXPECT_THROW(planStudy(p), CaseError);
  for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].run.index, static_cast<long>(i));
  // The case's own spacing and kernel: rung 2 and the wendland_c2 run are the baseline.
  mergeIdenticalRuns(runs, {"B", "A", "B", "C", "D", "B", "E"});
  EXPECT_EQ(runs[0].same_as, -1);
  EXPECT_EQ(runs[2].same_as, 0);
  EXPECT_EQ(runs[5].same_as, 0);
  EXPECT_EQ(runs[3].same_as, -1);
  EXPECT_EQ(studyRunFolder(runs, 2), "baseline");
  EXPECT_EQ(studyRunFolder(runs, 3), runs[3].run.name);
}

TEST(StudyPlanTest, RefusesTheLadderKeyOrAKeyVariedTwice) {
  StudyPlan p;
  p.ladder = parseGridAxis("numerics.spacing=3e-6,1.5e-6");
  p.variations = {parseGridAxis("numerics.spacing=1e-6")};
  try {
    planStudy(p);
    FAIL() << "accepted";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("--ladder"), std::string::npos) << e.what();
  }
  p.variations = {parseGridAxis("time.cfl=0.1"), parseGridAxis("time.cfl=0.2")};
  EXPECT_THROW(planStudy(p), CaseError);
}

TEST(StudyPlanTest, DefaultMatrixIsRelativeToTheCase) {
  EXPECT_EQ(defaultLadder(2).values, (std::vector<std::string>{"3e-6", "1.5e-6", "0.75e-6", "0.375e-6"}));
  EXPECT_EQ(defaultLadder(3).values, (std::vector<std::string>{"3e-6", "2e-6", "1.5e-6"}));
  StudyBaseline b;
  b.smoothing_ratio = 2.0;
  b.sound_speed = 800.0;
  b.cfl = 0.25;
  const std::vector<GridAxis> v = defaultVariations(b);
  auto values = [&](const std::string& key) {
    for (const auto& a : v)
      if (a.key == key) return a.values;
    return std::vector<std::string>{};
  };
  EXPECT_EQ(values("numerics.smoothing_ratio"), (std::vector<std::string>{"1.5", "2.5"}));
  EXPECT_EQ(values("numerics.sound_speed"), (std::vector<std::string>{"400", "1600"}));
  EXPECT_EQ(values("time.cfl"), (std::vector<std::string>{"0.125", "0.5"}));
  EXPECT_EQ(values("numerics.kernel").size(), 3u);
  EXPECT_TRUE(defaultNoise(0.0).key.empty());  // no impact speed: no noise runs
  EXPECT_EQ(defaultNoise(80.0).key, "droplet.speed");
  EXPECT_EQ(defaultNoise(80.0).values, (std::vector<std::string>{"80.00008", "79.99992"}));
  EXPECT_EQ(values("physics.heat"),
            (std::vector<std::string>{"none&physics.phase=none&physics.contact_freezing=particle"}));
}

class StudyFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("splat-study-" + std::to_string(::getpid()))).string();
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  /// A finished run with metrics: xi final, ejected fraction, the front height at 9, 10 and 11 us.
  void writeRun(const std::string& name, double xi, double ejected, double layer, bool splashed,
                double wall) {
    const fs::path d = fs::path(dir_) / name;
    fs::create_directories(d);
    std::ofstream(d / "run.json")
        << "{\"end\": \"finished\", \"wall_time_s\": " << wall
        << ", \"steps\": 100, \"frames\": 3, \"final_time\": 1.1e-05, "
           "\"peak_memory_bytes\": 5e7, \"particles\": {\"fluid\": 10, \"wall\": 5}}";
    std::ofstream(d / "metrics_summary.json")
        << "{\"flattening_ratio_final\": " << xi << ", \"flattening_ratio_max\": " << xi + 1
        << ", \"aspect_ratio_final\": null, \"ejected_mass_fraction\": " << ejected
        << ", \"solidification_time\": null, \"splat_solidification_time\": 5e-05, \"splashed\": "
        << (splashed ? "true" : "false") << "}";
    std::ofstream(d / "metrics.csv")
        << "Time,FlatteningRatio,FrontHeightMean\n9e-06,1,1e-6\n1.00000001e-05,1," << layer
        << "\n1.1e-05,1,\n";
  }
  std::string dir_;
};

TEST_F(StudyFolder, ErrorsAgainstTheFinestRungAndTheExtrapolation) {
  StudyPlan p;
  p.ladder = parseGridAxis("numerics.spacing=4e-6,2e-6,1e-6");
  p.variations = {parseGridAxis("numerics.kernel=cubic_spline")};
  std::vector<StudyRun> runs = planStudy(p);  // baseline, 3 rungs, 1 variation
  mergeIdenticalRuns(runs, {"b", "r4", "b", "r1", "k"});
  // xi = 8 - 0.5 h^2 (h in um): 0, 6, 7.5 on 4, 2, 1 -> p = 2, limit 8; the baseline is the 2 um rung.
  writeRun("baseline", 6.0, 0.25, 2e-6, true, 10.0);
  writeRun(runs[1].run.name, 0.0, 0.5, 1e-6, true, 2.0);
  writeRun(runs[3].run.name, 7.5, 0.2, 3e-6, false, 80.0);
  writeRun(runs[4].run.name, 9.0, 0.25, 2e-6, true, 12.0);
  StudyInput in;
  in.dir = dir_;
  in.runs = runs;
  in.ladder_spacing = {0, 4e-6, 2e-6, 1e-6, 0};
  const nlohmann::json s = analyseStudy(in);
  EXPECT_EQ(s["finest"], runs[3].run.name);
  const auto& c = s["convergence"]["flattening_ratio_final"];
  EXPECT_TRUE(c["clean"].get<bool>());
  EXPECT_NEAR(c["order"].get<double>(), 2.0, 1e-9);
  EXPECT_NEAR(c["extrapolated"].get<double>(), 8.0, 1e-9);
  EXPECT_EQ(c["values"], (nlohmann::json{0.0, 6.0, 7.5}));
  const auto& base = s["runs"][0];
  EXPECT_NEAR(base["error_vs_finest"]["flattening_ratio_final"].get<double>(), -1.5 / 7.5, 1e-12);
  EXPECT_NEAR(base["error_vs_extrapolated"]["flattening_ratio_final"].get<double>(), -0.25, 1e-12);
  EXPECT_NEAR(base["metrics"]["deposited_mass_fraction"].get<double>(), 0.75, 1e-12);
  EXPECT_NEAR(base["metrics"]["frozen_layer"].get<double>(), 2e-6, 1e-18);  // the 10 us frame, not 9 or 11
  EXPECT_TRUE(base["metrics"]["solidification_time"].is_null());
  EXPECT_DOUBLE_EQ(base["metrics"]["splat_solidification_time"].get<double>(), 5e-5);
  EXPECT_DOUBLE_EQ(base["error_vs_finest"]["splashed"].get<double>(), 1.0);  // the finest does not splash
  EXPECT_DOUBLE_EQ(base["peak_memory_bytes"].get<double>(), 5e7);
  EXPECT_EQ(base["particles"].get<long>(), 15);
  const auto& rung2 = s["runs"][2];  // the baseline's folder
  EXPECT_EQ(rung2["folder"], "baseline");
  EXPECT_EQ(rung2["same_as"], "baseline");
  EXPECT_DOUBLE_EQ(rung2["metrics"]["flattening_ratio_final"].get<double>(), 6.0);
  const auto& kernel = s["runs"][4];
  EXPECT_NEAR(kernel["change_vs_baseline"]["flattening_ratio_final"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(kernel["error_vs_extrapolated"]["flattening_ratio_final"].get<double>(), 0.125, 1e-12);
  // The deposited mass 0.5, 0.75, 0.8 converges at order 2.32 (0.25 / 0.05 = 5 = 2^p).
  EXPECT_NEAR(s["convergence"]["deposited_mass_fraction"]["order"].get<double>(), std::log2(5.0), 1e-9);
  // The frozen layer 1, 2, 3 um: p = 0, not clean, no extrapolation.
  EXPECT_FALSE(s["convergence"]["frozen_layer"]["clean"].get<bool>());
  EXPECT_TRUE(s["runs"][0]["error_vs_extrapolated"]["frozen_layer"].is_null());

  const std::string csv = studyCsv(s);
  std::istringstream lines(csv);
  std::string header, row;
  std::getline(lines, header);
  std::getline(lines, row);
  EXPECT_EQ(
      header.rfind("run,axis,value,same_as,state,end,spacing,wall_time_s,cpu_time_s,peak_memory_bytes", 0),
      0u);
  EXPECT_NE(header.find(",error_vs_finest.flattening_ratio_final,"), std::string::npos);
  EXPECT_EQ(row.rfind("baseline,baseline,,,done,finished,,10,,5e+07,", 0), 0u) << row;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 6);
  EXPECT_NE(studyTable(s).find("observed order 2.00, Richardson 8"), std::string::npos) << studyTable(s);
}

TEST_F(StudyFolder, NoiseFloorMarksWhatOneRunCannotResolve) {
  StudyPlan p;
  p.ladder = parseGridAxis("numerics.spacing=4e-6,2e-6,1e-6");
  p.variations = {parseGridAxis("numerics.kernel=cubic_spline,wendland_c4")};
  p.noise = parseGridAxis("droplet.speed=80.00008,79.99992");
  std::vector<StudyRun> runs = planStudy(p);  // baseline, 3 rungs, 2 variations, 2 noise runs
  ASSERT_EQ(runs.size(), 8u);
  EXPECT_EQ(runs[6].axis, "noise");
  mergeIdenticalRuns(runs, {"b", "r4", "b", "r1", "k1", "k2", "n1", "n2"});
  // The ladder alone would give p = 2 (0, 6, 7.5); the noise runs move xi by up to 2 (> 1.5).
  writeRun("baseline", 6.0, 0.25, 2e-6, true, 10.0);
  writeRun(runs[1].run.name, 0.0, 0.5, 1e-6, true, 2.0);
  writeRun(runs[3].run.name, 7.5, 0.2, 3e-6, true, 80.0);
  writeRun(runs[4].run.name, 9.0, 0.25, 2e-6, true, 12.0);  // xi +3: beyond the noise
  writeRun(runs[5].run.name, 7.0, 0.25, 2e-6, true, 12.0);  // xi +1: within it
  writeRun(runs[6].run.name, 4.0, 0.30, 2.1e-6, true, 10.0);
  writeRun(runs[7].run.name, 7.0, 0.25, 1.9e-6, true, 10.0);
  StudyInput in;
  in.dir = dir_;
  in.runs = runs;
  in.ladder_spacing = {0, 4e-6, 2e-6, 1e-6, 0, 0, 0, 0};
  const nlohmann::json s = analyseStudy(in);
  EXPECT_EQ(s["noise_runs"].get<long>(), 2);
  EXPECT_DOUBLE_EQ(s["noise_floor"]["flattening_ratio_final"].get<double>(), 2.0);
  EXPECT_NEAR(s["noise_floor"]["deposited_mass_fraction"].get<double>(), 0.05, 1e-12);
  EXPECT_NEAR(s["noise_floor"]["frozen_layer"].get<double>(), 0.1e-6, 1e-15);
  EXPECT_DOUBLE_EQ(s["noise_floor"]["splashed"].get<double>(), 0.0);
  const auto& c = s["convergence"]["flattening_ratio_final"];
  EXPECT_FALSE(c["clean"].get<bool>());
  EXPECT_TRUE(c["extrapolated"].is_null());
  EXPECT_NE(c["note"].get<std::string>().find("within the noise floor 2"), std::string::npos) << c["note"];
  EXPECT_TRUE(s["runs"][4]["beyond_noise"]["flattening_ratio_final"].get<bool>());
  EXPECT_FALSE(s["runs"][5]["beyond_noise"]["flattening_ratio_final"].get<bool>());
  EXPECT_FALSE(s["runs"][0]["beyond_noise"]["flattening_ratio_final"].get<bool>());
  EXPECT_NE(studyTable(s).find("noise floor (largest change of 2 noise runs): flattening_ratio_final 2"),
            std::string::npos)
      << studyTable(s);
  // The noise's key cannot be varied too.
  p.variations.push_back(parseGridAxis("droplet.speed=70"));
  EXPECT_THROW(planStudy(p), CaseError);
}

}  // namespace
}  // namespace splat
