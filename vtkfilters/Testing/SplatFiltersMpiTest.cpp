// Run under `mpirun -np 2`: every filter on a frame split across the ranks gives the serial
// answer (global reductions through vtkMPIController). Each rank also computes the serial
// answer on the whole frame to compare with.
#include <gtest/gtest.h>

#include <cmath>

#include "FilterTestUtilities.h"
#include "SyntheticFrame.h"
#include "vtkMPIController.h"
#include "vtkPointData.h"
#include "vtkSplatCrossSection.h"
#include "vtkSplatFragments.h"
#include "vtkSplatMetrics.h"
#include "vtkSplatPhaseFront.h"

namespace {

using namespace splat::testing;
using splat::metrics::FrameDroplets;

vtkMPIController* gController = nullptr;  // set in main, owned there
constexpr double dx = 1e-6;

// A disk splat (solid bottom layer, two liquid layers), split at x = 0 between the ranks, and
// a detached cluster that lies wholly on rank 1.
FrameDroplets splat3D() {
  FrameDroplets s;
  s.info = frameInfo(3, dx, 20 * dx);
  addEllipse(s, 14 * dx, 11 * dx, 20.0, 1, 0.0, 0.0, 0);
  const std::size_t solid = s.size();
  addEllipse(s, 14 * dx, 11 * dx, 20.0, 2, 0.0, 0.0, 2);
  for (std::size_t i = solid; i < s.size(); ++i) s.position[3 * i + 2] += dx;
  addBlock(s, {24 * dx, 2 * dx, 15 * dx}, 3, 3, 3);
  return s;
}

vtkSmartPointer<vtkPolyData> piece(const FrameDroplets& s) {
  const int rank = gController->GetLocalProcessId();
  return makeFrame(s, true, [&](std::size_t i) {
    if (i < s.size()) return (s.point(i)[0] < 0.0) == (rank == 0);
    return static_cast<int>(i % 2) == rank;
  });
}

void expectSameValue(double serial, double parallel, const std::string& what) {
  if (std::isnan(serial)) {
    EXPECT_TRUE(std::isnan(parallel)) << what;
    return;
  }
  EXPECT_NEAR(parallel, serial, 1e-9 * std::max(1.0, std::abs(serial)) + 1e-18) << what;
}

TEST(SplatFiltersMpi, PiecesReallyAreSplit) {
  const FrameDroplets s = splat3D();
  const vtkIdType mine = piece(s)->GetNumberOfPoints(), whole = makeFrame(s)->GetNumberOfPoints();
  EXPECT_GT(mine, whole / 4);
  EXPECT_LT(mine, 3 * whole / 4);
}

TEST(SplatFiltersMpi, MetricsEqualTheSerialOnes) {
  const FrameDroplets s = splat3D();
  vtkNew<vtkSplatMetrics> serial;
  serial->SetController(nullptr);
  serial->SetInputData(makeFrame(s));
  serial->Update();
  vtkNew<vtkSplatMetrics> parallel;
  parallel->SetController(gController);
  parallel->SetInputData(piece(s));
  parallel->Update();
  vtkTable* a = serial->GetOutput();
  vtkTable* b = parallel->GetOutput();
  ASSERT_EQ(a->GetNumberOfColumns(), b->GetNumberOfColumns());
  if (gController->GetLocalProcessId() != 0) {  // the row lives on rank 0 only
    EXPECT_EQ(b->GetNumberOfRows(), 0);
    return;
  }
  ASSERT_EQ(b->GetNumberOfRows(), 1);
  for (vtkIdType c = 0; c < a->GetNumberOfColumns(); ++c) {
    const std::string name = a->GetColumnName(c);
    expectSameValue(cell(a, name), cell(b, name), name);
  }
  // The answers are also the right ones, not just equal.
  EXPECT_NEAR(cell(b, "AspectRatio"), 14.0 / 11.0, 0.03 * 14.0 / 11.0);
  EXPECT_EQ(cell(b, "Fragments"), 1.0);
  EXPECT_NEAR(cell(b, "FrontHeightMean"), 1.0 * dx, 0.5 * dx);
}

TEST(SplatFiltersMpi, FragmentsEqualTheSerialOnes) {
  const FrameDroplets s = splat3D();
  vtkNew<vtkSplatFragments> serial;
  serial->SetController(nullptr);
  serial->SetInputData(makeFrame(s));
  serial->Update();
  vtkNew<vtkSplatFragments> parallel;
  parallel->SetController(gController);
  parallel->SetInputData(piece(s));
  parallel->Update();
  vtkTable* a = vtkTable::SafeDownCast(serial->GetOutputDataObject(1));
  vtkTable* b = vtkTable::SafeDownCast(parallel->GetOutputDataObject(1));
  if (gController->GetLocalProcessId() == 0) {
    for (const char* name :
         {"Fragments", "EjectedMassFraction", "SauterMeanDiameter", "Splashed", "MainSplatParticles"})
      expectSameValue(cell(a, name), cell(b, name), name);
  } else {
    EXPECT_EQ(b->GetNumberOfRows(), 0);
  }
  // Global count of ejecta particles over the ranks' outputs equals the serial count.
  auto ejectaOf = [](vtkPolyData* p) {
    vtkDataArray* role = p->GetPointData()->GetArray("FragmentRole");
    double n = 0;
    for (vtkIdType i = 0; i < role->GetNumberOfTuples(); ++i) n += role->GetTuple1(i) == 1 ? 1 : 0;
    return n;
  };
  double local = ejectaOf(parallel->GetOutput()), global = 0;
  gController->AllReduce(&local, &global, 1, vtkCommunicator::SUM_OP);
  EXPECT_EQ(global, ejectaOf(serial->GetOutput()));
  EXPECT_EQ(global, 27.0);
}

TEST(SplatFiltersMpi, PhaseFrontAndSectionEqualTheSerialOnes) {
  const FrameDroplets s = splat3D();
  vtkNew<vtkSplatPhaseFront> serial;
  serial->SetController(nullptr);
  serial->SetInputData(makeFrame(s));
  serial->Update();
  vtkNew<vtkSplatPhaseFront> parallel;
  parallel->SetController(gController);
  parallel->SetInputData(piece(s));
  parallel->Update();
  for (const char* name : {"FrontHeightMin", "FrontHeightMean", "FrontHeightMax"})
    expectSameValue(field(serial->GetOutput()->GetFieldData(), name),
                    field(parallel->GetOutput()->GetFieldData(), name), name);
  if (gController->GetLocalProcessId() == 0)
    EXPECT_EQ(parallel->GetOutput()->GetNumberOfPoints(), serial->GetOutput()->GetNumberOfPoints());
  else
    EXPECT_EQ(parallel->GetOutput()->GetNumberOfPoints(), 0);

  vtkNew<vtkSplatCrossSection> sectionSerial;
  sectionSerial->SetController(nullptr);
  sectionSerial->SetInputData(makeFrame(s));
  sectionSerial->Update();
  vtkNew<vtkSplatCrossSection> sectionParallel;
  sectionParallel->SetController(gController);
  sectionParallel->SetInputData(piece(s));
  sectionParallel->Update();
  double slab = sectionParallel->GetOutput()->GetNumberOfPoints(), slabs = 0;
  gController->AllReduce(&slab, &slabs, 1, vtkCommunicator::SUM_OP);
  EXPECT_EQ(slabs, sectionSerial->GetOutput()->GetNumberOfPoints());
  if (gController->GetLocalProcessId() == 0) {
    auto* a = vtkPolyData::SafeDownCast(sectionSerial->GetOutputDataObject(1));
    auto* b = vtkPolyData::SafeDownCast(sectionParallel->GetOutputDataObject(1));
    ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
    for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
      expectSameValue(a->GetPointData()->GetArray("Thickness")->GetTuple1(i),
                      b->GetPointData()->GetArray("Thickness")->GetTuple1(i), "Thickness");
  }
}

}  // namespace

int main(int argc, char** argv) {
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv);
  vtkMultiProcessController::SetGlobalController(controller);
  gController = controller;
  ::testing::InitGoogleTest(&argc, argv);
  int failed = RUN_ALL_TESTS() != 0 ? 1 : 0;
  if (controller->GetNumberOfProcesses() != 2) {
    std::cerr << "run this test with mpirun -np 2 (got " << controller->GetNumberOfProcesses() << ")\n";
    failed = 1;
  }
  int any = 0;
  controller->AllReduce(&failed, &any, 1, vtkCommunicator::MAX_OP);
  vtkMultiProcessController::SetGlobalController(nullptr);
  controller->Finalize();
  return any;
}
