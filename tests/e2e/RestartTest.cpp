// Checkpoint and restart end to end (issue 14, item 9): `splatsph run --restart RUN_DIR` continues a
// run from its last checkpoint, and every frame of the continuation matches the uninterrupted run's
// frame at the same time to 1e-12 relative (bitwise in practice) with the same thread count. SIGKILL at
// any moment -- before the first step, between a frame and its index, during a checkpoint, during a
// restart -- leaves a .pvd that parses as XML and lists only complete frames, and a folder that
// `--restart` continues (or, killed before the first step, refuses with the reason).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLPolyDataReader.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "PvdIndex.h"

namespace fs = std::filesystem;

namespace {

const std::string kExe = SPLATSPH_EXE;
const std::string kSource = SPLAT_SOURCE_DIR;
// Two threads everywhere: a bitwise continuation needs the thread count of the run it continues.
const std::string kRunArgs = "-q -t 2 --set time.end=2e-6 --set time.output_interval=1e-7";

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The frames an index lists, none when there is no index yet.
std::vector<splat::PvdIndex::Entry> entriesIfAny(const fs::path& pvd) {
  return fs::exists(pvd) ? splat::PvdIndex::read(pvd.string()) : std::vector<splat::PvdIndex::Entry>{};
}

struct Frame {
  std::vector<double> points;
  std::map<std::string, std::vector<double>> arrays;
};

/// Reads a frame; fails the test when VTK cannot read it completely.
Frame readFrame(const fs::path& file) {
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(file.c_str());
  r->Update();
  Frame f;
  vtkPolyData* pd = r->GetOutput();
  EXPECT_EQ(r->GetErrorCode(), 0u) << file;
  EXPECT_TRUE(pd && pd->GetNumberOfPoints() > 0) << file << " has no points";
  if (!pd) return f;
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i) {
    double x[3];
    pd->GetPoint(i, x);
    f.points.insert(f.points.end(), x, x + 3);
  }
  for (int k = 0; k < pd->GetPointData()->GetNumberOfArrays(); ++k) {
    vtkDataArray* a = pd->GetPointData()->GetArray(k);
    if (!a) continue;
    auto& v = f.arrays[a->GetName()];
    for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
      for (int c = 0; c < a->GetNumberOfComponents(); ++c) v.push_back(a->GetComponent(t, c));
  }
  return f;
}

/// Largest relative difference between two frames (infinity when their shapes differ).
double frameDifference(const Frame& a, const Frame& b) {
  auto diff = [](const std::vector<double>& x, const std::vector<double>& y) -> double {
    if (x.size() != y.size()) return std::numeric_limits<double>::infinity();
    double worst = 0.0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      const double scale = std::max(std::abs(x[k]), std::abs(y[k]));
      if (x[k] != y[k]) worst = std::max(worst, std::abs(x[k] - y[k]) / scale);
    }
    return worst;
  };
  double worst = diff(a.points, b.points);
  if (a.arrays.size() != b.arrays.size()) return INFINITY;
  for (const auto& [name, values] : a.arrays) {
    const auto it = b.arrays.find(name);
    if (it == b.arrays.end()) return INFINITY;
    worst = std::max(worst, diff(values, it->second));
  }
  return worst;
}

