// The plot script's inputs (app/RunPlots.h): the correlation only where it applies (3D), with the
// value of Eq. 20 for the case's own Re; the Neumann front only where a frozen layer can grow.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "RunPlots.h"

namespace splat {
namespace {

namespace fs = std::filesystem;

/// The inputs for a case of `dimension` with the `sections` (TOML tables) after its material.
nlohmann::json inputsFor(const std::string& name, int dimension, const std::string& sections = "") {
  const fs::path dir = fs::temp_directory_path() / ("splat_runplots_" + name);
  fs::create_directories(dir);
  std::ofstream(dir / "case.resolved.toml")
      << "format_version = 1\ndimension = " << dimension << "\n[material]\nfile = \"" << SPLAT_SOURCE_DIR
      << "/cases/materials/ysz.toml\"\n"
      << sections;
  PlotRun r;
  r.label = name;
  r.metrics_csv = (dir / "metrics.csv").string();
  r.case_file = (dir / "case.resolved.toml").string();
  const auto j = nlohmann::json::parse(plotInputsJson({r}, (dir / "plots").string()));
  fs::remove_all(dir);
  return j["runs"][0];
}

TEST(RunPlots, TheCorrelationOnlyIn3DWithTheCasesReynoldsNumber) {
  const auto j3 = inputsFor("3d", 3, "[droplet]\nimpact_angle = 0.0\n");
  ASSERT_TRUE(j3["correlation"].is_object()) << j3.dump(2);
  // Re = rho d V / mu = 5890 * 60e-6 * 80 / 0.008 = 3534; xi = 1.2941 Re^0.125 = 3.600.
  EXPECT_NEAR(j3["correlation"]["value"].get<double>(), 1.2941 * std::pow(3534.0, 0.125), 1e-3);
  EXPECT_NE(j3["correlation"]["label"].get<std::string>().find("Re = 3534"), std::string::npos) << j3.dump(2);
  const auto j2 = inputsFor("2d", 2);
  EXPECT_TRUE(j2["correlation"].is_null());
  EXPECT_NE(j2["correlation_note"].get<std::string>().find("2D"), std::string::npos);
  EXPECT_EQ(j2["dimension"], 2);
}

TEST(RunPlots, TheNeumannFrontOnlyWhereAFrozenLayerGrows) {
  const auto on = inputsFor("freezing", 2);
  ASSERT_TRUE(on["neumann"].is_object());
  EXPECT_NEAR(on["neumann"]["lambda"].get<double>(), 0.78, 0.03);  // YSZ 3000 K on 500 K (StefanTest)
  const auto hot = inputsFor("hot", 2, "[substrate]\ntemperature = 2990.0\n");
  EXPECT_TRUE(hot["neumann"].is_null());  // a substrate above the melting point freezes nothing
  const auto none = inputsFor("nophase", 2, "[physics]\nphase = \"none\"\n");
  EXPECT_TRUE(none["neumann"].is_null());
  EXPECT_NE(none["neumann_note"].get<std::string>().find("phase model"), std::string::npos);
}

}  // namespace
}  // namespace splat
