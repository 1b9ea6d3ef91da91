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

  /// Takes up the folder of a run being restarted from a checkpoint taken after `frames` frames:
  /// removes what the checkpoint does not cover (later frames, diagnostics rows, run.json, temporary
  /// files of an interrupted write) and appends from there. Throws OutputError when it is not such a folder.
  static RunFolder resume(const std::string& dir, const std::string& name, long frames);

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
    long frames = 0;  ///< frames in the .pvd at the end (a restarted run's earlier ones included)
    /// A restarted run: where it was taken up and the wall time before (every earlier segment).
    bool restarted = false;
    double restart_time = 0, restart_wall_seconds = 0;
    long restart_step = 0, restart_frames = 0;
  };
  void writeRunJson(const Case& c, const RunInfo& info) const;

 private:
  RunFolder(std::string dir, std::string name) : dir_(std::move(dir)), name_(std::move(name)) {}
  std::string dir_;
  std::string name_;
  std::ofstream diagnostics_;
};

/// "0.1.0 (git abc123)".
std::string versionString();

}  // namespace splat
