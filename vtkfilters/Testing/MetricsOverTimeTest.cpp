// vtkSplatMetrics over time on a synthetic .pvd series, and `splatsph metrics` (runMetricsCommand).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "FilterTestUtilities.h"
#include "SplatMetricsCommand.h"
#include "SyntheticFrame.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkPVDReader.h"
#include "vtkSmartPointer.h"
#include "vtkSplatMetrics.h"
#include "vtkTable.h"
#include "vtkXMLPolyDataWriter.h"

namespace {

namespace fs = std::filesystem;
using namespace splat::testing;

constexpr double dx = 1e-6;
const double kTimes[3] = {0.0, 1.0e-6, 2.5e-6};  // uneven on purpose
const double kRadii[3] = {10 * dx, 13 * dx, 15 * dx};

// Three frames: a growing disk, liquid, then with a solid bottom layer, then all solid.
fs::path writeSeries(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("splat_metrics_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir / "frames");
  std::ofstream pvd(dir / (name + ".pvd"));
  pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
         "byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  for (int f = 0; f < 3; ++f) {
    splat::metrics::FrameDroplets s;
    s.info = frameInfo(3, dx, 20 * dx);
    s.info.time = 99.0;  // the .pvd time wins over the field data
    s.info.step = 100 * f;
    addEllipse(s, kRadii[f], kRadii[f], 0.0, 1, 0.0, 0.0, f == 0 ? 2 : 0);
    addEllipse(s, kRadii[f], kRadii[f], 0.0, 1, 0.0, 0.0, f == 2 ? 0 : 2);
    // the second call duplicates the layer in place: lift it one spacing
    for (std::size_t i = s.size() / 2; i < s.size(); ++i) s.position[3 * i + 2] += dx;
    char file[64];
    std::snprintf(file, sizeof file, "frames/%s_%06d.vtp", name.c_str(), f);
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetInputData(makeFrame(s));
    w->SetFileName((dir / file).string().c_str());
    w->SetDataModeToBinary();  // appended data fail with the current Debian 12 expat (FrameWriter.cpp)
    w->SetCompressorTypeToZLib();
    EXPECT_EQ(w->Write(), 1);
    pvd << "    <DataSet timestep=\"" << kTimes[f] << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
  }
  pvd << "  </Collection>\n</VTKFile>\n";
  return dir / (name + ".pvd");
}

/// The metrics table of one frame, serial.
vtkSmartPointer<vtkTable> metricsOf(const splat::metrics::FrameDroplets& s) {
  vtkNew<vtkSplatMetrics> f;
  f->SetController(nullptr);
  f->SetInputData(makeFrame(s));
  f->Update();
  return f->GetOutput();
}

/// vtkSplatMetrics over every time step of a .pvd, serial (not yet updated).
struct OverTimePipeline {
  vtkNew<vtkPVDReader> reader;
  vtkNew<vtkSplatMetrics> metrics;
  explicit OverTimePipeline(const fs::path& pvd) {
    reader->SetFileName(pvd.string().c_str());
    metrics->SetController(nullptr);
    metrics->SetInputConnection(reader->GetOutputPort());
    metrics->OverTimeOn();
  }
};

TEST(SplatMetricsOverTime, OneRowPerStepWithExactTimesAndSpreadingSpeed) {
  const fs::path pvd = writeSeries("overtime");
  OverTimePipeline p(pvd);
  vtkSplatMetrics* f = p.metrics;
  f->Update();
  vtkTable* t = f->GetOutput();
  ASSERT_EQ(t->GetNumberOfRows(), 3);
  for (int r = 0; r < 3; ++r) {
    EXPECT_DOUBLE_EQ(cell(t, "Time", r), kTimes[r]);
    EXPECT_EQ(cell(t, "Step", r), 100.0 * r);
    EXPECT_NEAR(cell(t, "EffectiveDiameter", r), 2 * kRadii[r], 0.03 * 2 * kRadii[r]);
  }
  EXPECT_TRUE(std::isnan(cell(t, "SpreadingSpeed", 0)));
  const double expected = (cell(t, "EffectiveDiameter", 2) - cell(t, "EffectiveDiameter", 1)) / 1.5e-6;
  EXPECT_NEAR(cell(t, "SpreadingSpeed", 2), expected, 1e-9 * std::abs(expected));
  EXPECT_NEAR(cell(t, "FrontHeightMean", 1), 1.0 * dx, 0.5 * dx);  // solid layer at dx/2, liquid at 3dx/2
  EXPECT_EQ(cell(t, "SolidMassFraction", 2), 1.0);
  // A second update walks the steps again and gives the same table.
  f->Modified();
  f->Update();
  EXPECT_EQ(f->GetOutput()->GetNumberOfRows(), 3);
}

// Collects the messages of the error events of the algorithms it watches.
struct ErrorRecorder {
  std::string text;
  vtkNew<vtkCallbackCommand> callback;
  ErrorRecorder() {
    callback->SetClientData(this);
    callback->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
      if (call)
        static_cast<ErrorRecorder*>(client)->text += std::string(static_cast<const char*>(call)) + "\n";
    });
  }
  void watch(vtkAlgorithm* a) { a->AddObserver(vtkCommand::ErrorEvent, callback); }
};

