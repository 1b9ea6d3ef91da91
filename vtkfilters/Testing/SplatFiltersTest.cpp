// The vtkSplat* filters on synthetic frames with known answers (2D and 3D).
#include <gtest/gtest.h>

#include <cmath>

#include "FilterTestUtilities.h"
#include "SyntheticFrame.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkSplatCrossSection.h"
#include "vtkSplatFragments.h"
#include "vtkSplatMetrics.h"
#include "vtkSplatPhaseFront.h"

namespace {

using namespace splat::testing;
using splat::metrics::FrameDroplets;

constexpr double dx = 1e-6;

// A disk splat of radius 15 dx, 3 layers, plus a detached 3x3x3 cluster above its rim.
FrameDroplets diskWithFragment(std::size_t* fragmentParticles = nullptr) {
  FrameDroplets s;
  s.info = frameInfo(3, dx, 20 * dx);
  addEllipse(s, 15 * dx, 15 * dx, 0.0, 3);
  const std::size_t before = s.size();
  addBlock(s, {25 * dx, 0.0, 20 * dx}, 3, 3, 3);
  if (fragmentParticles) *fragmentParticles = s.size() - before;
  return s;
}

TEST(SplatMetrics, DiskWithFragment3D) {
  std::size_t nf = 0;
  const FrameDroplets s = diskWithFragment(&nf);
  vtkNew<vtkSplatMetrics> f;
  f->SetController(nullptr);
  f->SetInputData(makeFrame(s));
  f->Update();
  vtkTable* t = f->GetOutput();
  ASSERT_EQ(t->GetNumberOfRows(), 1);
  EXPECT_NEAR(cell(t, "FlatteningRatio"), 1.5, 0.02 * 1.5);
  EXPECT_NEAR(cell(t, "EffectiveDiameter"), 30 * dx, 0.02 * 30 * dx);
  EXPECT_NEAR(cell(t, "AspectRatio"), 1.0, 0.02);
  EXPECT_EQ(cell(t, "Fragments"), 1.0);
  EXPECT_NEAR(cell(t, "EjectedMassFraction"), double(nf) / double(s.size()), 1e-12);
  EXPECT_EQ(cell(t, "Splashed"), 1.0);  // 27 of ~2150 particles: 1.3 % > 1 %
  EXPECT_NEAR(cell(t, "MaxThickness"), 3 * dx, 1e-12);
  EXPECT_EQ(cell(t, "LiquidMassFraction"), 1.0);
  EXPECT_TRUE(std::isnan(cell(t, "FrontHeightMean")));  // all liquid: no front
  EXPECT_EQ(cell(t, "MainSplatParticles"), double(s.size() - nf));
  EXPECT_NEAR(cell(t, "CentroidX"), 0.0, 1e-12);
}

TEST(SplatMetrics, StripIn2DHasItsLengthAsDiameter) {
  FrameDroplets s;
  s.info = frameInfo(2, dx, 20 * dx);
  addBlock(s, {-15 * dx, 0.0, 0.5 * dx}, 40, 1, 4);
  vtkNew<vtkSplatMetrics> f;
  f->SetController(nullptr);
  f->SetInputData(makeFrame(s));
  f->Update();
  vtkTable* t = f->GetOutput();
  EXPECT_NEAR(cell(t, "EffectiveDiameter"), 40 * dx, 1e-12);
  EXPECT_NEAR(cell(t, "FlatteningRatio"), 2.0, 1e-9);
  EXPECT_TRUE(std::isnan(cell(t, "AspectRatio")));
  EXPECT_EQ(cell(t, "Fragments"), 0.0);
  EXPECT_NEAR(cell(t, "MaxThickness"), 4 * dx, 1e-12);
}

TEST(SplatFragments, OneFragmentAndTheVerdictFlipsAtTheThreshold) {
  std::size_t nf = 0;
  const FrameDroplets s = diskWithFragment(&nf);
  const double fraction = double(nf) / double(s.size());
  vtkNew<vtkSplatFragments> f;
  f->SetController(nullptr);
  f->SetInputData(makeFrame(s));
  f->SetSplashThreshold(0.99 * fraction);
  f->Update();
  vtkTable* t = vtkTable::SafeDownCast(f->GetOutputDataObject(1));
  EXPECT_EQ(cell(t, "Fragments"), 1.0);
  EXPECT_NEAR(cell(t, "EjectedMassFraction"), fraction, 1e-12);
  EXPECT_EQ(cell(t, "Splashed"), 1.0);
  EXPECT_EQ(cell(t, "Clusters"), 2.0);
  f->SetSplashThreshold(1.01 * fraction);
  f->Update();
  t = vtkTable::SafeDownCast(f->GetOutputDataObject(1));
  EXPECT_EQ(cell(t, "Splashed"), 0.0);

  vtkPolyData* out = f->GetOutput();
  auto* role = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("FragmentRole"));
  ASSERT_NE(role, nullptr);
  int counts[4] = {0, 0, 0, 0};  // substrate, main, ejecta, debris
  for (vtkIdType i = 0; i < role->GetNumberOfTuples(); ++i) ++counts[role->GetValue(i) + 1];
  EXPECT_EQ(counts[1], int(s.size() - nf));
  EXPECT_EQ(counts[2], int(nf));
  EXPECT_EQ(counts[3], 0);
  EXPECT_GT(counts[0], 0);  // the substrate layer is labelled, not clustered
}

