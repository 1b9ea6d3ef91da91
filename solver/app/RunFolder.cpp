#include "RunFolder.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "SplatVersion.h"
#include "case/CaseReader.h"
#include "case/ImpactNumbers.h"
#include "common/AtomicFile.h"
#include "common/Error.h"
#include "common/ProcessUsage.h"
#include "kernel/KernelConstants.h"

namespace splat {
namespace fs = std::filesystem;

namespace {

/// True for a .pvd whose data sets live in frames/ (what a run writes; a user's own .pvd elsewhere stays).
bool indexesRunFrames(const fs::path& pvd) {
  std::ifstream in(pvd);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return text.find("<VTKFile type=\"Collection\"") != std::string::npos &&
         text.find("file=\"frames/") != std::string::npos;
}

const char* const kDiagnosticsHeader =
    "time,step,dt,mass,momentum_x,momentum_y,momentum_z,kinetic_energy,internal_energy,"
    "total_energy,substrate_heat,max_speed,solid_fraction,mushy_fraction,liquid_fraction\n";

}  // namespace

std::string versionString() { return std::string(SPLAT_VERSION) + " (git " + SPLAT_GIT_REVISION + ")"; }

RunFolder::RunFolder(std::string dir, const std::string& name, bool force)
    : dir_(std::move(dir)), name_(name) {
  std::error_code ec;
  if (fs::exists(dir_)) {
    if (!fs::is_directory(dir_)) throw OutputError("output path '" + dir_ + "' exists and is not a folder");
    if (!fs::is_empty(dir_)) {
      if (!force)
        throw OutputError("output folder '" + dir_ +
                          "' already exists and is not empty; pass --force to overwrite "
                          "it or choose another with --output / --set output.directory=...");
      // Remove only what a run writes, so a user's other files survive.
      for (const auto* f : {"run.json", "diagnostics.csv", "case.resolved.toml"})
        fs::remove(fs::path(dir_) / f, ec);
      // Every index of frames/ goes with it, also one of an earlier run under another name, which
      // would otherwise be left pointing at deleted frames.
      for (const auto& entry : fs::directory_iterator(dir_, ec))
        if (entry.path().extension() == ".pvd" && indexesRunFrames(entry.path()))
          fs::remove(entry.path(), ec);
      fs::remove_all(fs::path(dir_) / "frames", ec);
    }
  }
  fs::create_directories(fs::path(dir_) / "frames", ec);
  if (ec) throw OutputError("cannot create output folder '" + dir_ + "': " + ec.message());
  diagnostics_.open(fs::path(dir_) / "diagnostics.csv");
  if (!diagnostics_) throw OutputError("cannot write " + dir_ + "/diagnostics.csv");
  diagnostics_ << kDiagnosticsHeader << std::flush;
}

RunFolder RunFolder::resume(const std::string& dir, const std::string& name, long frames) {
  RunFolder f(dir, name);
  const fs::path d(dir);
  const fs::path csv = d / "diagnostics.csv";
  if (!fs::is_directory(d)) throw OutputError("'" + dir + "' is not a folder");
  std::ifstream in(csv);
  std::string kept = kDiagnosticsHeader, line;
  long rows = 0;
  std::getline(in, line);  // the header (written again: a kill may have cut it short)
  while (rows < frames && std::getline(in, line)) {
    kept += line + "\n";
    ++rows;
  }
  in.close();
  if (rows < frames)
    throw OutputError(csv.string() + " has " + std::to_string(rows) + " rows, fewer than the " +
                      std::to_string(frames) + " frames its checkpoint was written after");
  writeFileAtomically(csv.string(), kept);
  std::error_code ec;
  // Frames after the checkpoint's (the run writes them again) and temporary files of a write a kill cut
  // short.
  for (const fs::path& folder : {d, d / "frames"})
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
      const std::string file = entry.path().filename().string();
      if (entry.path().extension() == ".tmp") fs::remove(entry.path(), ec);
      if (folder == d / "frames" && entry.path().extension() == ".vtp" && file.rfind(name + "_", 0) == 0) {
        const std::string digits = file.substr(name.size() + 1, file.size() - name.size() - 5);
        if (!digits.empty() && digits.find_first_not_of("0123456789") == std::string::npos &&
            std::stol(digits) >= frames)
          fs::remove(entry.path(), ec);
      }
    }
  f.diagnostics_.open(csv, std::ios::app);
  if (!f.diagnostics_) throw OutputError("cannot append to " + csv.string());
  return f;
}

