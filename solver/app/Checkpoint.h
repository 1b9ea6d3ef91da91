#pragma once
// The checkpoint of a run (RUN_DIR/checkpoint.bin): the simulation's complete state after a frame,
// the case it runs exactly as it ran (every number bit for bit: case.resolved.toml rounds to 12
// digits and converts degrees), and where the output stood. `splatsph run --restart RUN_DIR`
// continues from it, and the continuation matches the uninterrupted run bit for bit with the same
// thread count (docs/output-format.md, "Checkpoint and restart").
#include <string>
#include <vector>

#include "case/Case.h"
#include "case/CaseReader.h"
#include "common/StateArchive.h"
#include "sim/Simulation.h"

namespace splat {

/// Where the run stood when the checkpoint was written.
struct CheckpointInfo {
  long outputs = 0;           ///< scheduled output times reached (OutputSchedule index of the last)
  long frames = 0;            ///< frames the .pvd listed, this one included
  double wall_seconds = 0.0;  ///< wall time of the run so far, every earlier restart included
  int threads = 1;            ///< OpenMP threads it ran with (a bitwise continuation needs the same)
  std::string end;            ///< runEndName of the segment when it was its last frame, else ""
  std::string case_file;      ///< the case file the run was started from (run.json)
};

/// The file name inside a run folder.
inline const char* checkpointFileName() { return "checkpoint.bin"; }

/// Writes the checkpoint atomically (a temporary file renamed into place): a kill at any moment
/// leaves the previous checkpoint or this one. Throws OutputError when the disk refuses it.
void writeCheckpoint(const std::string& path, const Simulation& sim, const Case& c,
                     const CheckpointInfo& info);

struct Checkpoint {
  Case c;  ///< the case exactly as it ran, with the overrides given to readCheckpoint on top
  CheckpointInfo info;
  StateArchive state;  ///< for Simulation::loadState
};

/// Reads a checkpoint; `overrides` change keys of the case (a restart may extend time.end). Throws
/// StateError (damaged, foreign or unreadable file) or CaseError (an override that is not allowed).
Checkpoint readCheckpoint(const std::string& path, const std::vector<KeyOverride>& overrides = {});

/// The keys a restart may change: the rest would make the saved state another run's.
const std::vector<std::string>& restartableKeys();

}  // namespace splat
