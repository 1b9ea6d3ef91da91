#include "metrics/MetricsTable.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>
#include <stdexcept>

namespace splat::metrics {
namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

double maxOf(const MetricsTable& t, const std::string& name) {
  double m = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double v = t.at(r, name);
    if (std::isfinite(v) && !(m >= v)) m = v;
  }
  return m;
}

std::string count(double v) { return std::to_string(static_cast<long>(std::llround(v))); }

/// Why each null summary value is null, read from the last row (and the whole table where the
/// value is a first time).
nlohmann::json nullReasons(const MetricsTable& t, const nlohmann::json& s) {
  const std::size_t last = t.rows.size() - 1;
  const bool main = t.at(last, "MainSplatParticles") > 0 && t.at(last, "MainTouchesSubstrate") > 0.5;
  const double deposit = t.at(last, "DepositParticles"), unsolid = t.at(last, "DepositUnsolidParticles");
  const double droplet_unsolid = t.at(last, "MushyParticles") + t.at(last, "LiquidParticles");
  const std::string no_main = "no droplet cluster touches the substrate in the last frame: there is no splat";
  nlohmann::json r = nlohmann::json::object();
  auto reason = [&](const char* key, const std::string& why) {
    if (s[key].is_null()) r[key] = why;
  };
  for (const char* key :
       {"effective_diameter_final", "flattening_ratio_final", "major_axis_final", "max_thickness_final"})
    reason(key, main ? "the splat's footprint is empty in the last frame" : no_main);
  reason("flattening_ratio_max", "no frame has a splat on the substrate");
  for (const char* key : {"aspect_ratio_final", "minor_axis_final"})
    reason(key, !main ? no_main
                      : "a 2D run's footprint is a line (or a 3D footprint too small for "
                        "its principal axes): no aspect ratio");
  reason("solidification_time", deposit <= 0
                                    ? "nothing is deposited in the last frame"
                                    : "the deposit still has " + count(unsolid) + " of its " +
                                          count(deposit) + " particles liquid or mushy in the last frame");
  if (std::find(t.names.begin(), t.names.end(), "SplatParticles") != t.names.end()) {
    const double splat = t.at(last, "SplatParticles"), splat_unsolid = t.at(last, "SplatUnsolidParticles");
    reason("splat_solidification_time",
           splat <= 0 ? "no deposit cluster touches the substrate in the last frame"
                      : "the splat still has " + count(splat_unsolid) + " of its " + count(splat) +
                            " particles liquid or mushy in the last frame");
  } else {
    reason("splat_solidification_time", "the metrics table has no SplatParticles column");
  }
  reason(
      "droplet_solidification_time",
      count(droplet_unsolid) + " droplet particles (ejecta included) are liquid or mushy in the last frame");
  reason("front_height_final", deposit <= 0 ? "nothing is deposited in the last frame"
                               : unsolid == 0
                                   ? "the deposit is all solid in the last frame: no liquid to bound"
                               : t.at(last, "SolidMassFraction") == 0.0
                                   ? "nothing is solid in the last frame: no front yet"
                                   : "no liquid-fraction 0.5 surface inside the deposit in the last frame");
  reason("sauter_mean_diameter_final", "no fragment in the last frame");
  reason("ejected_mass_fraction", "the droplet mass of the last frame is zero");
  return r;
}

}  // namespace

nlohmann::json summaryBasis() {
  const std::string splat =
      "the main splat: the largest droplet cluster (link length 1.5 dx) touching the substrate";
  return {
      {"effective_diameter_final",
       splat + "; sqrt(4 A / pi) of its footprint (2D: its wetted length), last frame"},
      {"flattening_ratio_final", splat + "; effective diameter / d, last frame"},
      {"flattening_ratio_max", splat + "; effective diameter / d, largest over the frames"},
      {"aspect_ratio_final", splat + "; major / minor axis of its footprint, last frame (3D only)"},
      {"major_axis_final", splat + ", last frame"},
      {"minor_axis_final", splat + ", last frame"},
      {"max_thickness_final", splat + "; largest height above the substrate, last frame"},
      {"splashed", "any frame with the ejected mass fraction above the splash threshold"},
      {"ejected_mass_fraction",
       "detached clusters of at least MinFragmentParticles / the droplet mass, last frame"},
      {"ejected_mass_fraction_max", "as ejected_mass_fraction, largest over the frames"},
      {"fragments", "detached clusters of at least MinFragmentParticles, last frame"},
      {"fragments_max", "as fragments, largest over the frames"},
      {"sauter_mean_diameter_final", "D32 of the last frame's fragments"},
      {"solidification_time",
       "the deposit (droplet particles the solver did not mark Ejected; without that array, the clusters "
       "touching the substrate): first frame with none of them liquid or mushy"},
      {"splat_solidification_time",
       "the deposit's clusters touching the substrate (drops over it in flight left out): first frame with "
       "none of them liquid or mushy"},
      {"droplet_solidification_time",
       "every droplet particle, ejecta included: first frame with none liquid or mushy"},
      {"solid_mass_fraction_final", "every droplet particle, ejecta included, last frame"},
      {"front_height_final",
       "the deposit (as for solidification_time): mean height above the substrate of its liquid-fraction 0.5 "
       "surface, last frame"},
  };
}