// A .pvd that lists a frame whose file is gone: the error names the time step, not a field it lacks
// (issue 14, item 8: the plugin's Splat Metrics Over Time gave 0 rows and "no ParticleSpacing").
TEST(SplatMetricsOverTime, AMissingFrameIsNamedByItsTime) {
  const fs::path pvd = writeSeries("holed");
  fs::remove(pvd.parent_path() / "frames/holed_000001.vtp");
  OverTimePipeline p(pvd);
  vtkSplatMetrics* f = p.metrics;
  ErrorRecorder errors;
  errors.watch(f);
  errors.watch(p.reader);
  f->Update();
  EXPECT_NE(errors.text.find("the frame at t = 1e-06 s (time step 2 of 3) is empty"), std::string::npos)
      << errors.text;
  EXPECT_EQ(errors.text.find("ParticleSpacing"), std::string::npos) << errors.text;
}

// A solid splat plus a liquid lump on the substrate far downstream: the lump is deposit unless the
// solver marked it Ejected (frozen ejecta that ran off the substrate's end).
TEST(SplatMetrics, DepositLeavesOutParticlesMarkedEjected) {
  for (int marked : {0, 1}) {
    splat::metrics::FrameDroplets s;
    s.info = frameInfo(3, dx, 20 * dx);
    addEllipse(s, 10 * dx, 10 * dx, 0.0, 2, 0.0, 0.0, 0);  // solid splat, two rows on the substrate
    const std::size_t splat = s.size();
    addEllipse(s, 2 * dx, 2 * dx, 0.0, 1, 60 * dx, 0.0, 2);  // liquid lump, one row
    for (std::size_t i = splat; i < s.size(); ++i) s.ejected[i] = marked;
    const vtkSmartPointer<vtkTable> t = metricsOf(s);
    const double lump = static_cast<double>(s.size() - splat);
    EXPECT_GT(lump, 0.0);
    EXPECT_EQ(cell(t, "DepositParticles", 0), marked ? double(splat) : double(s.size())) << marked;
    EXPECT_EQ(cell(t, "DepositUnsolidParticles", 0), marked ? 0.0 : lump) << marked;
    EXPECT_EQ(cell(t, "LiquidParticles", 0), lump);  // the droplet's phase counts keep every particle
  }
}

// A drop in flight over the substrate that the solver has not marked Ejected (it has not left the ejecta
// box yet) is deposit but not splat: the splat's solidification does not wait for it to land (issue 13:
// without the quiescent freeze the reference case's deposit stayed unsolid to 284 us for two mushy
// particles 105 um up, over a splat solid at 94 us).
TEST(SplatMetrics, SplatLeavesOutDropsInFlight) {
  splat::metrics::FrameDroplets s;
  s.info = frameInfo(3, dx, 20 * dx);
  addBlock(s, {-8 * dx, -8 * dx, 0.5 * dx}, 17, 17, 1, 0.0, 0);  // solid splat on the substrate
  const std::size_t splat = s.size();
  addBlock(s, {40 * dx, -3 * dx, 40.5 * dx}, 7, 7, 1, 1.0, 2);  // a liquid drop 40 dx up
  addBlock(s, {-8 * dx, -8 * dx, 1.5 * dx}, 1, 1, 1, 0.5, 1);   // one mushy particle on the splat
  const vtkSmartPointer<vtkTable> t = metricsOf(s);
  EXPECT_EQ(cell(t, "DepositParticles", 0), double(s.size()));
  EXPECT_EQ(cell(t, "DepositUnsolidParticles", 0), double(s.size() - splat));
  EXPECT_EQ(cell(t, "SplatParticles", 0), double(splat + 1));
  EXPECT_EQ(cell(t, "SplatUnsolidParticles", 0), 1.0);  // the mushy one on the splat, not the drop
}

