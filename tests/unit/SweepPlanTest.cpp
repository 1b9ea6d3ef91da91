// The sweep's plan (app/SweepPlan.h): grid parsing, the product and its run names, the state of a run
// folder, the Slurm script (checked by bash -n) and the summary CSV.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "SweepPlan.h"
#include "common/Error.h"

namespace splat {
namespace {
namespace fs = std::filesystem;

std::string refusal(const std::string& arg) {
  try {
    parseGridAxis(arg);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(SweepPlan, GridValuesSplitAtTopLevelCommas) {
  const GridAxis a = parseGridAxis("droplet.impact_angle=0, 10,15");
  EXPECT_EQ(a.key, "droplet.impact_angle");
  EXPECT_EQ(a.values, (std::vector<std::string>{"0", "10", "15"}));
  const GridAxis g = parseGridAxis("physics.gravity=[0,0,-9.81],[0, 0, 0]");
  EXPECT_EQ(g.values, (std::vector<std::string>{"[0,0,-9.81]", "[0, 0, 0]"}));
  const GridAxis k = parseGridAxis("numerics.kernel=\"cubic_spline\",wendland_c2");
  EXPECT_EQ(k.values, (std::vector<std::string>{"\"cubic_spline\"", "wendland_c2"}));
  EXPECT_NE(refusal("droplet.impact_angle").find("expected key=value1,value2"), std::string::npos);
  EXPECT_NE(refusal("=1,2").find("expected key=value1,value2"), std::string::npos);
  EXPECT_NE(refusal("droplet.speed=1,,2").find("an empty value"), std::string::npos);
  EXPECT_NE(refusal("droplet.speed=").find("an empty value"), std::string::npos);
  EXPECT_NE(refusal("droplet.speed=1,2,1").find("the value 1 is given twice"), std::string::npos);
  EXPECT_NE(refusal("droplet.speed=1,,2").find("--grid droplet.speed=1,,2"), std::string::npos);
}

TEST(SweepPlan, TheProductVariesTheLastAxisFastestAndNamesEachRun) {
  const auto runs =
      planSweep({parseGridAxis("droplet.impact_angle=0,45"), parseGridAxis("droplet.speed=40,80,120")});
  ASSERT_EQ(runs.size(), 6u);
  EXPECT_EQ(runs[0].name, "impact_angle=0__speed=40");
  EXPECT_EQ(runs[2].name, "impact_angle=0__speed=120");
  EXPECT_EQ(runs[3].name, "impact_angle=45__speed=40");
  EXPECT_EQ(runs[5].index, 5);
  ASSERT_EQ(runs[4].grid.size(), 2u);
  EXPECT_EQ(runs[4].grid[0].path, "droplet.impact_angle");
  EXPECT_EQ(runs[4].grid[0].value, "45");
  EXPECT_EQ(runs[4].grid[1].value, "80");
  // Keys that end alike are named in full; values that are not folder-safe are made so, and stay unique.
  const auto t =
      planSweep({parseGridAxis("droplet.temperature=3000"), parseGridAxis("substrate.temperature=300,500")});
  EXPECT_EQ(t[1].name, "droplet.temperature=3000__substrate.temperature=500");
  const auto g = planSweep({parseGridAxis("physics.gravity=[0,0,-9.81],[0 0 -9.81]")});
  EXPECT_EQ(g[0].name, "gravity=_0_0_-9.81_");
  EXPECT_NE(g[1].name, g[0].name);
  EXPECT_THROW(planSweep({parseGridAxis("droplet.speed=1"), parseGridAxis("droplet.speed=2")}), CaseError);
}

class SweepFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("splat_sweep_unit_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& rel, const std::string& text) {
    fs::create_directories((dir_ / rel).parent_path());
    std::ofstream(dir_ / rel) << text;
  }
  fs::path dir_;
};

TEST_F(SweepFolder, StateOfARunFolder) {
  EXPECT_EQ(sweepRunState((dir_ / "none").string()), SweepRunState::Fresh);
  write("a/run.json", R"({"end": "completed"})");
  EXPECT_EQ(sweepRunState((dir_ / "a").string()), SweepRunState::NeedsMetrics);
  write("a/metrics_summary.json", R"({"flattening_ratio_final": 2.5})");
  EXPECT_EQ(sweepRunState((dir_ / "a").string()), SweepRunState::Done);
  write("b/run.json", R"({"end": "interrupted"})");
  EXPECT_EQ(sweepRunState((dir_ / "b").string()), SweepRunState::Fresh);  // no checkpoint to continue from
  write("c/run.json", R"({"end": "unstable"})");                          // deterministic: a result
  write("c/metrics_summary.json", "{}");
  EXPECT_EQ(sweepRunState((dir_ / "c").string()), SweepRunState::Done);
  write("d/run.json", R"({"end": "compl)");  // cut short: as if absent
  write("d/checkpoint.bin", "damaged");
  EXPECT_EQ(sweepRunState((dir_ / "d").string()), SweepRunState::Fresh);
}

TEST_F(SweepFolder, SummaryHasARowPerRunAndEveryScalarOfTheMetrics) {
  const std::vector<GridAxis> axes{parseGridAxis("droplet.impact_angle=0,45,60")};
  const auto runs = planSweep(axes);
  write("impact_angle=0/run.json",
        R"({"end": "completed", "wall_time_s": 12.5, "steps": 900, "frames": 11, "final_time": 1e-05})");
  write(
      "impact_angle=0/metrics_summary.json",
      R"({"flattening_ratio_final": 2.5, "splashed": false, "aspect_ratio_final": null, "basis": {"x": "y"}})");
  write("impact_angle=45/run.json",
        R"({"end": "completed", "wall_time_s": 3.0, "wall_time_total_s": 7.25, "steps": 800, "frames": 11})");
  write("impact_angle=45/metrics_summary.json",
        R"({"flattening_ratio_final": 3.0, "splashed": true, "fragments": 4})");
  const std::string csv = sweepSummaryCsv(dir_.string(), axes, runs);
  std::istringstream in(csv);
  std::string header, r0, r1, r2;
  std::getline(in, header);
  std::getline(in, r0);
  std::getline(in, r1);
  std::getline(in, r2);
  EXPECT_EQ(header,
            "run,droplet.impact_angle,state,end,wall_time_s,steps,frames,final_time,aspect_ratio_final,"
            "flattening_ratio_final,splashed,fragments");
  EXPECT_EQ(r0, "impact_angle=0,0,done,completed,12.5,900,11,1e-05,,2.5,false,");
  EXPECT_EQ(r1, "impact_angle=45,45,done,completed,7.25,800,11,,,3,true,4");  // a restarted run: the total
  EXPECT_EQ(r2, "impact_angle=60,60,to run,,,,,,,,,");
}

TEST(SweepPlan, SlurmScriptIsValidBashAndRunsOneRunPerTask) {
  SlurmSpec s;
  s.job_name = "splat-ysz 2d";
  s.tasks = 12;
  s.cpus_per_task = 4;
  s.options = {"--partition=compute"};
  s.log_dir = "/scratch/a b/logs";
  s.task_command = {"/opt/splat/bin/splatsph",   "sweep",  "/home/u/it's.toml",    "--grid",
                    "droplet.impact_angle=0,10", "--only", "$SLURM_ARRAY_TASK_ID", "-t",
                    "$OMP_NUM_THREADS"};
  const std::string script = slurmScript(s);
  EXPECT_NE(script.find("#SBATCH --array=0-11\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --cpus-per-task=4\n"), std::string::npos);
  EXPECT_NE(script.find("#SBATCH --partition=compute\n"), std::string::npos);
  EXPECT_NE(script.find("#SBATCH --job-name=splat-ysz2d\n"), std::string::npos);
  EXPECT_NE(script.find("'--only' \"$SLURM_ARRAY_TASK_ID\""), std::string::npos);
  const fs::path f = fs::temp_directory_path() / ("splat_sweep_" + std::to_string(::getpid()) + ".slurm");
  std::ofstream(f) << script;
  EXPECT_EQ(std::system(("bash -n '" + f.string() + "'").c_str()), 0) << script;
  // The quoting survives a shell: the task's argv comes out as given.
  std::ofstream(f) << "printf '%s\\n' " << shellQuote("/home/u/it's.toml") << " " << shellQuote("a b")
                   << "\n";
  const fs::path out = f.string() + ".out";
  ASSERT_EQ(std::system(("sh '" + f.string() + "' > '" + out.string() + "'").c_str()), 0);
  std::ifstream in(out);
  std::string l1, l2;
  std::getline(in, l1);
  std::getline(in, l2);
  EXPECT_EQ(l1, "/home/u/it's.toml");
  EXPECT_EQ(l2, "a b");
  fs::remove(f);
  fs::remove(out);
}

}  // namespace
}  // namespace splat
