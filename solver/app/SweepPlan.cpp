#include "SweepPlan.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "Checkpoint.h"
#include "JsonFile.h"
#include "OpenMpWaiting.h"
#include "common/Error.h"
#include "common/StateArchive.h"

namespace splat {
namespace fs = std::filesystem;

namespace {

CaseError gridError(const std::string& argument, const std::string& what) {
  return CaseError("command line --grid " + argument, 0, "", what);
}

/// Splits at commas outside brackets and quotes.
std::vector<std::string> splitValues(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  char quote = 0;
  for (char ch : s) {
    if (quote) {
      if (ch == quote) quote = 0;
    } else if (ch == '"' || ch == '\'') {
      quote = ch;
    } else if (ch == '[') {
      ++depth;
    } else if (ch == ']') {
      --depth;
    } else if (ch == ',' && depth == 0) {
      out.push_back(cur);
      cur.clear();
      continue;
    }
    cur += ch;
  }
  out.push_back(cur);
  for (auto& v : out) {
    const auto a = v.find_first_not_of(" \t"), b = v.find_last_not_of(" \t");
    v = a == std::string::npos ? "" : v.substr(a, b - a + 1);
  }
  return out;
}

/// A folder-name-safe form of a value: [A-Za-z0-9._+-] kept, quotes dropped, anything else '_'.
std::string safe(const std::string& v) {
  std::string out;
  for (char ch : v) {
    if (ch == '"' || ch == '\'' || ch == ' ') continue;
    const bool ok = (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') ||
                    ch == '.' || ch == '_' || ch == '+' || ch == '-';
    out += ok ? ch : '_';
  }
  return out.empty() ? "_" : out;
}

bool isOver(const std::string& end) {
  return end == "completed" || end == "finished" || end == "unstable" || end == "step_limit";
}

std::string jsonCell(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", v.get<double>());
    return buf;
  }
  return v.dump();
}

}  // namespace

GridAxis parseGridAxis(const std::string& argument) {
  const auto eq = argument.find('=');
  if (eq == std::string::npos || eq == 0)
    throw gridError(argument, "expected key=value1,value2,... (e.g. droplet.impact_angle=0,30,60)");
  GridAxis a;
  a.key = argument.substr(0, eq);
  a.key.erase(std::remove(a.key.begin(), a.key.end(), ' '), a.key.end());
  a.values = splitValues(argument.substr(eq + 1));
  std::set<std::string> seen;
  for (const auto& v : a.values) {
    if (v.empty()) throw gridError(argument, "an empty value (two commas in a row, or one at an end)");
    if (!seen.insert(v).second) throw gridError(argument, "the value " + v + " is given twice");
  }
  return a;
}

std::vector<SweepRun> planSweep(const std::vector<GridAxis>& axes) {
  std::vector<std::string> label;
  for (std::size_t k = 0; k < axes.size(); ++k) {
    for (std::size_t j = 0; j < k; ++j)
      if (axes[j].key == axes[k].key)
        throw gridError(axes[k].key + "=...", "the key " + axes[k].key + " is on two --grid axes");
    label.push_back(axes[k].key.substr(axes[k].key.rfind('.') + 1));
  }
  const std::vector<std::string> last = label;
  for (std::size_t k = 0; k < axes.size(); ++k)  // two keys ending alike are named in full
    if (std::count(last.begin(), last.end(), last[k]) > 1) label[k] = axes[k].key;
  long total = 1;
  for (const auto& a : axes) total *= static_cast<long>(a.values.size());
  std::vector<SweepRun> runs;
  std::set<std::string> names;
  for (long i = 0; i < total; ++i) {
    SweepRun r;
    r.index = i;
    long rest = i;
    std::vector<std::size_t> pick(axes.size());
    for (std::size_t k = axes.size(); k-- > 0;) {  // the last axis varies fastest
      pick[k] = static_cast<std::size_t>(rest % static_cast<long>(axes[k].values.size()));
      rest /= static_cast<long>(axes[k].values.size());
    }
    for (std::size_t k = 0; k < axes.size(); ++k) {
      const std::string& v = axes[k].values[pick[k]];
      r.grid.push_back(KeyOverride{axes[k].key, v});
      r.values.push_back(v);
      r.name += (k ? "__" : "") + label[k] + "=" + safe(v);
    }
    if (r.name.empty()) r.name = "run";
    if (!names.insert(r.name).second) r.name += "-" + std::to_string(i);  // values equal once made safe
    names.insert(r.name);
    runs.push_back(std::move(r));
  }
  return runs;
}

std::string runEnd(const std::string& run_dir) {
  const nlohmann::json j = readJsonFile(fs::path(run_dir) / "run.json");
  return j.is_object() && j.contains("end") && j["end"].is_string() ? j["end"].get<std::string>() : "";
}

SweepRunState sweepRunState(const std::string& run_dir) {
  const fs::path d(run_dir);
  const bool metrics = readJsonFile(d / "metrics_summary.json").is_object();
  const std::string end = runEnd(run_dir);
  if (isOver(end)) return metrics ? SweepRunState::Done : SweepRunState::NeedsMetrics;
  const fs::path cp = d / checkpointFileName();
  if (!fs::exists(cp)) return SweepRunState::Fresh;
  try {  // killed after its last checkpoint, before run.json: over all the same
    std::ifstream in(cp, std::ios::binary);
    const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (isOver(StateArchive::parse(data, cp.string()).text("run/end"))) return SweepRunState::NeedsMetrics;
  } catch (const StateError&) {
    return SweepRunState::Fresh;  // a damaged checkpoint: start again
  }
  return SweepRunState::Resumable;
}

const char* sweepRunStateName(SweepRunState s) {
  switch (s) {
    case SweepRunState::Fresh:
      return "to run";
    case SweepRunState::Resumable:
      return "to continue";
    case SweepRunState::NeedsMetrics:
      return "to measure";
    case SweepRunState::Done:
      return "done";
  }
  return "?";
}

std::string csvCell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

std::string slurmScript(const SlurmSpec& s) {
  std::ostringstream o;
  o << "#!/bin/bash\n"
    << "# Written by splatsph sweep --slurm: one array task per run of the grid. Submit with sbatch;\n"
    << "# a task whose run is finished keeps it, an interrupted one continues from its checkpoint.\n"
    << "#SBATCH --job-name=" << safe(s.job_name) << "\n"
    << "#SBATCH --array=0-" << std::max(0L, s.tasks - 1) << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << s.cpus_per_task << "\n"
    << "#SBATCH --time=" << s.time_limit << "\n"
    << "#SBATCH --output=" << s.log_dir << "/slurm-%A_%a.log\n";
  for (const auto& opt : s.options) o << "#SBATCH " << opt << "\n";
  o << "set -euo pipefail\n"
    << "export OMP_NUM_THREADS=\"${SLURM_CPUS_PER_TASK:-" << s.cpus_per_task << "}\"\n"
    << "export OMP_WAIT_POLICY=" << kDefaultWaitPolicy << "\n"  // as splatsph itself (OpenMpWaiting.h)
    << "export GOMP_SPINCOUNT=\"${GOMP_SPINCOUNT:-" << kDefaultSpinCount << "}\"\n"
    << "exec";
  for (const auto& a : s.task_command)
    o << " " << (a == "$SLURM_ARRAY_TASK_ID" || a == "$OMP_NUM_THREADS" ? "\"" + a + "\"" : shellQuote(a));
  o << "\n";
  return o.str();
}

std::string sweepSummaryCsv(const std::string& sweep_dir, const std::vector<GridAxis>& axes,
                            const std::vector<SweepRun>& runs) {
  std::vector<std::string> metric_keys;
  std::vector<nlohmann::json> summaries, records;
  for (const auto& r : runs) {
    const fs::path d = fs::path(sweep_dir) / r.name;
    summaries.push_back(readJsonFile(d / "metrics_summary.json"));
    records.push_back(readJsonFile(d / "run.json"));
    if (summaries.back().is_object())
      for (const auto& [k, v] : summaries.back().items())
        if (!v.is_object() && !v.is_array() &&
            std::find(metric_keys.begin(), metric_keys.end(), k) == metric_keys.end())
          metric_keys.push_back(k);
  }
  std::ostringstream o;
  o << "run";
  for (const auto& a : axes) o << "," << csvCell(a.key);
  o << ",state,end,wall_time_s,steps,frames,final_time";
  for (const auto& k : metric_keys) o << "," << csvCell(k);
  o << "\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& r = runs[i];
    o << csvCell(r.name);
    for (const auto& v : r.values) o << "," << csvCell(v);
    const nlohmann::json& j = records[i];
    auto field = [&](const char* k) {
      return j.is_object() && j.contains(k) ? jsonCell(j[k]) : std::string();
    };
    const std::string wall =
        j.is_object() && j.contains("wall_time_total_s") ? field("wall_time_total_s") : field("wall_time_s");
    o << "," << sweepRunStateName(sweepRunState((fs::path(sweep_dir) / r.name).string())) << ","
      << field("end") << "," << wall << "," << field("steps") << "," << field("frames") << ","
      << field("final_time");
    for (const auto& k : metric_keys) {
      const nlohmann::json& s = summaries[i];
      o << "," << (s.is_object() && s.contains(k) ? csvCell(jsonCell(s[k])) : std::string());
    }
    o << "\n";
  }
  return o.str();
}

}  // namespace splat
