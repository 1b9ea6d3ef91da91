#pragma once
// The output folder of a run: refuses to overwrite without --force, holds case.resolved.toml,
// diagnostics.csv (one row per frame) and run.json (written at the end).
#include <fstream>
#include <string>
#include <vector>

#include "RunLoop.h"
#include "case/Case.h"
#include "output/Frame.h"
#include "sim/Simulation.h"

namespace splat {

class RunFolder {
 public:
  /// Checks `dir`: an existing non-empty folder is an OutputError unless `force`; with `force` its
  /// SplatSPH outputs are removed. Nothing is touched before all checks pass.
  RunFolder(std::string dir, const std::string& name, bool force);

  const std::string& dir() const { return dir_; }
  std::string pvdPath() const { return dir_ + "/" + name_ + ".pvd"; }
  /// Frame file relative to dir(): frames/<name>_NNNNNN.vtp.
  std::string frameFile(long index) const;

  void writeResolvedCase(const Case& c) const;
  void appendDiagnostics(const Diagnostics& d);

  struct RunInfo {
    std::string case_file;
    std::vector<std::string> command_line;  ///< argv of the run, as given
    int threads = 1;
    RunResult result;
    DtStatistics dt;
    RunEstimate estimate;
    double final_time = 0;
    long steps = 0;
  };
  void writeRunJson(const Case& c, const RunInfo& info) const;

 private:
  std::string dir_;
  std::string name_;
  std::ofstream diagnostics_;
};

/// "0.1.0 (git abc123)".
std::string versionString();

}  // namespace splat
