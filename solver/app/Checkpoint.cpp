#include "Checkpoint.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "case/Schema.h"
#include "common/AtomicFile.h"
#include "common/Error.h"

namespace splat {
namespace fs = std::filesystem;

namespace {

/// Every real number (and vector) of a schema's keys (the case's include the material's), stored or restored
/// exactly under `prefix`.
template <class T>
void putNumbers(StateArchive& a, const Schema<T>& schema, const T& t, const std::string& prefix) {
  for (const auto& k : schema.keys()) {
    if (k.type == KeyType::Number) a.putDouble(prefix + k.path, std::get<double>(k.get(t)));
    if (k.type == KeyType::Vec3) {
      const Vec3 v = std::get<Vec3>(k.get(t));
      a.putDoubles(prefix + k.path, v.data(), 3);
    }
  }
}

template <class T>
void getNumbers(const StateArchive& a, const Schema<T>& schema, T& t, const std::string& prefix,
                const std::vector<KeyOverride>& overrides, const std::string& override_prefix) {
  for (const auto& k : schema.keys()) {
    const bool overridden = std::any_of(overrides.begin(), overrides.end(), [&](const KeyOverride& o) {
      return o.path == override_prefix + k.path;
    });
    if (overridden || !a.has(prefix + k.path)) continue;
    if (k.type == KeyType::Number) k.set(t, KeyValue(a.getDouble(prefix + k.path)));
    if (k.type == KeyType::Vec3) {
      Vec3 v;
      a.doublesInto(prefix + k.path, v.data(), 3);
      k.set(t, KeyValue(v));
    }
  }
}

}  // namespace

const std::vector<std::string>& restartableKeys() {
  static const std::vector<std::string> keys{"time.end", "time.max_steps", "output.max_frames"};
  return keys;
}

void writeCheckpoint(const std::string& path, const Simulation& sim, const Case& c,
                     const CheckpointInfo& info) {
  StateArchive a;
  sim.saveState(a);
  Case exact = c;
  if (!exact.physics.calibration_file.empty())  // a restart from another folder still finds it
    exact.physics.calibration_file = fs::absolute(exact.physics.calibration_file).lexically_normal().string();
  a.putText("case/toml", resolvedCaseToml(exact));
  putNumbers(a, caseSchema(), exact, "case/number/");
  for (std::size_t b = 0; b < exact.fluid_boxes.size(); ++b)
    putNumbers(a, fluidBoxSchema(), exact.fluid_boxes[b], "case/fluid_box/" + std::to_string(b) + "/");
  for (std::size_t b = 0; b < exact.wall_boxes.size(); ++b)
    putNumbers(a, wallBoxSchema(), exact.wall_boxes[b], "case/wall_box/" + std::to_string(b) + "/");
  a.putInt("run/outputs", info.outputs);
  a.putInt("run/frames", info.frames);
  a.putDouble("run/wall_seconds", info.wall_seconds);
  a.putInt("run/threads", info.threads);
  a.putText("run/end", info.end);
  a.putText("run/case_file", info.case_file);
  writeFileAtomically(path, a.serialise());
}

Checkpoint readCheckpoint(const std::string& path, const std::vector<KeyOverride>& overrides) {
  for (const auto& o : overrides)
    if (std::find(restartableKeys().begin(), restartableKeys().end(), o.path) == restartableKeys().end()) {
      std::string allowed;
      for (const auto& k : restartableKeys()) allowed += (allowed.empty() ? "" : ", ") + k;
      throw CaseError("command line --set " + o.path, 0, o.path,
                      "a restart continues the run as it ran, so only " + allowed +
                          " may change (run the case again for anything else)");
    }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw StateError(path + ": cannot be read");
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Checkpoint cp;
  cp.state = StateArchive::parse(data, path);
  const StateArchive& a = cp.state;
  cp.c = readCaseString(a.text("case/toml"), path + " (its case)", overrides);
  getNumbers(a, caseSchema(), cp.c, "case/number/", overrides, "");
  for (std::size_t b = 0; b < cp.c.fluid_boxes.size(); ++b)
    getNumbers(a, fluidBoxSchema(), cp.c.fluid_boxes[b], "case/fluid_box/" + std::to_string(b) + "/", {}, "");
  for (std::size_t b = 0; b < cp.c.wall_boxes.size(); ++b)
    getNumbers(a, wallBoxSchema(), cp.c.wall_boxes[b], "case/wall_box/" + std::to_string(b) + "/", {}, "");
  cp.info.outputs = a.getInt("run/outputs");
  cp.info.frames = a.getInt("run/frames");
  cp.info.wall_seconds = a.getDouble("run/wall_seconds");
  cp.info.threads = static_cast<int>(a.getInt("run/threads"));
  cp.info.end = a.text("run/end");
  cp.info.case_file = a.text("run/case_file");
  return cp;
}

}  // namespace splat