std::string RunFolder::frameFile(long index) const {
  char buf[32];
  std::snprintf(buf, sizeof buf, "_%06ld.vtp", index);
  return "frames/" + name_ + buf;
}

void RunFolder::writeResolvedCase(const Case& c) const {
  writeFileAtomically(dir_ + "/case.resolved.toml", resolvedCaseToml(c));
}

void RunFolder::appendDiagnostics(const Diagnostics& d) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%.17g,%ld,%.9g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.9g,%.6g,%.6g,%.6g\n",
                d.time, d.step, d.dt, d.mass, d.momentum[0], d.momentum[1], d.momentum[2], d.kinetic_energy,
                d.internal_energy, d.total_energy, d.substrate_heat, d.max_speed, d.solid_fraction,
                d.mushy_fraction, d.liquid_fraction);
  errno = 0;
  diagnostics_ << buf << std::flush;
  if (!diagnostics_)
    throw OutputError("cannot append to " + dir_ + "/diagnostics.csv: " +
                      (errno ? describeWriteError(errno) : std::string("write failed")));
}

void RunFolder::writeRunJson(const Case& c, const RunInfo& info) const {
  nlohmann::json j;
  j["version"] = versionString();
  j["case"] = {{"name", c.name}, {"file", info.case_file}, {"dimension", c.dimension}};
  if (!info.command_line.empty()) j["command_line"] = info.command_line;
  j["threads"] = info.threads;
  if (const char* wait = std::getenv("OMP_WAIT_POLICY")) j["omp_wait_policy"] = wait;
  if (const char* spin = std::getenv("GOMP_SPINCOUNT")) j["gomp_spincount"] = spin;
  j["end"] = runEndName(info.result.end);
  if (!info.result.message.empty()) j["message"] = info.result.message;
  j["wall_time_s"] = info.result.wall_seconds;
  j["steps"] = info.steps;
  j["final_time"] = info.final_time;
  j["frames"] = std::max(info.frames, info.result.frames);
  if (info.restarted) {
    j["restarted_from"] = {{"time", info.restart_time},
                           {"step", info.restart_step},
                           {"frames", info.restart_frames},
                           {"wall_time_before_s", info.restart_wall_seconds}};
    j["wall_time_total_s"] = info.restart_wall_seconds + info.result.wall_seconds;
  }
  // The process's peak resident memory (this segment's, after a restart): what a run of this case costs.
  j["peak_memory_bytes"] = processPeakRssBytes();
  // CPU seconds of every thread (this segment's): the cost where runs share the cores and wall time is
  // stretched by the others.
  j["cpu_time_s"] = processCpuSeconds();
  j["particles"] = {{"fluid", info.estimate.fluid_particles}, {"wall", info.estimate.wall_particles}};
  j["sound_speed"] = info.estimate.sound_speed;
  const auto& dt = info.dt;
  j["dt"] = {{"steps", dt.steps},
             {"min", dt.min},
             {"max", dt.max},
             {"mean", dt.mean},
             {"governing", dt.governing},
             {"histogram", {{"edges", dt.histogram_edges}, {"counts", dt.histogram_counts}}}};
  const long segment_steps = info.steps - (info.restarted ? info.restart_step : 0);
  if (info.result.wall_seconds > 0 && segment_steps > 0)
    j["particle_steps_per_s"] =
        static_cast<double>(info.estimate.fluid_particles + info.estimate.wall_particles) * segment_steps /
        info.result.wall_seconds;
  const ImpactNumbers n = impactNumbers(c);
  j["impact"] = {{"reynolds", n.reynolds},
                 {"weber", n.weber},
                 {"ohnesorge", n.ohnesorge},
                 {"sommerfeld", n.sommerfeld},
                 {"critical_angle_deg", n.critical_angle * 180.0 / kPi},
                 {"stefan", n.stefan}};
  writeFileAtomically(dir_ + "/run.json", j.dump(2) + "\n");
}

}  // namespace splat
