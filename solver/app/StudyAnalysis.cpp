#include "StudyAnalysis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>

#include "JsonFile.h"
#include "SweepPlan.h"

namespace splat {
namespace fs = std::filesystem;

namespace {

std::optional<double> numberAt(const nlohmann::json& j, const char* key) {
  if (!j.is_object() || !j.contains(key)) return std::nullopt;
  const auto& v = j[key];
  if (v.is_boolean()) return v.get<bool>() ? 1.0 : 0.0;
  if (v.is_number()) return v.get<double>();
  return std::nullopt;
}

/// The FrontHeightMean of metrics.csv at the frame nearest `t` (within 1 % of t), nullopt without one.
std::optional<double> frontHeightAt(const fs::path& csv, double t) {
  std::ifstream in(csv);
  std::string line;
  if (!in || !std::getline(in, line)) return std::nullopt;
  std::vector<std::string> names;
  {
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) names.push_back(cell);
  }
  const auto col = [&](const char* n) {
    const auto it = std::find(names.begin(), names.end(), n);
    return it == names.end() ? -1L : static_cast<long>(it - names.begin());
  };
  const long ct = col("Time"), cf = col("FrontHeightMean");
  if (ct < 0 || cf < 0) return std::nullopt;
  std::optional<double> best;
  double best_gap = 0.01 * t;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (static_cast<long>(cells.size()) <= std::max(ct, cf) || cells[ct].empty() || cells[cf].empty())
      continue;
    const double gap = std::abs(std::stod(cells[ct]) - t);
    if (gap <= best_gap) best_gap = gap, best = std::stod(cells[cf]);
  }
  return best;
}

double dirBytes(const fs::path& d) {
  std::error_code ec;
  double bytes = 0.0;
  for (auto it = fs::recursive_directory_iterator(d, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec))
    if (it->is_regular_file(ec)) bytes += static_cast<double>(it->file_size(ec));
  return bytes;
}

nlohmann::json optionalJson(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nullptr; }

std::string cell(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_boolean()) return v.get<bool>() ? "1" : "0";
  if (v.is_number_integer()) return std::to_string(v.get<long>());
  if (v.is_number()) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v.get<double>());
    return b;
  }
  return v.is_string() ? v.get<std::string>() : v.dump();
}

}  // namespace

const std::vector<StudyMetric>& studyMetrics() {
  static const std::vector<StudyMetric> m{
      {"flattening_ratio_final", "final flattening ratio xi", false},
      {"flattening_ratio_max", "largest flattening ratio xi", false},
      {"aspect_ratio_final", "final aspect ratio (3D)", false},
      {"deposited_mass_fraction", "deposited mass fraction (1 - ejected)", false},
      {"splat_solidification_time", "solidification time of the splat on the substrate (s)", false},
      {"solidification_time", "solidification time of the deposit, drops over the substrate included (s)",
       false},
      {"frozen_layer", "frozen-layer thickness (m)", false},
      {"splashed", "splash verdict", true},
  };
  return m;
}

std::vector<std::optional<double>> readStudyMetrics(const std::string& run_dir, double layer_time) {
  const fs::path d(run_dir);
  const nlohmann::json s = readJsonFile(d / "metrics_summary.json");
  std::vector<std::optional<double>> out;
  for (const auto& m : studyMetrics()) {
    if (m.key == "deposited_mass_fraction") {
      const auto e = numberAt(s, "ejected_mass_fraction");
      out.push_back(e ? std::optional<double>(1.0 - *e) : std::nullopt);
    } else if (m.key == "frozen_layer") {
      out.push_back(frontHeightAt(d / "metrics.csv", layer_time));
    } else {
      out.push_back(numberAt(s, m.key.c_str()));
    }
  }
  return out;
}

ObservedOrder observedOrder(std::vector<double> h, std::vector<double> f) {
  ObservedOrder o;
  if (h.size() != 3 || f.size() != 3) {
    o.note = "needs three rungs";
    return o;
  }
  std::vector<std::size_t> idx{0, 1, 2};
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return h[a] < h[b]; });
  const double h1 = h[idx[0]], h2 = h[idx[1]], h3 = h[idx[2]];
  const double f1 = f[idx[0]], f2 = f[idx[1]], f3 = f[idx[2]];
  if (!(h1 > 0 && h2 > h1 && h3 > h2) || !std::isfinite(f1) || !std::isfinite(f2) || !std::isfinite(f3)) {
    o.note = "needs three distinct spacings and finite values";
    return o;
  }
  const double e21 = f2 - f1, e32 = f3 - f2;
  o.defined = true;
  if (e21 == 0.0 || e32 == 0.0) {
    o.note = e21 == 0.0 && e32 == 0.0 ? "the same on all three rungs" : "unchanged between two rungs";
    return o;
  }
  const double r21 = h2 / h1, r32 = h3 / h2, ratio = e32 / e21;
  const double s = ratio > 0 ? 1.0 : -1.0;
  o.monotone = s > 0;
  // Celik et al. (2008), Eqs. 3a-3c: p = |ln|e32/e21| + q(p)| / ln r21, q = ln((r21^p - s)/(r32^p - s)).
  double p = std::abs(std::log(std::abs(ratio))) / std::log(r21);
  bool converged = false;
  for (int it = 0; it < 200; ++it) {
    const double a = std::pow(r21, p) - s, b = std::pow(r32, p) - s;
    if (a <= 0 || b <= 0) break;
    const double next = std::abs(std::log(std::abs(ratio)) + std::log(a / b)) / std::log(r21);
    if (std::abs(next - p) < 1e-12 * std::max(1.0, p)) {
      p = next;
      converged = true;
      break;
    }
    p = next;
  }
  o.order = p;
  if (!o.monotone) {
    o.note = "oscillates between the rungs";
    return o;
  }
  if (!converged) {
    o.note = "the order iteration did not converge";
    return o;
  }
  if (p < 0.5 || p > 6.0) {
    o.note = p < 0.5 ? "order below 0.5: not yet in the asymptotic range" : "order above 6: not asymptotic";
    return o;
  }
  o.clean = true;
  const double rp = std::pow(r21, p);
  o.extrapolated = (rp * f1 - f2) / (rp - 1.0);  // Eq. 4
  return o;
}

double relativeError(double value, double reference, bool boolean) {
  if (boolean) return (value > 0.5) == (reference > 0.5) ? 0.0 : 1.0;
  return reference != 0.0 ? (value - reference) / std::abs(reference) : value - reference;
}

