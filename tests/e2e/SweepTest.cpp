// splatsph sweep end to end (issue 12, item 3): a grid run two at a time with each run's metrics and a
// summary CSV; a second call keeps what is finished; an interrupted sweep continues its runs from their
// checkpoints; the Slurm job array, run task by task by a fake sbatch, gives the same summary as the
// local sweep; a bad grid point is refused before anything runs.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "E2eSupport.h"
#include "PvdIndex.h"

namespace fs = std::filesystem;

namespace {

using splat::e2e::kExe;
using splat::e2e::kSource;
using splat::e2e::slurp;

std::vector<std::vector<std::string>> csvRows(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(slurp(p));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream l(line);
    while (std::getline(l, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

std::string column(const std::vector<std::vector<std::string>>& rows, std::size_t row,
                   const std::string& name) {
  for (std::size_t c = 0; c < rows[0].size(); ++c)
    if (rows[0][c] == name) return c < rows[row].size() ? rows[row][c] : "";
  ADD_FAILURE() << "no column " << name;
  return "";
}

class Sweep : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("splat_sweep_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
            "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string command(const std::string& args, const std::string& log, const std::string& env = "") const {
    return "cd '" + dir_.string() + "' && " + env + " exec '" + kExe + "' " + args + " >" + log + ".out 2>" +
           log + ".err";
  }
  int run(const std::string& args, const std::string& log, const std::string& env = "") const {
    const int status = std::system(command(args, log, env).c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string sweep(const std::string& grid, const std::string& out, const std::string& end = "1e-6") const {
    return "sweep '" + kSource + "/cases/smoke-2d.toml' " + grid + " --set time.end=" + end + " -o " + out;
  }
  fs::path dir_;
};

}  // namespace

TEST_F(Sweep, RunsTheGridKeepsWhatIsDoneAndSummarisesEveryRun) {
  ASSERT_EQ(
      run(sweep("--grid droplet.impact_angle=0,60 --grid numerics.spacing=2.5e-6,3e-6", "s") + " -j 2", "a"),
      0)
      << slurp(dir_ / "a.err");
  const auto rows = csvRows(dir_ / "s/summary.csv");
  ASSERT_EQ(rows.size(), 5u) << slurp(dir_ / "s/summary.csv");
  const std::vector<std::string> names{"impact_angle=0__spacing=2.5e-6", "impact_angle=0__spacing=3e-6",
                                       "impact_angle=60__spacing=2.5e-6", "impact_angle=60__spacing=3e-6"};
  for (std::size_t r = 1; r <= 4; ++r) {
    const std::string name = names[r - 1];
    EXPECT_EQ(rows[r][0], name);
    EXPECT_EQ(column(rows, r, "state"), "done");
    EXPECT_EQ(column(rows, r, "end"), "completed");
    EXPECT_GT(std::stod(column(rows, r, "wall_time_s")), 0.0);
    // The summary's numbers are each run's own metrics and run record.
    const auto m = nlohmann::json::parse(slurp(dir_ / "s" / name / "metrics_summary.json"));
    const auto j = nlohmann::json::parse(slurp(dir_ / "s" / name / "run.json"));
    EXPECT_NEAR(std::stod(column(rows, r, "flattening_ratio_final")),
                m["flattening_ratio_final"].get<double>(), 1e-9 * m["flattening_ratio_final"].get<double>());
    EXPECT_EQ(column(rows, r, "splashed"), m["splashed"].get<bool>() ? "true" : "false");
    EXPECT_EQ(std::stol(column(rows, r, "steps")), j["steps"].get<long>());
    // The run is the case with the grid point's values.
    const std::string resolved = slurp(dir_ / "s" / name / "case.resolved.toml");
    EXPECT_NE(resolved.find(r <= 2 ? "impact_angle = 0\n" : "impact_angle = 60\n"), std::string::npos);
    EXPECT_NE(resolved.find(r % 2 ? "spacing = 2.5e-06\n" : "spacing = 3e-06\n"), std::string::npos)
        << resolved;
  }
  EXPECT_NE(slurp(dir_ / "a.err").find("sweep [4/4] impact_angle=60__spacing=3e-6: done: xi final"),
            std::string::npos)
      << slurp(dir_ / "a.err");
  // Again: everything is kept, nothing runs.
  const auto mtime = fs::last_write_time(dir_ / "s" / names[0] / "run.json");
  ASSERT_EQ(run(sweep("--grid droplet.impact_angle=0,60 --grid numerics.spacing=2.5e-6,3e-6", "s"), "b"), 0);
  EXPECT_NE(slurp(dir_ / "b.err").find("impact_angle=0__spacing=2.5e-6: kept (finished earlier: completed)"),
            std::string::npos)
      << slurp(dir_ / "b.err");
  EXPECT_EQ(slurp(dir_ / "b.err").find("running"), std::string::npos);
  EXPECT_EQ(fs::last_write_time(dir_ / "s" / names[0] / "run.json"), mtime);
  // Runs whose metrics are gone (a newer splatsph to measure them with) are measured again, two at a time,
  // each once: the sweep used to start a waiting run's metrics twice and then wait forever for the first.
  for (const auto& name : names) fs::remove(dir_ / "s" / name / "metrics_summary.json");
  // (a hang is caught by the test's ctest timeout)
  ASSERT_EQ(
      run(sweep("--grid droplet.impact_angle=0,60 --grid numerics.spacing=2.5e-6,3e-6", "s") + " -j 2", "d"),
      0)
      << slurp(dir_ / "d.err");
  const std::string d = slurp(dir_ / "d.err");
  std::size_t measured = 0;
  for (auto at = d.find(": measuring"); at != std::string::npos; at = d.find(": measuring", at + 1))
    ++measured;
  EXPECT_EQ(measured, 4u) << d;
  for (const auto& name : names) EXPECT_TRUE(fs::exists(dir_ / "s" / name / "metrics_summary.json")) << name;
  EXPECT_NE(slurp(dir_ / "d.out").find("sweep: 4 of 4 runs done"), std::string::npos)
      << slurp(dir_ / "d.out");
}

TEST_F(Sweep, AnInterruptedSweepContinuesItsRunsFromTheirCheckpoints) {
  const std::string args = sweep("--grid droplet.impact_angle=30,45", "s", "2e-6") + " -j 2 -t 1";
  const std::string cmd = command(args, "a");
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const fs::path pvd = dir_ / "s/impact_angle=45/smoke-2d.pvd";
  for (int i = 0; i < 2000 && (!fs::exists(pvd) || splat::PvdIndex::read(pvd.string()).size() < 3); ++i)
    usleep(5000);
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << slurp(dir_ / "a.err");
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT) << slurp(dir_ / "a.err");
  EXPECT_NE(slurp(dir_ / "a.err").find("run it again to continue"), std::string::npos)
      << slurp(dir_ / "a.err");
  EXPECT_EQ(nlohmann::json::parse(slurp(dir_ / "s/impact_angle=45/run.json"))["end"], "interrupted");

  ASSERT_EQ(run(sweep("--grid droplet.impact_angle=30,45", "s", "2e-6") + " -j 2 -t 1", "b"), 0)
      << slurp(dir_ / "b.err");
  EXPECT_NE(slurp(dir_ / "b.err").find("impact_angle=45: continuing from its checkpoint"), std::string::npos)
      << slurp(dir_ / "b.err");
  const auto j = nlohmann::json::parse(slurp(dir_ / "s/impact_angle=45/run.json"));
  EXPECT_EQ(j["end"], "completed");
  EXPECT_TRUE(j.contains("restarted_from"));
  const auto rows = csvRows(dir_ / "s/summary.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(column(rows, 1, "state"), "done");
  EXPECT_EQ(column(rows, 2, "state"), "done");
}

TEST_F(Sweep, TheSlurmArrayRunsTheSameGridAsTheLocalSweep) {
  const std::string grid = "--grid droplet.impact_angle=0,45,60";
  ASSERT_EQ(run(sweep(grid, "local") + " -t 1", "local"), 0) << slurp(dir_ / "local.err");
  ASSERT_EQ(run(sweep(grid, "cluster") + " -t 1 --slurm --slurm-option=--partition=short", "emit"), 0)
      << slurp(dir_ / "emit.err");
  const fs::path script = dir_ / "cluster/sweep.slurm";
  EXPECT_NE(slurp(dir_ / "emit.out").find("sbatch " + script.string()), std::string::npos)
      << slurp(dir_ / "emit.out");
  EXPECT_EQ(std::system(("bash -n '" + script.string() + "'").c_str()), 0);
  EXPECT_NE(slurp(script).find("#SBATCH --array=0-2\n"), std::string::npos);
  EXPECT_NE(slurp(script).find("#SBATCH --partition=short\n"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "cluster/summary.csv"));  // nothing ran
  // A fake sbatch: runs each array task in turn, as a node would, with the task's environment.
  fs::create_directories(dir_ / "bin");
  std::ofstream(dir_ / "bin/sbatch")
      << "#!/bin/sh\n"
         "last=$(sed -n 's/^#SBATCH --array=0-\\([0-9]*\\)$/\\1/p' \"$1\")\n"
         "for i in $(seq 0 \"$last\"); do\n"
         "  SLURM_ARRAY_TASK_ID=$i SLURM_CPUS_PER_TASK=1 bash \"$1\" || exit 1\n"
         "done\n"
         "echo \"Submitted batch job 42\"\n";
  ::chmod((dir_ / "bin/sbatch").c_str(), 0755);
  const std::string path = "PATH='" + (dir_ / "bin").string() + "':\"$PATH\"";
  ASSERT_EQ(std::system(("cd '" + dir_.string() + "' && " + path + " sbatch '" + script.string() +
                         "' > sbatch.out 2>&1")
                            .c_str()),
            0)
      << slurp(dir_ / "sbatch.out");
  EXPECT_FALSE(fs::exists(dir_ / "cluster/summary.csv"));  // array tasks leave it to gather
  ASSERT_EQ(std::system(("sh '" + (dir_ / "cluster/gather.sh").string() + "' > '" +
                         (dir_ / "gather.out").string() + "' 2>&1")
                            .c_str()),
            0)
      << slurp(dir_ / "gather.out");
  EXPECT_NE(slurp(dir_ / "gather.out").find("3 done"), std::string::npos) << slurp(dir_ / "gather.out");
  const auto a = csvRows(dir_ / "local/summary.csv"), b = csvRows(dir_ / "cluster/summary.csv");
  ASSERT_EQ(a.size(), 4u);
  ASSERT_EQ(b.size(), 4u);
  EXPECT_EQ(a[0], b[0]);
  for (std::size_t r = 1; r < 4; ++r)
    for (const char* k :
         {"run", "state", "end", "steps", "flattening_ratio_final", "splashed", "ejected_mass_fraction"})
      EXPECT_EQ(column(a, r, k), column(b, r, k)) << k << " of row " << r;
}

TEST_F(Sweep, ABadGridPointIsRefusedBeforeAnythingRuns) {
  EXPECT_EQ(run(sweep("--grid droplet.impact_angle=0,95", "s"), "a"), 2);
  EXPECT_NE(slurp(dir_ / "a.err").find("grid point impact_angle=95"), std::string::npos)
      << slurp(dir_ / "a.err");
  EXPECT_NE(slurp(dir_ / "a.err").find("droplet.impact_angle"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "s"));
  EXPECT_EQ(run(sweep("--grid droplet.impact_angle", "s"), "b"), 2);
  EXPECT_NE(slurp(dir_ / "b.err").find("expected key=value1,value2"), std::string::npos)
      << slurp(dir_ / "b.err");
  EXPECT_EQ(run(sweep("--grid droplet.impact_angle=0,45", "s") + " --only 2", "c"), 2);
  EXPECT_NE(slurp(dir_ / "c.err").find("past the grid's last run (1)"), std::string::npos)
      << slurp(dir_ / "c.err");
}