// The phase front is the deposit's: a solid-under-liquid drop 40 dx up, marked Ejected (frozen ejecta
// in flight or parked at the ejecta box), must not lift the front height (issue 14, item 2: 84 um
// over a 7 um deposit).
TEST(SplatMetrics, FrontHeightLeavesOutTheEjecta) {
  for (int marked : {1, 0}) {
    splat::metrics::FrameDroplets s;
    s.info = frameInfo(3, dx, 20 * dx);
    addBlock(s, {-8 * dx, -8 * dx, 0.5 * dx}, 17, 17, 1, 0.0, 0);  // solid row on the substrate
    addBlock(s, {-8 * dx, -8 * dx, 1.5 * dx}, 17, 17, 1, 1.0, 2);  // liquid row over it: front ~ dx
    const std::size_t splat = s.size();
    addBlock(s, {40 * dx, -3 * dx, 40.5 * dx}, 7, 7, 1, 0.0, 0);  // the same pair 40 dx up
    addBlock(s, {40 * dx, -3 * dx, 41.5 * dx}, 7, 7, 1, 1.0, 2);
    for (std::size_t i = splat; i < s.size(); ++i) s.ejected[i] = marked;
    const vtkSmartPointer<vtkTable> t = metricsOf(s);
    if (marked) {
      EXPECT_NEAR(cell(t, "FrontHeightMean", 0), 1.0 * dx, 0.5 * dx);
      EXPECT_LT(cell(t, "FrontHeightMax", 0), 2.0 * dx);
    } else {  // not ejecta: part of the deposit, and its front counts
      EXPECT_GT(cell(t, "FrontHeightMax", 0), 35.0 * dx);
    }
  }
}

TEST(MetricsCommand, WritesTheCsvAndTheSummaryWithAllKeys) {
  const fs::path pvd = writeSeries("command");
  const fs::path csv = pvd.parent_path() / "out.csv", json = pvd.parent_path() / "summary.json";
  std::ostringstream log;
  EXPECT_EQ(splat::runMetricsCommand(pvd.string(), csv.string(), json.string(), log), 0);
  std::ifstream in(csv);
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) ++lines;
  EXPECT_EQ(lines, 4);  // header + 3 frames
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(json));
  for (const char* key : {"flattening_ratio_final", "flattening_ratio_max", "aspect_ratio_final", "splashed",
                          "ejected_mass_fraction", "fragments", "solidification_time", "front_height_final"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_DOUBLE_EQ(s["solidification_time"].get<double>(), kTimes[2]);
  EXPECT_NEAR(s["flattening_ratio_final"].get<double>(), 1.5, 0.03);
  EXPECT_NEAR(s["flattening_ratio_max"].get<double>(), s["flattening_ratio_final"].get<double>(), 1e-12);
  EXPECT_FALSE(s["splashed"].get<bool>());
  EXPECT_EQ(s["fragments"].get<int>(), 0);
  EXPECT_TRUE(s["front_height_final"].is_null());  // all solid at the end: no front
  EXPECT_NE(log.str().find("3 frame(s)"), std::string::npos);
}

TEST(MetricsCommand, AcceptsASingleFrameAndDefaultsNextToIt) {
  const fs::path pvd = writeSeries("single");
  const fs::path vtp = pvd.parent_path() / "frames" / "single_000001.vtp";
  std::ostringstream log;
  EXPECT_EQ(splat::runMetricsCommand(vtp.string(), "", "", log), 0);
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(vtp.parent_path() / "metrics_summary.json"));
  EXPECT_EQ(s["frames"].get<int>(), 1);
  EXPECT_TRUE(s["solidification_time"].is_null());
  EXPECT_TRUE(fs::exists(vtp.parent_path() / "metrics.csv"));
}

TEST(MetricsCommand, BadInputNamesTheFile) {
  std::ostringstream log;
  try {
    splat::runMetricsCommand("/nonexistent/run.pvd", "", "", log);
    FAIL() << "no exception";
  } catch (const splat::MetricsInputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/run.pvd"), std::string::npos);
  }
  const fs::path bad = fs::path(::testing::TempDir()) / "splat_not_a_frame.txt";
  std::ofstream(bad) << "hello";
  EXPECT_THROW(splat::runMetricsCommand(bad.string(), "", "", log), splat::MetricsInputError);
  const fs::path garbage = fs::path(::testing::TempDir()) / "splat_garbage.vtp";
  std::ofstream(garbage) << "not xml";
  EXPECT_THROW(splat::runMetricsCommand(garbage.string(), "", "", log), splat::MetricsInputError);
  const fs::path pvd = writeSeries("unwritable");
  EXPECT_THROW(splat::runMetricsCommand(pvd.string(), "/nonexistent/dir/m.csv", "", log),
               splat::MetricsOutputError);
}

}  // namespace