class Restart : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("splat_restart_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
            "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string command(const std::string& args, const std::string& log) const {
    return "cd '" + dir_.string() + "' && exec '" + kExe + "' " + args + " >" + log + ".out 2>" + log +
           ".err";
  }
  /// Runs to the end; the exit code.
  int run(const std::string& args, const std::string& log) const {
    const int status = std::system(command(args, log).c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  /// Starts `args` and SIGKILLs it `seconds` after the index at `pvd` first lists `frames` frames (frames
  /// 0: after the start); true when it was killed (false: it ended first). Moments are set by the run's
  /// progress, so they land where meant on a loaded machine too.
  bool killAt(const std::string& args, std::size_t frames, double seconds, const fs::path& pvd,
              const std::string& log) const {
    const std::string cmd = command(args, log);
    const pid_t pid = fork();
    if (pid == 0) {
      execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    int status = 0;
    auto ended = [&] { return waitpid(pid, &status, WNOHANG) == pid; };
    while (frames > 0 && entriesIfAny(pvd).size() < frames) {
      if (ended()) return false;
      usleep(500);
    }
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
      if (ended()) return false;
      usleep(200);
    }
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
  }
  std::string smoke(const std::string& out) const {
    return "run '" + kSource + "/cases/smoke-2d.toml' -o " + out + " " + kRunArgs;
  }

  /// The folder's index is an XML document that lists only frames VTK reads completely.
  void expectOpenableIndex(const std::string& out, const std::string& when) const {
    const fs::path pvd = dir_ / out / "smoke-2d.pvd";
    if (!fs::exists(pvd)) return;  // killed before its first frame
    vtkNew<vtkXMLDataParser> parser;
    parser->SetFileName(pvd.c_str());
    EXPECT_EQ(parser->Parse(), 1) << when << ": " << pvd << " is not XML";
    const auto entries = splat::PvdIndex::read(pvd.string());
    for (const auto& e : entries) readFrame(dir_ / out / e.file);
  }
  /// Temporary files of writes a kill cut short (the restart removes them).
  long temporaryFiles(const std::string& out) const {
    long n = 0;
    for (const fs::path& d : {dir_ / out, dir_ / out / "frames"})
      for (const auto& entry : fs::directory_iterator(d)) n += entry.path().extension() == ".tmp";
    return n;
  }

  /// Every frame time of `ref` is in `out` with a frame equal to 1e-12 relative; returns the largest
  /// difference.
  double compareWithReference(const std::string& out, const std::string& ref) const {
    const auto a = splat::PvdIndex::read((dir_ / ref / "smoke-2d.pvd").string());
    const auto b = splat::PvdIndex::read((dir_ / out / "smoke-2d.pvd").string());
    double worst = 0.0;
    std::size_t j = 0;
    for (const auto& e : a) {
      while (j < b.size() && b[j].time < e.time) ++j;  // an interrupt's extra frame
      if (j == b.size() || b[j].time != e.time) {
        ADD_FAILURE() << out << " has no frame at t = " << e.time;
        return INFINITY;
      }
      worst =
          std::max(worst, frameDifference(readFrame(dir_ / ref / e.file), readFrame(dir_ / out / b[j].file)));
    }
    EXPECT_LE(worst, 1e-12) << out;
    return worst;
  }

  fs::path dir_;
};

}  // namespace

// Ctrl-C mid-run, then --restart: the continuation's frames are the uninterrupted run's, and run.json
// says where it was taken up; a finished run is refused with what would extend it.
TEST_F(Restart, ContinuesAnInterruptedRunExactly) {
  ASSERT_EQ(run(smoke("ref"), "ref"), 0) << slurp(dir_ / "ref.err");
  const std::string cmd = command(smoke("cut"), "cut");
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  for (int i = 0; i < 400 && entriesIfAny(dir_ / "cut/smoke-2d.pvd").size() < 6; ++i) usleep(5000);
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGINT) << slurp(dir_ / "cut.err");
  const auto cut = splat::PvdIndex::read((dir_ / "cut/smoke-2d.pvd").string());
  ASSERT_GE(cut.size(), 6u);
  ASSERT_LT(cut.back().time, 2e-6);

  ASSERT_EQ(run("run --restart cut", "restart"), 0) << slurp(dir_ / "restart.err");
  EXPECT_NE(slurp(dir_ / "restart.err").find("restart: t = "), std::string::npos);
  const double worst = compareWithReference("cut", "ref");
  std::printf("interrupted at t = %.4g s (frame %zu), continued: largest relative difference %.3g\n",
              cut.back().time, cut.size() - 1, worst);
  EXPECT_EQ(slurp(dir_ / "ref/diagnostics.csv").substr(0, 200),
            slurp(dir_ / "cut/diagnostics.csv").substr(0, 200));
  const auto ref_json = nlohmann::json::parse(slurp(dir_ / "ref/run.json"));
  const auto json = nlohmann::json::parse(slurp(dir_ / "cut/run.json"));
  EXPECT_EQ(json["end"], "completed");
  EXPECT_EQ(json["steps"], ref_json["steps"]);
  EXPECT_EQ(json["dt"]["governing"], ref_json["dt"]["governing"]);
  EXPECT_EQ(json["restarted_from"]["time"].get<double>(), cut.back().time);
  EXPECT_EQ(json["case"]["file"], ref_json["case"]["file"]);

  // The completed run: nothing to continue until time.end moves.
  EXPECT_EQ(run("run --restart cut", "again"), 2);
  EXPECT_NE(slurp(dir_ / "again.err").find("reached time.end = 2e-06 s; pass --set time.end=LATER"),
            std::string::npos)
      << slurp(dir_ / "again.err");
  EXPECT_EQ(run("run --restart cut --set numerics.spacing=1e-6", "other"), 2);
  EXPECT_NE(slurp(dir_ / "other.err").find("only time.end, time.max_steps, output.max_frames may change"),
            std::string::npos)
      << slurp(dir_ / "other.err");
  ASSERT_EQ(run("run --restart cut --set time.end=2.5e-6", "extend"), 0) << slurp(dir_ / "extend.err");
  const auto extended = splat::PvdIndex::read((dir_ / "cut/smoke-2d.pvd").string());
  EXPECT_NEAR(extended.back().time, 2.5e-6, 1e-18);
  EXPECT_EQ(extended.size(), 21u + 1u + 5u);  // the 21 frames to 2 us, the interrupt's, 5 more to 2.5 us
}

