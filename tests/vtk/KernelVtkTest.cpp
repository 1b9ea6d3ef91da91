// The core's kernels against VTK's SPH kernels of the same family (FiltersPoints, used by
// vtkSPHInterpolator in the filters): cubic B-spline vs vtkSPHCubicKernel and Wendland C2 vs
// vtkWendlandQuinticKernel (VTK's name for the (1 - q/2)^4 (1 + 2q) Wendland function), in 2D and
// 3D: W = NormFactor F(r/h) and dW/dr = NormFactor F'(r/h) / h to round-off, with h = SpatialStep.
#include <gtest/gtest.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSPHCubicKernel.h>
#include <vtkStaticPointLocator.h>
#include <vtkWendlandQuinticKernel.h>

#include <cmath>
#include <cstdio>

#include "kernel/CubicSpline.h"
#include "kernel/WendlandC2.h"

namespace splat {
namespace {

template <class Ours, class Vtk>
void compare(int dim, const char* name) {
  const double h = 1.7e-6;
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(0, 0, 0);
  pts->InsertNextPoint(h, 0, 0);
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  vtkNew<vtkStaticPointLocator> loc;
  loc->SetDataSet(pd);
  loc->BuildLocator();
  vtkNew<Vtk> vk;
  vk->SetSpatialStep(h);
  vk->SetDimension(dim);
  vk->Initialize(loc, pd, pd->GetPointData());
  const Ours ours(h);
  EXPECT_DOUBLE_EQ(ours.support(), vk->GetCutoffFactor() * h) << name;
  double worst_w = 0.0, worst_g = 0.0;
  for (int k = 0; k <= 400; ++k) {
    const double q = 2.2 * k / 400.0, r = q * h;
    const double w_vtk = vk->GetNormFactor() * vk->ComputeFunctionWeight(q);
    const double dw_vtk = vk->GetNormFactor() * vk->ComputeDerivWeight(q) / h;
    const double scale_w = ours.W(0.0), scale_g = std::abs(ours.gradFactor(0.5 * h)) * h;
    worst_w = std::max(worst_w, std::abs(ours.W(r) - w_vtk) / scale_w);
    if (k > 0) worst_g = std::max(worst_g, std::abs(ours.gradFactor(r) * r - dw_vtk) / scale_g);
  }
  std::printf("%s %dD: max |W - W_vtk| / W(0) = %.1e, max |dW/dr - VTK| / scale = %.1e (NormFactor %.6e)\n",
              name, dim, worst_w, worst_g, vk->GetNormFactor());
  EXPECT_LT(worst_w, 1e-12) << name << " " << dim << "D";
  EXPECT_LT(worst_g, 1e-12) << name << " " << dim << "D";
}

TEST(KernelVtk, CubicSplineMatchesVtkSPHCubicKernel) {
  compare<CubicSpline<2>, vtkSPHCubicKernel>(2, "cubic_spline");
  compare<CubicSpline<3>, vtkSPHCubicKernel>(3, "cubic_spline");
}

TEST(KernelVtk, WendlandC2MatchesVtkWendlandQuinticKernel) {
  compare<WendlandC2<2>, vtkWendlandQuinticKernel>(2, "wendland_c2");
  compare<WendlandC2<3>, vtkWendlandQuinticKernel>(3, "wendland_c2");
}

}  // namespace
}  // namespace splat