nlohmann::json analyseStudy(const StudyInput& in) {
  const auto& metrics = studyMetrics();
  const std::size_t n = in.runs.size(), nm = metrics.size();
  std::vector<std::vector<std::optional<double>>> values(n);
  nlohmann::json runs = nlohmann::json::array();
  for (std::size_t i = 0; i < n; ++i) {
    const StudyRun& r = in.runs[i];
    nlohmann::json j;
    if (r.same_as >= 0) {  // the same case as an earlier run: that run's folder, read once
      const auto s = static_cast<std::size_t>(r.same_as);
      values[i] = values[s];
      j = runs[s];
    } else {
      const fs::path d = fs::path(in.dir) / r.run.name;
      values[i] = readStudyMetrics(d.string(), in.layer_time);
      const nlohmann::json rec = readJsonFile(d / "run.json");
      j["state"] = sweepRunStateName(sweepRunState(d.string()));
      j["end"] = rec.is_object() && rec.contains("end") ? rec["end"] : nlohmann::json(nullptr);
      const auto wall = rec.is_object() && rec.contains("wall_time_total_s")
                            ? numberAt(rec, "wall_time_total_s")
                            : numberAt(rec, "wall_time_s");
      j["wall_time_s"] = optionalJson(wall);
      j["cpu_time_s"] = optionalJson(numberAt(rec, "cpu_time_s"));
      j["peak_memory_bytes"] = optionalJson(numberAt(rec, "peak_memory_bytes"));
      j["disk_bytes"] = fs::exists(d) ? nlohmann::json(dirBytes(d)) : nlohmann::json(nullptr);
      j["steps"] = rec.is_object() && rec.contains("steps") ? rec["steps"] : nlohmann::json(nullptr);
      j["final_time"] = optionalJson(numberAt(rec, "final_time"));
      j["threads"] = rec.is_object() && rec.contains("threads") ? rec["threads"] : nlohmann::json(nullptr);
      if (rec.is_object() && rec.contains("particles") && rec["particles"].is_object())
        j["particles"] = rec["particles"].value("fluid", 0L) + rec["particles"].value("wall", 0L);
      else
        j["particles"] = nullptr;
      for (std::size_t m = 0; m < nm; ++m)
        j["metrics"][metrics[m].key] = metrics[m].boolean && values[i][m]
                                           ? nlohmann::json(*values[i][m] > 0.5)
                                           : optionalJson(values[i][m]);
    }
    j["name"] = r.run.name;
    j["folder"] = studyRunFolder(in.runs, i);
    j["axis"] = r.axis;
    j["value"] = r.value;
    j["same_as"] = r.same_as >= 0 ? nlohmann::json(in.runs[static_cast<std::size_t>(r.same_as)].run.name)
                                  : nlohmann::json(nullptr);
    j["spacing"] = in.ladder_spacing[i] > 0 ? nlohmann::json(in.ladder_spacing[i]) : nlohmann::json(nullptr);
    runs.push_back(j);
  }

  // The noise floor: the largest |change| from the baseline over the noise runs, per metric.
  std::vector<std::optional<double>> noise(nm);
  long noise_runs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (in.runs[i].axis != "noise") continue;
    ++noise_runs;
    for (std::size_t m = 0; m < nm; ++m)
      if (values[i][m] && values[0][m])
        noise[m] = std::max(noise[m].value_or(0.0), std::abs(*values[i][m] - *values[0][m]));
  }

  // The ladder, coarse to fine as planned; the finest rung is the reference.
  std::vector<std::size_t> ladder;
  for (std::size_t i = 0; i < n; ++i)
    if (in.runs[i].axis == "ladder") ladder.push_back(i);
  std::sort(ladder.begin(), ladder.end(),
            [&](std::size_t a, std::size_t b) { return in.ladder_spacing[a] > in.ladder_spacing[b]; });
  nlohmann::json convergence = nlohmann::json::object();
  const long finest = ladder.empty() ? -1 : static_cast<long>(ladder.back());
  std::vector<std::optional<double>> extrapolated(nm);
  for (std::size_t m = 0; m < nm; ++m) {
    nlohmann::json c;
    c["spacings"] = nlohmann::json::array();
    c["values"] = nlohmann::json::array();
    for (std::size_t i : ladder) {
      c["spacings"].push_back(in.ladder_spacing[i]);
      c["values"].push_back(optionalJson(values[i][m]));
    }
    if (!metrics[m].boolean && ladder.size() >= 3) {
      std::vector<double> h, f;
      for (std::size_t k = ladder.size() - 3; k < ladder.size(); ++k) {
        const std::size_t i = ladder[k];
        h.push_back(in.ladder_spacing[i]);
        f.push_back(values[i][m] ? *values[i][m] : std::nan(""));
      }
      ObservedOrder o = observedOrder(h, f);
      if (std::any_of(f.begin(), f.end(), [](double x) { return std::isnan(x); })) {
        o.note = "not measured on every rung";
      } else if (noise[m] && (std::abs(f[1] - f[2]) <= *noise[m] || std::abs(f[0] - f[1]) <= *noise[m])) {
        // A rung difference a run's own noise could make: no order can be read from it.
        char b[160];
        std::snprintf(b, sizeof b, "a rung difference (%.3g, %.3g) is within the noise floor %.3g",
                      f[0] - f[1], f[1] - f[2], *noise[m]);
        o.clean = false;
        o.extrapolated.reset();
        o.note = b;
      }
      c["order"] = o.defined && o.order > 0 ? nlohmann::json(o.order) : nlohmann::json(nullptr);
      c["monotone"] = o.monotone;
      c["clean"] = o.clean;
      c["extrapolated"] = optionalJson(o.extrapolated);
      c["note"] = o.note;
      extrapolated[m] = o.extrapolated;
    } else {
      c["order"] = nullptr;
      c["clean"] = false;
      c["extrapolated"] = nullptr;
      c["note"] = metrics[m].boolean ? "a verdict: agreement only" : "needs three rungs";
    }
    convergence[metrics[m].key] = c;
  }
  for (std::size_t i = 0; i < n; ++i) {
    nlohmann::json& j = runs[i];
    for (std::size_t m = 0; m < nm; ++m) {
      const auto& v = values[i][m];
      const bool b = metrics[m].boolean;
      const auto& ref = finest >= 0 ? values[static_cast<std::size_t>(finest)][m] : std::nullopt;
      const auto& base = values[0][m];
      j["error_vs_finest"][metrics[m].key] =
          v && ref ? nlohmann::json(relativeError(*v, *ref, b)) : nlohmann::json(nullptr);
      j["error_vs_extrapolated"][metrics[m].key] =
          v && extrapolated[m] ? nlohmann::json(relativeError(*v, *extrapolated[m], b))
                               : nlohmann::json(nullptr);
      j["change_vs_baseline"][metrics[m].key] =
          v && base ? nlohmann::json(relativeError(*v, *base, b)) : nlohmann::json(nullptr);
      j["beyond_noise"][metrics[m].key] =
          v && base && noise[m] ? nlohmann::json(std::abs(*v - *base) > *noise[m]) : nlohmann::json(nullptr);
    }
  }
  nlohmann::json out;
  out["layer_time"] = in.layer_time;
  out["finest"] = finest >= 0 ? nlohmann::json(in.runs[static_cast<std::size_t>(finest)].run.name)
                              : nlohmann::json(nullptr);
  for (const auto& m : metrics)
    out["metrics"].push_back({{"key", m.key}, {"label", m.label}, {"boolean", m.boolean}});
  out["noise_runs"] = noise_runs;
  for (std::size_t m = 0; m < nm; ++m) out["noise_floor"][metrics[m].key] = optionalJson(noise[m]);
  out["runs"] = runs;
  out["convergence"] = convergence;
  return out;
}

