// splatsph study end to end (issue 13, item 1): a ladder and a variation on the smoke case, run two at
// a time; the runs equal to the case itself are not run twice; study.json and study.csv carry each run's
// own metrics and cost, the errors against the finest rung computed from them, and the ladder's values;
// --report rewrites the same analysis without running; a bad choice is refused before anything runs.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "E2eSupport.h"

namespace fs = std::filesystem;

namespace {

using splat::e2e::kExe;
using splat::e2e::kSource;
using splat::e2e::slurp;

class Study : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("splat_study_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
            "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  int run(const std::string& args, const std::string& log) const {
    const std::string cmd = "cd '" + dir_.string() + "' && exec '" + kExe + "' study '" + kSource +
                            "/cases/smoke-2d.toml' --set time.end=1e-6 " + args + " >" + log + ".out 2>" +
                            log + ".err";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  fs::path dir_;
};

TEST_F(Study, RunsTheLadderAndVariationsAndMeasuresTheirErrors) {
  const std::string args =
      "--ladder numerics.spacing=5e-6,3.5e-6,2.5e-6 --vary time.cfl=0.125,0.25 -j 2 -o s";
  ASSERT_EQ(run(args, "a"), 0) << slurp(dir_ / "a.err");
  const std::string err = slurp(dir_ / "a.err");
  // The case's own spacing (2.5 um) and CFL coefficient (0.25) are the baseline: not run again.
  EXPECT_NE(err.find("spacing=2.5e-6 is the same case as baseline"), std::string::npos) << err;
  EXPECT_NE(err.find("cfl=0.25 is the same case as baseline"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir_ / "s/spacing=2.5e-6"));
  EXPECT_FALSE(fs::exists(dir_ / "s/cfl=0.25"));

  const auto study = nlohmann::json::parse(slurp(dir_ / "s/study.json"));
  const auto& runs = study["runs"];
  ASSERT_EQ(runs.size(), 8u);  // baseline, 3 rungs, 2 CFL runs, 2 noise runs (the impact speed x (1 +- 1e-6))
  EXPECT_EQ(study["finest"], "spacing=2.5e-6");
  auto metric = [&](const std::string& folder, const char* key) {
    return nlohmann::json::parse(slurp(dir_ / "s" / folder / "metrics_summary.json"))[key].get<double>();
  };
  const double xi_finest = metric("baseline", "flattening_ratio_final");
  for (const auto& r : runs) {
    const std::string folder = r["folder"];
    const double xi = metric(folder, "flattening_ratio_final");
    EXPECT_DOUBLE_EQ(r["metrics"]["flattening_ratio_final"].get<double>(), xi) << r["name"];
    EXPECT_NEAR(r["error_vs_finest"]["flattening_ratio_final"].get<double>(), (xi - xi_finest) / xi_finest,
                1e-12)
        << r["name"];
    EXPECT_NEAR(r["metrics"]["deposited_mass_fraction"].get<double>(),
                1.0 - metric(folder, "ejected_mass_fraction"), 1e-12);
    const auto rec = nlohmann::json::parse(slurp(dir_ / "s" / folder / "run.json"));
    EXPECT_DOUBLE_EQ(r["wall_time_s"].get<double>(), rec["wall_time_s"].get<double>());
    EXPECT_EQ(r["steps"].get<long>(), rec["steps"].get<long>());
    EXPECT_DOUBLE_EQ(r["cpu_time_s"].get<double>(), rec["cpu_time_s"].get<double>());
    EXPECT_GT(r["cpu_time_s"].get<double>(), 0.0);
    EXPECT_GT(r["peak_memory_bytes"].get<double>(), 1e6);  // a process with VTK loaded: tens of MB
    double vtp = 0;
    for (const auto& f : fs::directory_iterator(dir_ / "s" / folder))
      if (f.path().extension() == ".vtp") vtp += static_cast<double>(f.file_size());
    EXPECT_GT(r["disk_bytes"].get<double>(), vtp);
  }
  // The noise floor is the largest |change| of a noise run's metric from the baseline's.
  ASSERT_EQ(study["noise_runs"].get<long>(), 2);
  EXPECT_EQ(runs[6]["name"], "speed=80.00008");
  EXPECT_EQ(runs[7]["axis"], "noise");
  const double floor_xi = std::max(
      std::abs(metric("speed=80.00008", "flattening_ratio_max") - metric("baseline", "flattening_ratio_max")),
      std::abs(metric("speed=79.99992", "flattening_ratio_max") -
               metric("baseline", "flattening_ratio_max")));
  EXPECT_DOUBLE_EQ(study["noise_floor"]["flattening_ratio_max"].get<double>(), floor_xi);
  EXPECT_EQ(runs[3]["same_as"], "baseline");
  EXPECT_EQ(runs[3]["spacing"].get<double>(), 2.5e-6);
  // A finer spacing costs more steps; the ladder's values are its rungs' metrics, coarse to fine.
  EXPECT_LT(runs[1]["steps"].get<long>(), runs[0]["steps"].get<long>());
  const auto& c = study["convergence"]["flattening_ratio_max"];
  ASSERT_EQ(c["values"].size(), 3u);
  EXPECT_DOUBLE_EQ(c["values"][0].get<double>(), metric("spacing=5e-6", "flattening_ratio_max"));
  EXPECT_DOUBLE_EQ(c["values"][2].get<double>(), metric("baseline", "flattening_ratio_max"));
  EXPECT_EQ(c["spacings"], (nlohmann::json{5e-6, 3.5e-6, 2.5e-6}));
  // study.csv: a header and one row per run.
  const std::string csv = slurp(dir_ / "s/study.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 9);
  EXPECT_NE(csv.find("\ncfl=0.125,time.cfl,0.125,,done,completed,"), std::string::npos) << csv;

  // --report: the same analysis, nothing run.
  ASSERT_EQ(run(args + " --report", "b"), 0) << slurp(dir_ / "b.err");
  EXPECT_EQ(slurp(dir_ / "b.err").find("running"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(slurp(dir_ / "s/study.json")), study);
  EXPECT_NE(slurp(dir_ / "b.out").find("observed order"), std::string::npos) << slurp(dir_ / "b.out");
}

TEST_F(Study, RefusesABadChoiceBeforeAnythingRuns) {
  EXPECT_EQ(run("--ladder none --vary numerics.kernel=wendland_c2,gaussian -o s", "a"), 2);
  const std::string err = slurp(dir_ / "a.err");
  EXPECT_NE(err.find("study run kernel=gaussian"), std::string::npos) << err;
  EXPECT_NE(err.find("cubic_spline"), std::string::npos) << err;  // what is allowed
  EXPECT_FALSE(fs::exists(dir_ / "s"));
  EXPECT_EQ(run("--ladder none --report -o nowhere", "c"), 2);
  EXPECT_NE(slurp(dir_ / "c.err").find("there is no study in"), std::string::npos) << slurp(dir_ / "c.err");
  EXPECT_FALSE(fs::exists(dir_ / "nowhere"));
  EXPECT_EQ(run("--ladder numerics.spacing=3e-6,2e-6 --vary numerics.spacing=1e-6 -o s", "b"), 2);
  EXPECT_NE(slurp(dir_ / "b.err").find("vary it with --ladder"), std::string::npos) << slurp(dir_ / "b.err");
}

}  // namespace