std::size_t MetricsTable::column(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw std::out_of_range("metrics table: no column '" + name + "'");
  return static_cast<std::size_t>(it - names.begin());
}

void writeCsv(const MetricsTable& table, std::ostream& out) {
  for (std::size_t c = 0; c < table.names.size(); ++c) out << (c ? "," : "") << table.names[c];
  out << '\n' << std::setprecision(17);
  for (const auto& row : table.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c) out << ',';
      if (std::isfinite(row[c])) out << row[c];
    }
    out << '\n';
  }
}

nlohmann::json summarize(const MetricsTable& t) {
  nlohmann::json s;
  const std::size_t n = t.rows.size();
  s["frames"] = n;
  if (n == 0) throw std::invalid_argument("metrics summary: the table has no rows");
  const std::size_t last = n - 1;
  s["time_final"] = t.at(last, "Time");
  s["effective_diameter_final"] = number(t.at(last, "EffectiveDiameter"));
  s["flattening_ratio_final"] = number(t.at(last, "FlatteningRatio"));
  s["flattening_ratio_max"] = number(maxOf(t, "FlatteningRatio"));
  s["aspect_ratio_final"] = number(t.at(last, "AspectRatio"));
  s["major_axis_final"] = number(t.at(last, "MajorAxis"));
  s["minor_axis_final"] = number(t.at(last, "MinorAxis"));
  s["max_thickness_final"] = number(t.at(last, "MaxThickness"));
  bool splashed = false;
  for (std::size_t r = 0; r < n; ++r) splashed = splashed || t.at(r, "Splashed") > 0.5;
  s["splashed"] = splashed;
  s["ejected_mass_fraction"] = number(t.at(last, "EjectedMassFraction"));
  s["ejected_mass_fraction_max"] = number(maxOf(t, "EjectedMassFraction"));
  s["fragments"] = static_cast<long>(t.at(last, "Fragments"));
  s["fragments_max"] = static_cast<long>(maxOf(t, "Fragments"));
  s["sauter_mean_diameter_final"] = number(t.at(last, "SauterMeanDiameter"));
  // The splat (the deposit: clusters touching the substrate) solidifies when none of its particles
  // is mushy or liquid; the whole droplet only when the ejecta have frozen too, which without an
  // ambient gas may never be.
  nlohmann::json splat_solid = nullptr, droplet_solid = nullptr, on_substrate_solid = nullptr;
  for (std::size_t r = 0; r < n && splat_solid.is_null(); ++r)
    if (t.at(r, "DepositParticles") > 0.0 && t.at(r, "DepositUnsolidParticles") == 0.0)
      splat_solid = t.at(r, "Time");
  // Tables from before the Splat columns have none: no value.
  const bool has_splat = std::find(t.names.begin(), t.names.end(), "SplatParticles") != t.names.end();
  for (std::size_t r = 0; has_splat && r < n && on_substrate_solid.is_null(); ++r)
    if (t.at(r, "SplatParticles") > 0.0 && t.at(r, "SplatUnsolidParticles") == 0.0)
      on_substrate_solid = t.at(r, "Time");
  for (std::size_t r = 0; r < n && droplet_solid.is_null(); ++r)
    if (t.at(r, "MushyParticles") + t.at(r, "LiquidParticles") == 0.0) droplet_solid = t.at(r, "Time");
  s["solidification_time"] = splat_solid;
  s["splat_solidification_time"] = on_substrate_solid;
  s["droplet_solidification_time"] = droplet_solid;
  s["solid_mass_fraction_final"] = number(t.at(last, "SolidMassFraction"));
  s["front_height_final"] = number(t.at(last, "FrontHeightMean"));
  s["basis"] = summaryBasis();
  s["null_reasons"] = nullReasons(t, s);
  return s;
}

}  // namespace splat::metrics