// SIGKILL at moments spread over a whole run (and once more during the restart): each time the index
// opens and lists only complete frames, and the folder continues to the uninterrupted run's frames.
// A moment is "when the index first lists n frames, plus a few milliseconds" (between a frame, its
// index, its diagnostics row and the checkpoint), or a few milliseconds after the start.
TEST_F(Restart, SigkillAtAnyMomentLeavesAnOpenableIndexAndARestartableFolder) {
  ASSERT_EQ(run(smoke("ref"), "ref"), 0) << slurp(dir_ / "ref.err");
  struct Moment {
    std::size_t frames;
    double seconds;
  };
  const std::vector<Moment> moments{{0, 0.0005}, {0, 0.005}, {0, 0.05},   {1, 0.0},    {2, 0.001},
                                    {5, 0.003},  {8, 0.0},   {11, 0.002}, {15, 0.004}, {18, 0.001}};
  int killed = 0, before_first_step = 0, cut_writes = 0;
  for (std::size_t k = 0; k < moments.size(); ++k) {
    const std::string out = "k" + std::to_string(k);
    const fs::path pvd = dir_ / out / "smoke-2d.pvd";
    const bool was_killed = killAt(smoke(out), moments[k].frames, moments[k].seconds, pvd, out);
    killed += was_killed;
    const std::string when = "SIGKILL " + std::to_string(moments[k].seconds) + " s after frame " +
                             std::to_string(static_cast<long>(moments[k].frames) - 1);
    expectOpenableIndex(out, when);
    if (!fs::exists(dir_ / out / "checkpoint.bin")) {  // killed before the first step
      ++before_first_step;
      EXPECT_EQ(run("run --restart " + out, out + "r"), 2) << when;
      const std::string err = slurp(dir_ / (out + "r.err"));
      EXPECT_TRUE(err.find("stopped before its first step") != std::string::npos ||
                  err.find("no such run folder") != std::string::npos)
          << when << ": " << err;
      EXPECT_TRUE(entriesIfAny(pvd).empty());
      continue;
    }
    const std::size_t frames_at_kill = entriesIfAny(pvd).size();
    const long left = temporaryFiles(out);
    cut_writes += left > 0;
    if (k == 6) {  // kill the restart too, three frames on
      killAt("run --restart " + out + " -q", frames_at_kill + 3, 0.002, pvd, out + "r1");
      expectOpenableIndex(out, when + ", then during the restart");
    }
    const int code = run("run --restart " + out + " -q", out + "r");
    if (!was_killed) {  // it ended before the kill: nothing to continue
      EXPECT_EQ(code, 2);
    } else {
      ASSERT_EQ(code, 0) << when << ": " << slurp(dir_ / (out + "r.err"));
    }
    EXPECT_EQ(temporaryFiles(out), 0) << when << ": the restart left a temporary file";
    const double worst = compareWithReference(out, "ref");
    std::printf("%-38s frames %zu -> %zu, largest relative difference %.3g%s\n", when.c_str(), frames_at_kill,
                splat::PvdIndex::read(pvd.string()).size(), worst, left ? " (killed inside a write)" : "");
  }
  EXPECT_GE(killed, 9);
  std::printf("%d of %zu runs killed (%d before the first step, %d inside a write)\n", killed, moments.size(),
              before_first_step, cut_writes);
}