// Solid slab (6 layers) under a liquid slab (6 layers): the front is the plane z = 6 dx.
FrameDroplets solidUnderLiquid(int dimension) {
  FrameDroplets s;
  s.info = frameInfo(dimension, dx, 20 * dx);
  const int ny = dimension == 2 ? 1 : 16;
  addBlock(s, {0.0, 0.0, 0.5 * dx}, 24, ny, 6, 0.0, 0);
  addBlock(s, {0.0, 0.0, 6.5 * dx}, 24, ny, 6, 1.0, 2);
  return s;
}

class PhaseFront : public ::testing::TestWithParam<int> {};

TEST_P(PhaseFront, SolidSlabUnderLiquidSlabGivesTheInterface) {
  const int dimension = GetParam();
  vtkNew<vtkSplatPhaseFront> f;
  f->SetController(nullptr);
  f->SetInputData(makeFrame(solidUnderLiquid(dimension)));
  f->Update();
  vtkPolyData* front = f->GetOutput();
  ASSERT_GT(front->GetNumberOfPoints(), 10);
  if (dimension == 2)
    EXPECT_GT(front->GetNumberOfLines(), 0);
  else
    EXPECT_GT(front->GetNumberOfPolys(), 0);
  vtkFieldData* fd = front->GetFieldData();
  EXPECT_NEAR(field(fd, "FrontHeightMean"), 6 * dx, 0.5 * dx);
  EXPECT_NEAR(field(fd, "FrontHeightMin"), 6 * dx, 0.5 * dx);
  EXPECT_NEAR(field(fd, "FrontHeightMax"), 6 * dx, 0.5 * dx);
  // The front spans the slab, not just a corner of it.
  double b[6];
  front->GetBounds(b);
  EXPECT_GT(b[1] - b[0], 18 * dx);

  vtkNew<vtkSplatMetrics> m;  // the metrics table carries the same front height
  m->SetController(nullptr);
  m->SetInputData(makeFrame(solidUnderLiquid(dimension)));
  m->Update();
  EXPECT_NEAR(cell(m->GetOutput(), "FrontHeightMean"), field(fd, "FrontHeightMean"), 1e-12);
  EXPECT_NEAR(cell(m->GetOutput(), "SolidMassFraction"), 0.5, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Dimensions, PhaseFront, ::testing::Values(2, 3));

TEST(SplatCrossSection, SphericalCapProfileWithinOneSpacing) {
  const double R = 20 * dx, z0 = 8 * dx;
  FrameDroplets s;
  s.info = frameInfo(3, dx, 20 * dx);
  addSphericalCap(s, R, z0);
  for (int mode : {vtkSplatCrossSection::SECTION_XX, vtkSplatCrossSection::SECTION_YY}) {
    vtkNew<vtkSplatCrossSection> f;
    f->SetController(nullptr);
    f->SetSectionMode(mode);
    f->SetInputData(makeFrame(s));
    f->Update();
    vtkPolyData* profile = vtkPolyData::SafeDownCast(f->GetOutputDataObject(1));
    vtkDataArray* pos = profile->GetPointData()->GetArray("Position");
    vtkDataArray* thick = profile->GetPointData()->GetArray("Thickness");
    ASSERT_NE(pos, nullptr);
    ASSERT_GT(profile->GetNumberOfPoints(), 30);
    EXPECT_EQ(profile->GetNumberOfLines(), 1);
    const double foot = std::sqrt(R * R - z0 * z0);
    for (vtkIdType i = 0; i < profile->GetNumberOfPoints(); ++i) {
      const double x = pos->GetTuple1(i);
      if (std::abs(x) > 0.9 * foot) continue;
      EXPECT_NEAR(thick->GetTuple1(i), std::sqrt(R * R - x * x) - z0, dx) << "mode " << mode << " s " << x;
    }
    // Output 0: a slab one smoothing length wide around y = 0 (X-X') or x = 0 (Y-Y').
    vtkPolyData* slab = f->GetOutput();
    ASSERT_GT(slab->GetNumberOfPoints(), 0);
    const int across = mode == vtkSplatCrossSection::SECTION_XX ? 1 : 0;
    for (vtkIdType i = 0; i < slab->GetNumberOfPoints(); ++i)
      EXPECT_LE(std::abs(slab->GetPoint(i)[across]), 0.65 * dx + 1e-12);
  }
}

TEST(SplatMetrics, MissingArrayIsAnError) {
  const FrameDroplets s = diskWithFragment();
  vtkSmartPointer<vtkPolyData> frame = makeFrame(s);
  frame->GetPointData()->RemoveArray("Mass");
  vtkNew<vtkSplatMetrics> f;
  f->SetController(nullptr);
  f->SetInputData(frame);
  f->GlobalWarningDisplayOff();
  f->Update();
  EXPECT_EQ(f->GetOutput()->GetNumberOfRows(), 0);
}

}  // namespace
