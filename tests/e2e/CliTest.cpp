// The command line end to end: errors name the file, line, key and what is allowed, exit non-zero,
// and never touch earlier output; a short run writes every contract array at exact times.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "PvdIndex.h"

namespace fs = std::filesystem;

namespace {

const std::string kExe = SPLATSPH_EXE;
const std::string kSource = SPLAT_SOURCE_DIR;

struct CliResult {
  int code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("splat_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
            "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  CliResult run(const std::string& args, const std::string& env = "") {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string cmd = "cd '" + dir_.string() + "' && " + env + " '" + kExe + "' " + args + " >'" +
                            out.string() + "' 2>'" + err.string() + "' </dev/null";
    const int status = std::system(cmd.c_str());
    CliResult r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  std::string smokeCase() const { return kSource + "/cases/smoke-2d.toml"; }
  fs::path dir_;
};

}  // namespace

TEST_F(Cli, VersionHasGitRevision) {
  const auto r = run("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("git "), std::string::npos) << r.out;
}

TEST_F(Cli, UnknownSubcommandIsNamed) {
  for (const char* args : {"frobnicate", "frobnicate --help"}) {
    const auto r = run(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.err.find("unknown subcommand 'frobnicate'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("run, check"), std::string::npos) << r.err;  // what is allowed
  }
}

TEST_F(Cli, OptionHelpAndRangesReadWell) {
  const auto help = run("calibrate --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("--no-oscillation"), std::string::npos) << help.out;
  EXPECT_EQ(help.out.find("{false}"), std::string::npos) << help.out;
  const auto bench = run("bench --threads 0");
  EXPECT_EQ(bench.code, 2);
  EXPECT_NE(bench.err.find("--threads"), std::string::npos) << bench.err;
  EXPECT_LT(bench.err.size(), 200u) << bench.err;  // not a 300-digit range
}

// The scenes of DualSPHysics' benchmark (issue 15): its fluid count and h, and the fluid rate beside the
// total one, each from the steps and the wall time of the run.
TEST_F(Cli, BenchOnDualSphysicsSceneReportsFluidParticleSteps) {
  const auto r = run("bench --cases '" + kSource +
                     "/cases/bench' --scene 2d --steps 20 --warmup 2 --threads 1 --json b.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir_ / "b.json"));
  ASSERT_EQ(j.size(), 1u);
  const auto& b = j[0];
  EXPECT_EQ(b["fluid_particles"].get<long>(), 3200);  // DualSPHysics' 40 x 80
  EXPECT_GT(b["particles"].get<long>(), 3200);
  const double wall = b["wall_seconds"].get<double>();
  EXPECT_NEAR(b["fluid_particle_steps_per_second"].get<double>(), 3200.0 * 20 / wall,
              1e-6 * 3200 * 20 / wall);
  EXPECT_NEAR(b["particle_steps_per_second"].get<double>(), b["particles"].get<double>() * 20 / wall,
              1e-6 * b["particles"].get<double>() * 20 / wall);
  // Wendland C2 at h = sqrt(2) dx: support 2.83 dx, about pi 2.83^2 = 25 neighbours in the bulk.
  EXPECT_GT(b["mean_neighbours"].get<double>(), 18.0);
  EXPECT_LT(b["mean_neighbours"].get<double>(), 26.0);
  EXPECT_NE(r.out.find("Mfluid-st/s"), std::string::npos) << r.out;
}

// Without a wait policy of the user's, the solver runs with passive waiting after a short spin
// (main.cpp); a policy or spin count the user set is kept. run.json records what the run had.
TEST_F(Cli, PassiveWaitingUnlessTheUserChoseAPolicy) {
  const std::string args =
      "run '" + smokeCase() + "' -o o -q --force --set time.end=1e-8 --set time.output_interval=1e-8";
  struct Expected {
    std::string env, policy, spin;
  };
  for (const Expected& e : {Expected{"env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT", "PASSIVE", "300"},
                            Expected{"env -u OMP_WAIT_POLICY GOMP_SPINCOUNT=5000", "PASSIVE", "5000"},
                            Expected{"env -u GOMP_SPINCOUNT OMP_WAIT_POLICY=active", "active", ""}}) {
    const auto r = run(args, e.env);
    ASSERT_EQ(r.code, 0) << r.err;
    const auto run_json = nlohmann::json::parse(slurp(dir_ / "o/run.json"));
    EXPECT_EQ(run_json.value("omp_wait_policy", ""), e.policy) << e.env;
    EXPECT_EQ(run_json.value("gomp_spincount", ""), e.spin) << e.env;
  }
}

TEST_F(Cli, MissingCaseFile) {
  const auto r = run("check nowhere.toml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("nowhere.toml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
}

TEST_F(Cli, UnknownKeyWithItsLine) {
  write("bad.toml", "name = \"bad\"\n[droplet]\ndiameter = 6e-5\ncolour = \"red\"\n");
  const auto r = run("check bad.toml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.toml:4"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("droplet.colour"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("unknown key"), std::string::npos) << r.err;
}

TEST_F(Cli, WrongType) {
  write("bad.toml", "[numerics]\nspacing = \"fine\"\n");
  const auto r = run("run bad.toml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.toml:2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("numerics.spacing"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("expected a number"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out")) << "bad input must not create output";
}

TEST_F(Cli, NegativeDiameter) {
  write("bad.toml", "name = \"neg\"\n[droplet]\n\ndiameter = -60e-6\n");
  auto r = run("check bad.toml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.toml:4"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("droplet.diameter"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("> 0"), std::string::npos) << r.err;
  r = run("check '" + smokeCase() + "' --set droplet.diameter=-1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--set droplet.diameter"), std::string::npos) << r.err;
}

TEST_F(Cli, CheckPrintsTheNumbersBeforeRunning) {
  const auto r = run("check --brief '" + kSource + "/cases/ysz-2d-45deg.toml'");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* s : {"Re ", "We ", "Oh ", "K = We^1/2 Re^1/4", "critical angle", "Stefan number",
                        "particles", "dt (initial)", "governed by", "steps to", "memory"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
  // Re at 45 degrees: 5890 * 60e-6 * 80 cos 45 / 0.008 = 2498.9.
  EXPECT_NE(r.out.find("2498.9"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  // A case without a droplet (a dam break) has no droplet values and no impact groups to print.
  const auto dam = run("check --brief '" + kSource + "/cases/validation/dambreak-2d.toml'");
  ASSERT_EQ(dam.code, 0) << dam.err;
  EXPECT_NE(dam.out.find("droplet               none"), std::string::npos) << dam.out;
  EXPECT_EQ(dam.out.find("V = 80"), std::string::npos) << dam.out;
  EXPECT_EQ(dam.out.find("We  (Eq. 15)"), std::string::npos) << dam.out;
  EXPECT_NE(dam.out.find("particles"), std::string::npos) << dam.out;
}

TEST_F(Cli, ExistingOutputNeedsForceAndSurvivesWithout) {
  fs::create_directories(dir_ / "o");
  write("o/precious.txt", "earlier result");
  auto r = run("run '" + smokeCase() + "' -o o --set time.end=2e-8 --set time.output_interval=1e-8");
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'o'"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(dir_ / "o/precious.txt"), "earlier result");
  r = run("run '" + smokeCase() + "' -o o --force -q --set time.end=2e-8 --set time.output_interval=1e-8");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "o/smoke-2d.pvd"));
  EXPECT_EQ(slurp(dir_ / "o/precious.txt"), "earlier result") << "--force replaces run outputs only";
}

TEST_F(Cli, ShortRunWritesTheFrameContract) {
  const auto r =
      run("run '" + smokeCase() + "' -o o -q --set time.end=1e-7 --set time.output_interval=2.5e-8");
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const auto entries = splat::PvdIndex::read((dir_ / "o/smoke-2d.pvd").string());
  ASSERT_EQ(entries.size(), 5u);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    EXPECT_EQ(entries[k].time, std::min(k * 2.5e-8, 1e-7)) << k;
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((dir_ / "o" / entries[k].file).string().c_str());
    reader->Update();
    vtkPolyData* pd = reader->GetOutput();
    ASSERT_GT(pd->GetNumberOfPoints(), 100);
    EXPECT_EQ(pd->GetNumberOfVerts(), pd->GetNumberOfPoints());
    for (const char* a :
         {"Velocity", "Density", "Pressure", "Mass", "Temperature", "InternalEnergy", "LiquidFraction",
          "Phase", "Kind", "Id", "Ejected"})  // Ejected: enthalpy phase model
      ASSERT_NE(pd->GetPointData()->GetArray(a), nullptr) << a;
    EXPECT_EQ(pd->GetPointData()->GetArray("Velocity")->GetNumberOfComponents(), 3);
    for (const char* a :
         {"TimeValue", "Step", "Dimension", "ParticleSpacing", "SmoothingLength", "DropletDiameter",
          "ImpactAngle", "ImpactSpeed", "MeltingTemperature", "SubstrateOrigin", "SubstrateNormal"})
      ASSERT_NE(pd->GetFieldData()->GetArray(a), nullptr) << a;
    EXPECT_EQ(pd->GetFieldData()->GetArray("TimeValue")->GetComponent(0, 0), entries[k].time);
    EXPECT_DOUBLE_EQ(pd->GetFieldData()->GetArray("ImpactAngle")->GetComponent(0, 0), 45.0);
    EXPECT_EQ(pd->GetFieldData()->GetArray("Dimension")->GetComponent(0, 0), 2.0);
    double b[6];
    pd->GetBounds(b);
    EXPECT_EQ(b[2], 0.0);  // 2D lies in the x-z plane
    EXPECT_EQ(b[3], 0.0);
    if (k == 0) {  // droplet moves along +x and down at 45 degrees
      auto* v = pd->GetPointData()->GetArray("Velocity");
      auto* kind = pd->GetPointData()->GetArray("Kind");
      for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
        if (kind->GetComponent(i, 0) == 0) {
          EXPECT_NEAR(v->GetComponent(i, 0), 80.0 * std::sqrt(0.5), 1e-9);
          EXPECT_NEAR(v->GetComponent(i, 2), -80.0 * std::sqrt(0.5), 1e-9);
          break;
        }
    }
  }
  const auto run_json = nlohmann::json::parse(slurp(dir_ / "o/run.json"));
  for (const char* key : {"version", "case", "threads", "wall_time_s", "steps", "dt", "end"})
    EXPECT_TRUE(run_json.contains(key)) << key;
  EXPECT_EQ(run_json["end"], "completed");
  // The command line as given, argument by argument.
  ASSERT_TRUE(run_json.contains("command_line"));
  const auto& argv = run_json["command_line"];
  ASSERT_GE(argv.size(), 4u);
  EXPECT_EQ(argv[1], "run");
  EXPECT_EQ(argv[2], smokeCase());
  EXPECT_EQ(argv.back(), "time.output_interval=2.5e-8");
  EXPECT_GT(run_json["dt"]["steps"].get<long>(), 0);
  EXPECT_FALSE(run_json["dt"]["governing"].empty());
  std::istringstream diag(slurp(dir_ / "o/diagnostics.csv"));
  std::string line;
  int rows = 0;
  while (std::getline(diag, line)) ++rows;
  EXPECT_EQ(rows, 1 + 5);
  EXPECT_TRUE(fs::exists(dir_ / "o/case.resolved.toml"));
}

TEST_F(Cli, InstabilityStopsWithStepParticleAndQuantityAndKeepsFrames) {
  // A fixed dt 100x above the CFL limit must blow up; the solver has to notice and say where.
  const auto r = run("run '" + smokeCase() +
                     "' -o o -q --set time.mode=fixed --set time.dt=5e-9 "
                     "--set time.end=2e-6 --set time.output_interval=5e-8");
  EXPECT_EQ(r.code, 4) << r.err << r.out;
  EXPECT_NE(r.err.find("unstable at step"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("particle"), std::string::npos) << r.err;
  const auto entries = splat::PvdIndex::read((dir_ / "o/smoke-2d.pvd").string());
  ASSERT_GE(entries.size(), 1u);
  for (const auto& e : entries) EXPECT_TRUE(fs::exists(dir_ / "o" / e.file)) << e.file;
  const auto run_json = nlohmann::json::parse(slurp(dir_ / "o/run.json"));
  EXPECT_EQ(run_json["end"], "unstable");
}

TEST_F(Cli, CheckWarnsBeforeAnythingRuns) {
  // A fixed dt 141x the CFL limit of the smoke case (0.25 h / (c0 + V) = 7.1e-10 s): warned with the limit.
  auto r = run("check --brief '" + smokeCase() + "' --set time.mode=fixed --set time.dt=1e-7");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("## Warnings: 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("warning: time.dt: 1e-07 s is 141x the stable limit 7.1e-10 s"), std::string::npos)
      << r.out;
  // ... and the steps check times for the wall-time estimate show it: the run cannot go on as it is.
  EXPECT_NE(
      r.out.find("warning: time: the first steps, timed for the estimate, went unstable: unstable at step"),
      std::string::npos)
      << r.out;
  r = run("check --brief '" + smokeCase() + "' --set time.mode=fixed --set time.dt=5e-10");
  EXPECT_NE(r.out.find("## Warnings: none"), std::string::npos) << r.out;
  // A droplet 4 spacings across (12 particles) is allowed but warned about; the disk estimate is printed.
  r = run("check --brief '" + smokeCase() + "' --set numerics.spacing=7.5e-6");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("warning: numerics.spacing: the droplet is only 4 spacings across (12 particles)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("MiB on disk"), std::string::npos) << r.out;
  // The reference case's tension limit (2e7 Pa, for c0 = 800 m/s) at 10 m/s (c0 = 100 m/s, whose largest
  // tension is 5890 * 100^2 / 7 = 8.41e6 Pa) limits nothing; at 80 m/s it is not warned about.
  const std::string ref = kSource + "/cases/ysz-2d-45deg.toml";
  auto slow = run("check --brief --no-timing '" + ref + "' --set droplet.speed=10");
  EXPECT_NE(
      slow.out.find("warning: numerics.cavitation_pressure: 2e+07 Pa is beyond the largest tension of the "
                    "Tait EOS at c0 = 100 m/s (rho0 c0^2/gamma = 8.41e+06 Pa)"),
      std::string::npos)
      << slow.out;
  slow = run("check --brief --no-timing '" + ref + "'");
  EXPECT_EQ(slow.out.find("cavitation_pressure"), std::string::npos) << slow.out;
  // The wall time, from a few timed steps (issue 16, item 4); --no-timing spends nothing.
  const auto at = r.out.find("wall time (estimate)  ");
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_GT(std::stod(r.out.substr(at + 22)), 0.0) << r.out.substr(at);
  EXPECT_NE(r.out.find("ms a step (timed over 20 steps"), std::string::npos) << r.out;
  r = run("check --brief --no-timing '" + smokeCase() + "'");
  EXPECT_EQ(r.out.find("wall time"), std::string::npos) << r.out;
  // Frames that would fill a disk: 18001 frames of the study-numerics case's 0.2 MiB.
  r = run("check --brief --no-timing '" + kSource +
          "/cases/ysz-2d-45deg-study-numerics.toml' --set time.end=9e-4 --set time.output_interval=5e-8");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("warning: time.output_interval: 18001 frames may take 3.5 GiB"), std::string::npos)
      << r.out;
  // run prints the same warnings before it starts.
  r = run("run '" + smokeCase() +
          "' -o o -q --set numerics.spacing=7.5e-6 --set time.end=1e-8 "
          "--set time.output_interval=1e-8");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: numerics.spacing"), std::string::npos) << r.err;
}

TEST_F(Cli, AFrameThatBlewUpIsNeverWritten) {
  // dt = 1e-7 s blows the smoke case up in its first step, and with a frame every step the blown-up
  // state is due for output before the stepper's own check at the next step sees it.
  const auto r = run("run '" + smokeCase() +
                     "' -o o -q --set time.mode=fixed --set time.dt=1e-7 --set time.output_interval=1e-7");
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_NE(r.err.find("unstable at step 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("which is not written"), std::string::npos) << r.err;
  const auto entries = splat::PvdIndex::read((dir_ / "o/smoke-2d.pvd").string());
  ASSERT_EQ(entries.size(), 1u) << "only the initial frame is good";
  EXPECT_EQ(entries[0].time, 0.0);
  std::size_t vtp = 0;
  for (const auto& f : fs::directory_iterator(dir_ / "o/frames")) vtp += f.path().extension() == ".vtp";
  EXPECT_EQ(vtp, 1u);
}

TEST_F(Cli, ForceRemovesTheIndexOfAnEarlierRunUnderAnotherName) {
  const std::string args = "' -o o -q --set time.end=2e-8 --set time.output_interval=1e-8";
  ASSERT_EQ(run("run '" + smokeCase() + args).code, 0);
  ASSERT_TRUE(fs::exists(dir_ / "o/smoke-2d.pvd"));
  write("o/mine.pvd",
        "<VTKFile type=\"Collection\"><Collection><DataSet file=\"elsewhere/a.vtp\"/>"
        "</Collection></VTKFile>\n");
  const auto r = run("run '" + smokeCase() + args + " --force --set name=renamed");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "o/renamed.pvd"));
  EXPECT_FALSE(fs::exists(dir_ / "o/smoke-2d.pvd")) << "an index of deleted frames was left behind";
  EXPECT_TRUE(fs::exists(dir_ / "o/mine.pvd")) << "a .pvd that does not index frames/ is not the run's";
}

// A real full disk: a 300 kB tmpfs (needs the right to mount; skipped where there is none, the
// /dev/full test FrameWriter.AFullDiskLeavesNoTruncatedFrameAndKeepsTheIndex covers the writer anyway).
TEST_F(Cli, AFullDiskStopsTheRunWithCompleteFramesOnly) {
  fs::create_directories(dir_ / "disk");
  if (std::system(
          ("mount -t tmpfs -o size=300k tmpfs '" + (dir_ / "disk").string() + "' 2>/dev/null").c_str()) != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here";
  const auto r = run("run '" + smokeCase() + "' -o disk/o -q --set time.output_interval=1e-8");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("the disk is full"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("complete frames"), std::string::npos) << r.err;
  const auto entries = splat::PvdIndex::read((dir_ / "disk/o/smoke-2d.pvd").string());
  EXPECT_GT(entries.size(), 2u);
  EXPECT_LT(entries.size(), 101u);
  std::size_t vtp = 0;
  for (const auto& f : fs::directory_iterator(dir_ / "disk/o/frames")) {
    EXPECT_EQ(f.path().extension(), ".vtp") << f.path() << " (a temporary file was left)";
    ++vtp;
  }
  EXPECT_EQ(vtp, entries.size()) << "every frame on disk is indexed, and no more";
  for (const auto& e : entries) {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((dir_ / "disk/o" / e.file).string().c_str());
    reader->Update();
    EXPECT_GT(reader->GetOutput()->GetNumberOfPoints(), 0) << e.file;
  }
  for (const auto& f : fs::directory_iterator(dir_ / "disk/o"))
    EXPECT_NE(f.path().extension(), ".tmp") << f.path();
  std::system(("umount '" + (dir_ / "disk").string() + "'").c_str());
}

class CliSignal : public Cli, public ::testing::WithParamInterface<int> {};

// Ctrl-C, and the signals that timeout, Slurm and docker stop send (SIGTERM) or a closed terminal
// (SIGHUP): each writes a last frame, a valid index and run.json "interrupted", exit 128 + signal.
TEST_P(CliSignal, WritesALastFrameAndAValidIndex) {
  const int sig = GetParam();
  const std::string cmd = "cd '" + dir_.string() + "' && exec '" + kExe + "' run '" + smokeCase() +
                          "' -o o -q --set time.end=1e-3 --set time.output_interval=1e-4 >out.txt 2>err.txt";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until the initial frame exists, then interrupt.
  for (int i = 0; i < 200 && !fs::exists(dir_ / "o/smoke-2d.pvd"); ++i) usleep(50000);
  usleep(300000);
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + sig) << slurp(dir_ / "err.txt");
  const auto entries = splat::PvdIndex::read((dir_ / "o/smoke-2d.pvd").string());
  ASSERT_EQ(entries.size(), 2u);  // the initial frame and the one written at the interrupt
  EXPECT_GT(entries[1].time, 0.0);
  EXPECT_LT(entries[1].time, 1e-4);
  const auto run_json = nlohmann::json::parse(slurp(dir_ / "o/run.json"));
  EXPECT_EQ(run_json["end"], "interrupted");
  EXPECT_EQ(run_json["final_time"].get<double>(), entries[1].time);
}
INSTANTIATE_TEST_SUITE_P(
    Signals, CliSignal, ::testing::Values(SIGINT, SIGTERM, SIGHUP), [](const auto& info) {
      return std::string(info.param == SIGINT ? "SIGINT" : info.param == SIGTERM ? "SIGTERM" : "SIGHUP");
    });

namespace {

/// The columns of a CSV file by name (empty cells: NaN).
std::map<std::string, std::vector<double>> readCsv(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string n; std::getline(hs, n, ',');) names.push_back(n);
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string v;
    for (const std::string& n : names) {
      std::getline(ls, v, ',');
      cols[n].push_back(v.empty() ? std::nan("") : std::stod(v));
    }
  }
  return cols;
}

/// The series `quantity` of `run` in plots.json's plot `plot`.
const nlohmann::json* series(const nlohmann::json& plots, const std::string& plot, const std::string& run,
                             const std::string& quantity) {
  for (const auto& s : plots["series"][plot])
    if (s["run"] == run && s["quantity"] == quantity) return &s;
  return nullptr;
}

/// Every value of a plotted series equals scale x the table's column (NaN drawn as a gap, null).
void expectSeriesEquals(const nlohmann::json& plots, const std::string& plot, const std::string& run,
                        const std::string& quantity, const std::vector<double>& column, double scale = 1.0,
                        double offset = 0.0) {
  const nlohmann::json* s = series(plots, plot, run, quantity);
  ASSERT_NE(s, nullptr) << plot << " has no series " << quantity << " of " << run;
  ASSERT_EQ((*s)["values"].size(), column.size()) << plot << "/" << quantity;
  for (std::size_t k = 0; k < column.size(); ++k) {
    const auto& v = (*s)["values"][k];
    if (std::isnan(column[k])) {
      EXPECT_TRUE(v.is_null()) << plot << "/" << quantity << " row " << k;
    } else {
      ASSERT_TRUE(v.is_number()) << plot << "/" << quantity << " row " << k;
      EXPECT_NEAR(v.get<double>(), scale * (column[k] - offset), 1e-9 * std::abs(scale * column[k]) + 1e-300)
          << plot << "/" << quantity << " row " << k;
    }
  }
}

bool isPng(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in && std::string(magic + 1, 3) == "PNG" && fs::file_size(p) > 10000;
}

}  // namespace

TEST_F(Cli, MetricsPlotsDrawTheTables) {
  ASSERT_EQ(run("run '" + smokeCase() + "' -o r -q").code, 0);
  const auto r = run("metrics r/smoke-2d.pvd --plot");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("plots: 6 files in r/plots"), std::string::npos) << r.out;
  for (const char* f : {"flattening", "mass", "phases", "front", "speed", "energy"})
    EXPECT_TRUE(isPng(dir_ / "r" / "plots" / (std::string(f) + ".png"))) << f;
  const nlohmann::json plots = nlohmann::json::parse(slurp(dir_ / "r/plots/plots.json"));
  const auto m = readCsv(dir_ / "r/metrics.csv");
  const auto d = readCsv(dir_ / "r/diagnostics.csv");
  expectSeriesEquals(plots, "flattening", "r", "FlatteningRatio", m.at("FlatteningRatio"));
  expectSeriesEquals(plots, "mass", "r", "EjectedMassFraction", m.at("EjectedMassFraction"));
  expectSeriesEquals(plots, "mass", "r", "DepositedMassFraction", m.at("EjectedMassFraction"), -1.0, 1.0);
  for (const char* q : {"SolidMassFraction", "MushyMassFraction", "LiquidMassFraction"})
    expectSeriesEquals(plots, "phases", "r", q, m.at(q));
  expectSeriesEquals(plots, "front", "r", "FrontHeightMean", m.at("FrontHeightMean"), 1e6);
  expectSeriesEquals(plots, "speed", "r", "max_speed", d.at("max_speed"));
  expectSeriesEquals(plots, "energy", "r", "total_energy", d.at("total_energy"), 1.0,
                     d.at("total_energy")[0]);
  // The Neumann front of YSZ at 3000 K on a 500 K wall: lambda 0.78 (docs/validation.md), s = 2 lambda
  // sqrt(alpha_s t).
  const nlohmann::json inputs = nlohmann::json::parse(slurp(dir_ / "r/plots/plot_inputs.json"));
  const double lambda = inputs["runs"][0]["neumann"]["lambda"],
               alpha = inputs["runs"][0]["neumann"]["alpha_s"];
  EXPECT_NEAR(lambda, 0.78, 0.03);
  EXPECT_NEAR(alpha, 2.0 / (5890.0 * 580.0), 1e-12);
  const nlohmann::json* s = series(plots, "front", "r", "NeumannFront");
  ASSERT_NE(s, nullptr);
  const double t = (*s)["time"].back(), front = (*s)["values"].back();
  EXPECT_NEAR(front, 1e6 * 2 * lambda * std::sqrt(alpha * t), 1e-9);
  // A 2D run: no correlation line, and the plot says why.
  EXPECT_TRUE(inputs["runs"][0]["correlation"].is_null());
  EXPECT_NE(plots["notes"]["flattening"].dump().find("2D: no correlation applies"), std::string::npos);
}

TEST_F(Cli, CompareOverlaysTheRunsPlots) {
  ASSERT_EQ(run("run '" + smokeCase() + "' -o a -q --set time.end=0.5e-6").code, 0);
  ASSERT_EQ(run("run '" + smokeCase() + "' -o b -q --set time.end=0.5e-6 --set droplet.impact_angle=0").code,
            0);
  auto r = run("compare a/smoke-2d.pvd b/smoke-2d.pvd -o cmp --labels 45deg,normal");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json plots = nlohmann::json::parse(slurp(dir_ / "cmp/plots.json"));
  for (const char* label : {"45deg", "normal"}) {
    const auto m = readCsv(dir_ / "cmp" / label / "metrics.csv");
    expectSeriesEquals(plots, "flattening", label, "FlatteningRatio", m.at("FlatteningRatio"));
    expectSeriesEquals(plots, "phases", label, "LiquidMassFraction", m.at("LiquidMassFraction"));
  }
  EXPECT_TRUE(isPng(dir_ / "cmp/flattening.png"));
  // The runs differ, so the overlay is of two different curves.
  EXPECT_NE(series(plots, "flattening", "45deg", "FlatteningRatio")->at("values"),
            series(plots, "flattening", "normal", "FlatteningRatio")->at("values"));
  // Bad input is named.
  r = run("compare a/smoke-2d.pvd b/smoke-2d.pvd -o cmp2 --labels one");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--labels gives 1 labels for 2 runs"), std::string::npos) << r.err;
  r = run("compare a/smoke-2d.pvd a/diagnostics.csv -o cmp3");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("is not a run index (.pvd)"), std::string::npos) << r.err;
  // Two runs in folders of the same name get distinct labels.
  fs::create_directories(dir_ / "x");
  fs::copy(dir_ / "b", dir_ / "x" / "a", fs::copy_options::recursive);
  r = run("compare a/smoke-2d.pvd x/a/smoke-2d.pvd -o cmp4");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "cmp4/a-2/metrics.csv"));
}