std::string studyCsv(const nlohmann::json& study) {
  std::ostringstream o;
  o << "run,axis,value,same_as,state,end,spacing,wall_time_s,cpu_time_s,peak_memory_bytes,disk_bytes,steps,"
       "particles,"
       "final_time";
  for (const auto& m : studyMetrics()) o << "," << m.key;
  for (const auto& m : studyMetrics()) o << ",error_vs_finest." << m.key;
  for (const auto& m : studyMetrics()) o << ",error_vs_extrapolated." << m.key;
  o << "\n";
  for (const auto& r : study["runs"]) {
    o << r["name"].get<std::string>();
    for (const char* k : {"axis", "value", "same_as", "state", "end", "spacing", "wall_time_s", "cpu_time_s",
                          "peak_memory_bytes", "disk_bytes", "steps", "particles", "final_time"}) {
      o << "," << csvCell(cell(r[k]));
    }
    for (const char* part : {"metrics", "error_vs_finest", "error_vs_extrapolated"})
      for (const auto& m : studyMetrics()) o << "," << cell(r[part][m.key]);
    o << "\n";
  }
  return o.str();
}

std::string studyTable(const nlohmann::json& study) {
  std::ostringstream o;
  char b[256];
  std::snprintf(b, sizeof b, "%-34s %9s %8s %7s %7s %7s %9s %9s %6s\n", "run", "wall(s)", "mem(MiB)", "xi",
                "xi max", "dep.", "solid(us)", "layer(um)", "splash");
  o << b;
  auto num = [](const nlohmann::json& v, double scale, const char* fmt) {
    if (v.is_null()) return std::string("-");
    char c[32];
    std::snprintf(c, sizeof c, fmt, v.get<double>() * scale);
    return std::string(c);
  };
  for (const auto& r : study["runs"]) {
    const auto& m = r["metrics"];
    std::string name = r["name"].get<std::string>();
    if (!r["same_as"].is_null()) name += " (= " + r["same_as"].get<std::string>() + ")";
    std::snprintf(
        b, sizeof b, "%-34s %9s %8s %7s %7s %7s %9s %9s %6s\n", name.c_str(),
        num(r["wall_time_s"], 1, "%.0f").c_str(), num(r["peak_memory_bytes"], 1.0 / 1048576, "%.0f").c_str(),
        num(m["flattening_ratio_final"], 1, "%.3f").c_str(),
        num(m["flattening_ratio_max"], 1, "%.3f").c_str(),
        num(m["deposited_mass_fraction"], 1, "%.3f").c_str(),
        num(m["splat_solidification_time"], 1e6, "%.1f").c_str(), num(m["frozen_layer"], 1e6, "%.2f").c_str(),
        m["splashed"].is_null() ? "-" : (m["splashed"].get<bool>() ? "yes" : "no"));
    o << b;
  }
  if (study.value("noise_runs", 0L) > 0) {
    o << "  noise floor (largest change of " << study["noise_runs"].get<long>() << " noise runs):";
    for (const auto& m : studyMetrics()) {
      const auto& f = study["noise_floor"][m.key];
      if (f.is_null()) continue;
      std::snprintf(b, sizeof b, " %s %.3g", m.key.c_str(), f.get<double>());
      o << b;
    }
    o << "\n";
  }
  for (const auto& m : studyMetrics()) {
    const auto& c = study["convergence"][m.key];
    if (c["order"].is_null() && c["note"].get<std::string>() == "needs three rungs") continue;
    o << "  " << m.key << ": ";
    if (!c["order"].is_null()) {
      std::snprintf(b, sizeof b, "observed order %.2f", c["order"].get<double>());
      o << b;
    }
    if (!c["extrapolated"].is_null()) {
      std::snprintf(b, sizeof b, ", Richardson %.4g", c["extrapolated"].get<double>());
      o << b;
    }
    if (!c["note"].get<std::string>().empty())
      o << (c["order"].is_null() ? "" : "; ") << c["note"].get<std::string>();
    o << "\n";
  }
  return o.str();
}

}  // namespace splat
