#include "RunPlots.h"

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "case/CaseReader.h"
#include "case/ImpactNumbers.h"
#include "physics/phase/NeumannFront.h"

namespace splat {

namespace fs = std::filesystem;

namespace {

std::string fixed(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

nlohmann::json runInputs(const PlotRun& r) {
  nlohmann::json j = {
      {"label", r.label},
      {"metrics_csv", r.metrics_csv},
      {"diagnostics_csv", r.diagnostics_csv.empty() ? nlohmann::json() : nlohmann::json(r.diagnostics_csv)},
      {"dimension", nullptr},
      {"diameter", nullptr},
      {"correlation", nullptr},
      {"correlation_note", "no case.resolved.toml beside the run: no correlation"},
      {"neumann", nullptr},
      {"neumann_note", "no case.resolved.toml beside the run: no Neumann front"}};
  if (r.case_file.empty()) return j;
  const Case c = readCase(r.case_file);
  j["dimension"] = c.dimension;
  if (c.droplet.enabled) j["diameter"] = c.droplet.diameter;
  if (!c.droplet.enabled || !(c.droplet.speed > 0)) {
    j["correlation_note"] = "no droplet impact: no correlation";
  } else if (c.dimension == 3) {
    const ImpactNumbers n = impactNumbers(c);
    j["correlation"] = {
        {"label", "Madejski-Jones xi = 1.2941 Re^0.125 = " + fixed("%.2f", n.madejski_jones_flattening) +
                      " (Eq. 20, Re = " + fixed("%.0f", n.reynolds) + " normal)"},
        {"value", n.madejski_jones_flattening}};
    j["correlation_note"] = "";
  } else {
    j["correlation_note"] = "2D: no correlation applies (all are for 3D axisymmetric spreading)";
  }
  const bool freezes = c.substrate.enabled && c.substrate.thermal == SubstrateThermal::Isothermal &&
                       c.physics.phase != PhaseModelType::None && c.droplet.enabled &&
                       c.substrate.temperature < c.material.melting_temperature &&
                       c.droplet.temperature > c.material.melting_temperature;
  if (freezes) {
    const NeumannFront f{c.material, c.substrate.temperature, c.droplet.temperature};
    j["neumann"] = {{"lambda", f.lambda()},
                    {"alpha_s", c.material.diffusivitySolid()},
                    {"label", "Neumann s = 2 lambda sqrt(alpha_s t), lambda = " + fixed("%.3f", f.lambda()) +
                                  " (from t = 0)"}};
    j["neumann_note"] = "";
  } else {
    j["neumann_note"] =
        "no Neumann front: it needs a phase model, an isothermal substrate below the "
        "melting point and a droplet above it";
  }
  return j;
}

}  // namespace

std::string plotInputsJson(const std::vector<PlotRun>& runs, const std::string& output_dir) {
  nlohmann::json j = {{"runs", nlohmann::json::array()}, {"output", output_dir}};
  for (const PlotRun& r : runs) j["runs"].push_back(runInputs(r));
  return j.dump(2) + "\n";
}

PlotRun plotRunOf(const std::string& pvd, const std::string& metrics_csv) {
  const fs::path dir = fs::absolute(fs::path(pvd)).parent_path();
  PlotRun r;
  r.label = dir.filename().string();
  r.metrics_csv = metrics_csv;
  std::error_code ec;
  if (fs::is_regular_file(dir / "diagnostics.csv", ec))
    r.diagnostics_csv = (dir / "diagnostics.csv").string();
  if (fs::is_regular_file(dir / "case.resolved.toml", ec))
    r.case_file = (dir / "case.resolved.toml").string();
  return r;
}

}  // namespace splat
