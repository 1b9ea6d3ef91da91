// Case reading: values, units, material files, overrides, and errors that name file:line and key.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "case/CaseReader.h"
#include "case/Schema.h"
#include "common/Error.h"
#include "kernel/KernelConstants.h"
#include "physics/surface/CalibrationFile.h"

using namespace splat;

namespace {
const std::string kSource = SPLAT_SOURCE_DIR;

std::string errorOf(const std::string& text, const std::vector<KeyOverride>& o = {}) {
  try {
    readCaseString(text, "test.toml", o, kSource + "/cases");
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(CaseReader, ReadsValuesAndConvertsDegrees) {
  const Case c = readCaseString(
      "name = \"t\"\ndimension = 3\n[droplet]\ndiameter = 5e-5\nimpact_angle = 30\n"
      "[numerics]\nkernel = \"wendland_c2\"\nspacing = 2e-6\n",
      "t.toml");
  EXPECT_EQ(c.dimension, 3);
  EXPECT_DOUBLE_EQ(c.droplet.diameter, 5e-5);
  EXPECT_NEAR(c.droplet.impact_angle, kPi / 6, 1e-15);
  EXPECT_EQ(c.numerics.kernel, KernelType::WendlandC2);
  EXPECT_EQ(c.output.directory, "out/t");
}

TEST(CaseReader, MaterialFileThenCaseOverrides) {
  const Case c = readCaseString("[material]\nfile = \"materials/ysz.toml\"\nsurface_tension = 0.5\n",
                                "t.toml", {}, kSource + "/cases");
  EXPECT_EQ(c.material.name, "YSZ");
  EXPECT_DOUBLE_EQ(c.material.density, 5890.0);
  EXPECT_DOUBLE_EQ(c.material.latent_heat, 7.07e5);
  EXPECT_DOUBLE_EQ(c.material.surface_tension, 0.5);
}

TEST(CaseReader, UnknownKeyNamesLineAndKey) {
  const std::string e = errorOf("name = \"x\"\n[droplet]\ndiameter = 6e-5\nspeeed = 3\n");
  EXPECT_NE(e.find("test.toml:4"), std::string::npos) << e;
  EXPECT_NE(e.find("droplet.speeed"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("speed"), std::string::npos) << e;  // suggests the allowed keys
}

TEST(CaseReader, WrongTypeAndRange) {
  std::string e = errorOf("[droplet]\ndiameter = \"big\"\n");
  EXPECT_NE(e.find("test.toml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number"), std::string::npos) << e;
  e = errorOf("[droplet]\n\ndiameter = -1e-6\n");
  EXPECT_NE(e.find("test.toml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("droplet.diameter"), std::string::npos) << e;
  EXPECT_NE(e.find("> 0"), std::string::npos) << e;
  e = errorOf("[numerics]\nkernel = \"gauss\"\n");
  EXPECT_NE(e.find("cubic_spline"), std::string::npos) << e;
  e = errorOf("[droplet]\nimpact_angle = 95\n");
  EXPECT_NE(e.find("degrees"), std::string::npos) << e;
}

TEST(CaseReader, OverridesFromCommandLine) {
  const Case c =
      readCaseString("[droplet]\ndiameter = 6e-5\n", "t.toml",
                     {parseOverride("droplet.diameter=3e-5"), parseOverride("numerics.kernel=wendland_c4"),
                      parseOverride("physics.gravity=[0,0,-9.81]")});
  EXPECT_DOUBLE_EQ(c.droplet.diameter, 3e-5);
  EXPECT_EQ(c.numerics.kernel, KernelType::WendlandC4);
  EXPECT_DOUBLE_EQ(c.physics.gravity[2], -9.81);
  const std::string e = errorOf("name = \"t\"\n", {parseOverride("droplet.diameter=-2")});
  EXPECT_NE(e.find("command line --set droplet.diameter"), std::string::npos) << e;
  EXPECT_NE(errorOf("name = \"t\"\n", {parseOverride("droplet.colour=red")}).find("unknown key"),
            std::string::npos);
  EXPECT_THROW(parseOverride("no-equals-sign"), CaseError);
  EXPECT_THROW(parseOverride(" = 3"), CaseError);
  // --set 'key = value' (quoted with spaces): the spaces are not part of the key or the value.
  const KeyOverride spaced = parseOverride(" droplet.diameter  = 3e-5 ");
  EXPECT_EQ(spaced.path, "droplet.diameter");
  EXPECT_EQ(spaced.value, "3e-5");
  EXPECT_EQ(readCaseString("name = \"t\"\n", "t.toml", {parseOverride("numerics.kernel = wendland_c4")})
                .numerics.kernel,
            KernelType::WendlandC4);
  // A number override keeps every digit (std::to_string would give 2e-6 for 1.5e-6).
  const Case n = readCaseString("name = \"t\"\n", "t.toml", {numberOverride("numerics.spacing", 1.5e-6)});
  EXPECT_EQ(n.numerics.spacing, 1.5e-6);
}

TEST(CaseReader, CrossKeyChecks) {
  EXPECT_NE(errorOf("dimension = 2\n[droplet]\nshape = \"sphere\"\n").find("droplet.shape"),
            std::string::npos);
  EXPECT_NE(errorOf("[time]\nend = 1e-6\noutput_interval = 2e-6\n").find("time.output_interval"),
            std::string::npos);
  // The tensile control reads the shifting model's free-surface indicator.
  EXPECT_NE(errorOf("[numerics]\npressure_term = \"tensile_control\"\n").find("numerics.shifting"),
            std::string::npos);
  EXPECT_EQ(errorOf("[numerics]\npressure_term = \"tensile_control\"\nshifting = \"delta_plus\"\n"), "");
  EXPECT_NE(errorOf("[numerics]\nshifting = \"fickian\"\n").find("delta_plus"), std::string::npos);
  // The frozen skin banks what the conduction takes below the liquidus: it needs both, and the substrate.
  EXPECT_EQ(errorOf("[physics]\ncontact_freezing = \"skin\"\n"), "");
  EXPECT_NE(
      errorOf("[physics]\ncontact_freezing = \"skin\"\nphase = \"none\"\n").find("physics.contact_freezing"),
      std::string::npos);
  EXPECT_NE(errorOf("[physics]\ncontact_freezing = \"skin\"\n[substrate]\nthermal = \"conducting\"\n")
                .find("isothermal"),
            std::string::npos);
  EXPECT_NE(errorOf("[physics]\nsolid_pressure = \"mirrored\"\n").find("extrapolated"), std::string::npos);
  // Scenes that cannot be what the user meant (issue 14, item 7); the bad-input corpus runs them through the
  // CLI.
  EXPECT_NE(errorOf("[droplet]\nimpact_angle = 90\n").find("never touches"), std::string::npos);
  EXPECT_EQ(errorOf("[droplet]\nimpact_angle = 89.9\n"), "");
  EXPECT_NE(errorOf("[droplet]\ntemperature = 2949.0\n").find("droplet.temperature"), std::string::npos);
  EXPECT_EQ(errorOf("[droplet]\ntemperature = 2949.0\n[physics]\nphase = \"none\"\n"), "");
  EXPECT_EQ(errorOf("[droplet]\ntemperature = 2950.0\n"), "");
  EXPECT_NE(
      errorOf("[numerics]\ndensity = \"continuity\"\nsmoothing_ratio = 1.2\n[physics]\nsurface_tension = "
              "\"csf\"\n")
          .find("numerics.smoothing_ratio"),
      std::string::npos);
  EXPECT_EQ(
      errorOf("[numerics]\ndensity = \"continuity\"\nsmoothing_ratio = 1.3\n[physics]\nsurface_tension = "
              "\"csf\"\n"),
      "");
  // 20,001 frames: one more than output.max_frames allows; raising the limit accepts them.
  EXPECT_NE(errorOf("[time]\nend = 2e-2\noutput_interval = 1e-6\n").find("20001 frames"), std::string::npos);
  EXPECT_EQ(errorOf("[time]\nend = 2e-2\noutput_interval = 1e-6\n[output]\nmax_frames = 20001\n"), "");
  EXPECT_EQ(errorOf("[time]\nend = 1.9999e-2\noutput_interval = 1e-6\n"), "");
  for (const char* name : {"", "../x", "a/b", ".x", "a b"})
    EXPECT_NE(errorOf("name = \"" + std::string(name) + "\"\n").find("name"), std::string::npos) << name;
  EXPECT_EQ(errorOf("name = \"run_45deg-1.5um+skin\"\n"), "");
  EXPECT_NE(errorOf("name = \"" + std::string(101, 'n') + "\"\n").find("at most 100"), std::string::npos);
}

TEST(CaseReader, ResolvedCaseReadsBackToTheSameCase) {
  const Case a = readCaseString(
      "name = \"rt\"\ndimension = 3\n[material]\nfile = \"materials/ysz.toml\"\n[droplet]\nimpact_angle = "
      "45\n"
      "[[fluid_box]]\nmin = [0, 0, 0]\nmax = [1e-4, 1e-4, 1e-4]\n",
      "t.toml", {}, kSource + "/cases");
  auto withoutComments = [](const std::string& t) {
    std::string out, line;
    std::istringstream in(t);
    while (std::getline(in, line))
      if (line.rfind('#', 0) != 0) out += line + "\n";
    return out;
  };
  const std::string text = resolvedCaseToml(a);
  const Case b = readCaseString(text, "resolved.toml");
  EXPECT_EQ(withoutComments(resolvedCaseToml(b)), withoutComments(text));
  EXPECT_NEAR(b.droplet.impact_angle, kPi / 4, 1e-12);
  EXPECT_DOUBLE_EQ(b.material.conductivity_liquid, 2.32);
  ASSERT_EQ(b.fluid_boxes.size(), 1u);
  EXPECT_DOUBLE_EQ(b.fluid_boxes[0].max[2], 1e-4);
}

TEST(CaseReader, FormatDocIsCurrent) {
  if (std::getenv("SPLAT_UPDATE_DOCS"))
    std::ofstream(kSource + "/docs/case-format.md") << caseFormatMarkdown();
  std::ifstream in(kSource + "/docs/case-format.md");
  ASSERT_TRUE(in) << "docs/case-format.md is missing; regenerate with `splatsph case-format`";
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(doc, caseFormatMarkdown())
      << "docs/case-format.md is stale: rerun this test with SPLAT_UPDATE_DOCS=1";
}

// Enum names outside the reader (calibration files, the benchmark table) are the schema's own.
TEST(CaseSchema, EnumNamesAreTheCaseFileNames) {
  EXPECT_EQ(kernelName(KernelType::CubicSpline), "cubic_spline");
  EXPECT_EQ(kernelName(KernelType::WendlandC4), "wendland_c4");
  EXPECT_EQ(surfaceTensionName(SurfaceTensionModel::PairwiseCosine), "pairwise_cosine");
  EXPECT_STREQ(kernelKey(KernelType::WendlandC2), "wendland_c2");
  EXPECT_STREQ(surfaceModelKey(SurfaceTensionModel::Csf), "csf");
  EXPECT_EQ(enumName("numerics.density", static_cast<int>(DensityModel::Continuity)), "continuity");
  EXPECT_THROW(enumName("numerics.spacing", 0), std::logic_error);
  EXPECT_THROW(enumName("numerics.kernel", 3), std::logic_error);
}

// model = "as_published" fills in the study's numerics (case/ModelPreset.h); the case's own keys and
// --set still win, key by key.
TEST(CaseReader, AsPublishedModelSetsTheStudyNumericsTheCaseLeavesOut) {
  const Case plain = readCaseString("name = \"t\"\n", "t.toml");
  ASSERT_EQ(plain.time.max_dt, 0.0);  // otherwise the test proves nothing
  ASSERT_EQ(plain.numerics.sound_speed, 0.0);
  const Case c = readCaseString("name = \"t\"\nmodel = \"as_published\"\n", "t.toml");
  EXPECT_EQ(c.model, CaseModel::AsPublished);
  EXPECT_EQ(c.numerics.kernel, KernelType::CubicSpline);
  EXPECT_DOUBLE_EQ(c.numerics.smoothing_ratio, 1.0);
  EXPECT_EQ(c.numerics.density, DensityModel::Summation);
  EXPECT_EQ(c.numerics.viscosity, ViscosityModel::NewtonianStress);
  EXPECT_EQ(c.numerics.shifting, ShiftingModel::None);
  EXPECT_EQ(c.time.mode, TimeStepMode::Adaptive);
  EXPECT_DOUBLE_EQ(c.time.max_dt, 1e-9);
  EXPECT_DOUBLE_EQ(c.numerics.sound_speed, 250.0);
  EXPECT_EQ(c.physics.heat, HeatModel::Conduction);
  EXPECT_EQ(c.physics.surface_tension, SurfaceTensionModel::None);

  const Case own = readCaseString(
      "name = \"t\"\nmodel = \"as_published\"\n[numerics]\nsmoothing_ratio = 1.3\n[time]\nmode = "
      "\"fixed\"\ndt = 1e-9\n",
      "t.toml", {{"physics.heat", "artificial_heat"}});
  EXPECT_DOUBLE_EQ(own.numerics.smoothing_ratio, 1.3);
  EXPECT_EQ(own.time.mode, TimeStepMode::Fixed);
  EXPECT_EQ(own.physics.heat, HeatModel::ArtificialHeat);
  EXPECT_EQ(own.numerics.kernel, KernelType::CubicSpline);  // the rest of the preset stays

  const Case by_set = readCaseString("name = \"t\"\n", "t.toml", {{"model", "as_published"}});
  EXPECT_EQ(by_set.numerics.density, DensityModel::Summation);
}

TEST(CaseReader, UnknownModelNamesTheAllowedPresets) {
  const std::string e = errorOf("name = \"x\"\nmodel = \"published\"\n");
  EXPECT_NE(e.find("test.toml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("\"as_published\""), std::string::npos) << e;
  EXPECT_NE(e.find("\"custom\""), std::string::npos) << e;
}

TEST(CaseReader, QualityPresetSetsTheSpacingTheCaseLeavesOut) {
  const Case plain = readCaseString("name = \"t\"\n", "t.toml");
  EXPECT_EQ(plain.quality, CaseQuality::Custom);
  const Case draft = readCaseString("name = \"t\"\nquality = \"draft\"\n", "t.toml");
  EXPECT_EQ(draft.quality, CaseQuality::Draft);
  EXPECT_DOUBLE_EQ(draft.numerics.spacing, 3e-6);
  EXPECT_DOUBLE_EQ(readCaseString("name = \"t\"\nquality = \"fine\"\n", "t.toml").numerics.spacing, 0.75e-6);
  // 3D rungs are coarser: 3, 2, 1.5 um.
  EXPECT_DOUBLE_EQ(
      readCaseString("name = \"t\"\nquality = \"standard\"\ndimension = 3\n", "t.toml").numerics.spacing,
      2e-6);
  // The case's own spacing and --set win; --set quality= chooses a preset for a case without one.
  EXPECT_DOUBLE_EQ(readCaseString("name = \"t\"\nquality = \"fine\"\n[numerics]\nspacing = 2e-6\n", "t.toml")
                       .numerics.spacing,
                   2e-6);
  EXPECT_DOUBLE_EQ(
      readCaseString("name = \"t\"\nquality = \"fine\"\n", "t.toml", {{"numerics.spacing", "5e-6"}})
          .numerics.spacing,
      5e-6);
  EXPECT_DOUBLE_EQ(readCaseString("name = \"t\"\n", "t.toml", {{"quality", "draft"}}).numerics.spacing, 3e-6);
  // With the study's model: the model's numerics and the preset's spacing together.
  const Case both = readCaseString("name = \"t\"\nmodel = \"as_published\"\nquality = \"draft\"\n", "t.toml");
  EXPECT_EQ(both.numerics.kernel, KernelType::CubicSpline);
  EXPECT_DOUBLE_EQ(both.numerics.spacing, 3e-6);
  const std::string e = errorOf("name = \"x\"\nquality = \"best\"\n");
  EXPECT_NE(e.find("test.toml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("\"draft\""), std::string::npos) << e;
}

// Every case users copy from cases/ (the study's set under cases/study/ included) reads as it stands.
TEST(CaseReader, EveryShippedCaseReads) {
  namespace fs = std::filesystem;
  int read = 0;
  for (const auto& e : fs::recursive_directory_iterator(kSource + "/cases")) {
    const fs::path p = e.path();
    const std::string parent = p.parent_path().filename().string();
    if (p.extension() != ".toml" || parent == "materials" || parent == "calibration") continue;
    EXPECT_NO_THROW(readCase(p.string())) << p;
    ++read;
  }
  EXPECT_GE(read, 9);  // the 2D/3D reference cases, validation, smoke and the study's
  const Case c = readCase(kSource + "/cases/study/ysz-2d-as-published.toml");
  EXPECT_EQ(c.model, CaseModel::AsPublished);
  EXPECT_EQ(c.numerics.density, DensityModel::Summation);
}
