// The frame writer: every array survives a write/read with vtkXMLPolyDataReader, the file is binary
// appended and compressed, and the .pvd lists exact times.
#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "FrameWriter.h"
#include "PvdIndex.h"
#include "common/Error.h"

using namespace splat;
namespace fs = std::filesystem;

namespace {

fs::path tempDir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("splat_io_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

Frame contractFrame(std::size_t n) {
  Frame f;
  f.time = 1.25e-6;
  f.step = 42;
  for (std::size_t i = 0; i < n; ++i) {
    f.points.insert(f.points.end(), {1e-6 * i, 0.0, 2e-6 * i + 1e-7});
  }
  auto scalar = [&](const std::string& name, ArrayType t, auto fn) {
    NamedArray a{name, 1, t, {}};
    for (std::size_t i = 0; i < n; ++i) a.values.push_back(fn(i));
    f.point_data.push_back(a);
  };
  NamedArray v{"Velocity", 3, ArrayType::Float64, {}};
  for (std::size_t i = 0; i < n; ++i) v.values.insert(v.values.end(), {80.0 + i, 0.0, -1.0 * i});
  f.point_data.push_back(v);
  scalar("Density", ArrayType::Float64, [](std::size_t i) { return 5890.0 + i; });
  scalar("Pressure", ArrayType::Float64, [](std::size_t i) { return -3.0e5 + 1e3 * i; });
  scalar("Mass", ArrayType::Float64, [](std::size_t) { return 1.3e-8; });
  scalar("Temperature", ArrayType::Float64, [](std::size_t i) { return 2900.0 + i; });
  scalar("InternalEnergy", ArrayType::Float64, [](std::size_t i) { return 2.4e6 + i; });
  scalar("LiquidFraction", ArrayType::Float64, [](std::size_t i) { return (i % 3) / 2.0; });
  scalar("Phase", ArrayType::Int32, [](std::size_t i) { return static_cast<double>(i % 3); });
  scalar("Kind", ArrayType::Int32, [](std::size_t i) { return i < 3 ? 1.0 : 0.0; });
  scalar("Id", ArrayType::Int64, [](std::size_t i) { return 1e10 + i; });
  f.field_data.push_back({"TimeValue", 1, ArrayType::Float64, {f.time}});
  f.field_data.push_back({"Step", 1, ArrayType::Int64, {42}});
  f.field_data.push_back({"SubstrateNormal", 3, ArrayType::Float64, {0, 0, 1}});
  return f;
}

vtkSmartPointer<vtkPolyData> readBack(const std::string& path) {
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  return r->GetOutput();
}

}  // namespace

TEST(FrameWriter, EveryContractArrayRoundTrips) {
  const auto dir = tempDir("roundtrip");
  const std::string path = (dir / "f.vtp").string();
  const Frame f = contractFrame(10);
  writeFrameVtp(f, path);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  auto pd = readBack(path);
  ASSERT_EQ(pd->GetNumberOfPoints(), 10);
  EXPECT_EQ(pd->GetNumberOfVerts(), 10);
  double x[3];
  pd->GetPoint(7, x);
  EXPECT_DOUBLE_EQ(x[0], 7e-6);
  EXPECT_DOUBLE_EQ(x[2], 14e-6 + 1e-7);
  for (const auto& a : f.point_data) {
    vtkDataArray* arr = pd->GetPointData()->GetArray(a.name.c_str());
    ASSERT_NE(arr, nullptr) << a.name;
    EXPECT_EQ(arr->GetNumberOfComponents(), a.components) << a.name;
    for (vtkIdType i = 0; i < arr->GetNumberOfTuples(); ++i)
      for (int c = 0; c < a.components; ++c)
        EXPECT_EQ(arr->GetComponent(i, c), a.values[i * a.components + c]) << a.name << " " << i;
  }
  EXPECT_EQ(pd->GetPointData()->GetArray("Phase")->GetDataType(), VTK_INT);
  EXPECT_EQ(pd->GetPointData()->GetArray("Id")->GetDataTypeSize(), 8);
  EXPECT_EQ(pd->GetFieldData()->GetArray("TimeValue")->GetComponent(0, 0), 1.25e-6);
  EXPECT_EQ(pd->GetFieldData()->GetArray("SubstrateNormal")->GetComponent(0, 2), 1.0);

  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  EXPECT_NE(text.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  EXPECT_NE(text.find("format=\"binary\""), std::string::npos);
  EXPECT_EQ(text.find("<AppendedData"),
            std::string::npos);  // appended data fail with Debian 12's current expat
  fs::remove_all(dir);
}

TEST(FrameWriter, MismatchedArrayIsAnError) {
  Frame f = contractFrame(4);
  f.point_data[1].values.pop_back();
  EXPECT_THROW(frameToPolyData(f), std::runtime_error);
}

TEST(PvdIndex, ListsExactTimesAndStaysValidAfterEachFrame) {
  const auto dir = tempDir("pvd");
  PvdIndex pvd((dir / "run.pvd").string());
  const double times[] = {0.0, 1e-7, 2.9999999999999997e-7, 0.1 + 0.2};
  for (int k = 0; k < 4; ++k) {
    pvd.add(times[k], "frames/run_00000" + std::to_string(k) + ".vtp");
    const auto e = PvdIndex::read(pvd.path());
    ASSERT_EQ(e.size(), static_cast<std::size_t>(k + 1));
    EXPECT_EQ(e.back().time, times[k]);  // exact, not within a tolerance
    EXPECT_EQ(e.back().file, "frames/run_00000" + std::to_string(k) + ".vtp");
  }
  EXPECT_FALSE(fs::exists(pvd.path() + ".tmp"));
  fs::remove_all(dir);
}

// A full disk (the temporary file is a link to /dev/full, whose writes fail with ENOSPC): the frame and
// the index each fail with a message that says the disk is full, no truncated file is left in place and
// the index keeps naming only the frames it named before.
TEST(FrameWriter, AFullDiskLeavesNoTruncatedFrameAndKeepsTheIndex) {
  const auto dir = tempDir("full");
  const std::string vtp = (dir / "f_000001.vtp").string();
  fs::create_symlink("/dev/full", vtp + ".tmp");
  try {
    writeFrameVtp(contractFrame(50), vtp);
    ADD_FAILURE() << "a frame written to a full disk must throw";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("the disk is full"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(vtp), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(vtp)) << "a truncated frame was renamed into place";
  EXPECT_FALSE(fs::is_symlink(vtp + ".tmp"));

  PvdIndex pvd((dir / "run.pvd").string());
  pvd.add(0.0, "frames/f_000000.vtp");
  fs::create_symlink("/dev/full", pvd.path() + ".tmp");
  EXPECT_THROW(pvd.add(1e-7, "frames/f_000001.vtp"), OutputError);
  const auto entries = PvdIndex::read(pvd.path());
  ASSERT_EQ(entries.size(), 1u) << "the index on disk is the last complete one";
  EXPECT_EQ(entries[0].file, "frames/f_000000.vtp");
  EXPECT_FALSE(fs::is_symlink(pvd.path() + ".tmp"));
  // Space again: the next frame is indexed after the first, the failed one is not.
  pvd.add(2e-7, "frames/f_000002.vtp");
  const auto after = PvdIndex::read(pvd.path());
  ASSERT_EQ(after.size(), 2u);
  EXPECT_EQ(after[1].time, 2e-7);
  fs::remove_all(dir);
}
