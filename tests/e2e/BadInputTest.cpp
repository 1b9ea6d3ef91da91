// The bad-input corpus (tests/data/bad/cases): every file is refused by `check` and by `run` with the
// exit code and the words its header names, and `run` writes nothing.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const std::string kExe = SPLATSPH_EXE;
const fs::path kCorpus = fs::path(SPLAT_SOURCE_DIR) / "tests/data/bad/cases";

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Expectation {
  int exit_code = -1;
  std::string message;
};

/// "# expect-exit: N" and "# expect-message: words" from the file's header.
Expectation expectationOf(const fs::path& file) {
  Expectation e;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    const auto value = [&](const std::string& tag) { return line.substr(tag.size()); };
    if (line.rfind("# expect-exit: ", 0) == 0) e.exit_code = std::stoi(value("# expect-exit: "));
    if (line.rfind("# expect-message: ", 0) == 0) e.message = value("# expect-message: ");
  }
  return e;
}

std::vector<std::string> corpus() {
  std::vector<std::string> names;
  for (const auto& f : fs::directory_iterator(kCorpus))
    if (f.path().extension() == ".toml") names.push_back(f.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

class BadCase : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("splat_bad_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  /// Runs splatsph in the scratch folder; returns the exit code, stderr in err.
  int run(const std::string& args, std::string& err) {
    const fs::path out = dir_ / "stdout.txt", errf = dir_ / "stderr.txt";
    const std::string cmd = "cd '" + dir_.string() + "' && '" + kExe + "' " + args + " >'" + out.string() +
                            "' 2>'" + errf.string() + "' </dev/null";
    const int status = std::system(cmd.c_str());
    err = slurp(errf);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  fs::path dir_;
};

}  // namespace

TEST_P(BadCase, IsRefusedByCheckAndRunWithItsReason) {
  const fs::path file = kCorpus / GetParam();
  const Expectation e = expectationOf(file);
  ASSERT_GE(e.exit_code, 0) << file << " has no '# expect-exit:' line";
  ASSERT_FALSE(e.message.empty()) << file << " has no '# expect-message:' line";
  for (const std::string sub : {"check", "run"}) {
    std::string err;
    const int code = run(sub + " '" + file.string() + "' -" + (sub == "run" ? "o o -q" : "-brief"), err);
    EXPECT_EQ(code, e.exit_code) << sub << " " << GetParam() << "\n" << err;
    EXPECT_NE(err.find(e.message), std::string::npos) << sub << " " << GetParam() << "\n" << err;
    // The file is named, and the reason comes first: one line, no dump before it.
    EXPECT_EQ(err.rfind("error: ", 0), 0u) << err;
    EXPECT_NE(err.find(GetParam().substr(0, GetParam().size() - 5)), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir_ / "o")) << sub << " wrote output for a refused case";
    EXPECT_FALSE(fs::exists(dir_ / "out")) << sub << " wrote output for a refused case";
  }
}

struct BadFrame {
  std::string file;
  int exit_code;
  std::string message;
};

std::vector<BadFrame> frameCorpus() {
  std::vector<BadFrame> out;
  std::ifstream in(kCorpus.parent_path() / "frames/expected.tsv");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto a = line.find('\t'), b = line.find('\t', a + 1);
    out.push_back({line.substr(0, a), std::stoi(line.substr(a + 1, b - a - 1)), line.substr(b + 1)});
  }
  return out;
}

class BadFrameInput : public BadCase {};

// `metrics` on frames and indexes that break the frame contract: the exit code, and the reason on the
// first line of stderr (no VTK pipeline dump before it), naming the array or frame.
TEST_F(BadFrameInput, MetricsRefusesWithOneClearLine) {
  const auto corpus = frameCorpus();
  ASSERT_GE(corpus.size(), 8u);
  for (const auto& f : corpus) {
    const fs::path file = kCorpus.parent_path() / "frames" / f.file;
    ASSERT_TRUE(fs::exists(file)) << file;
    std::string err;
    const int code = run("metrics '" + file.string() + "' -o m.csv --json m.json", err);
    EXPECT_EQ(code, f.exit_code) << f.file << "\n" << err;
    if (f.exit_code == 0) {
      fs::remove(dir_ / "m.csv");
      continue;
    }
    EXPECT_EQ(err.rfind("error: metrics: ", 0), 0u) << f.file << ": the reason must come first\n" << err;
    const std::string first = err.substr(0, err.find('\n'));
    EXPECT_NE(first.find(f.message), std::string::npos) << f.file << "\n" << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << f.file << ": one line\n" << err;
    EXPECT_FALSE(fs::exists(dir_ / "m.csv")) << f.file;
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadCase, ::testing::ValuesIn(corpus()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = info.param.substr(0, info.param.size() - 5);
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });
