// Typed kernel tests over all kernels and both dimensions.
#include <gtest/gtest.h>

#include <cmath>

#include "kernel/CubicSpline.h"
#include "kernel/WendlandC2.h"
#include "kernel/WendlandC4.h"
#include "particles/ParticleSet.h"

namespace splat {
namespace {

template <class K>
class KernelTest : public ::testing::Test {};

using Kernels = ::testing::Types<CubicSpline<2>, CubicSpline<3>, WendlandC2<2>, WendlandC2<3>, WendlandC4<2>,
                                 WendlandC4<3>>;
TYPED_TEST_SUITE(KernelTest, Kernels);

/// Calls f(offset) for the square lattice points within `reach` lattice steps of the origin.
template <int D, class F>
void forLattice(double dx, int reach, F&& f) {
  if constexpr (D == 2) {
    for (int j = -reach; j <= reach; ++j)
      for (int i = -reach; i <= reach; ++i) f(VecD<2>(i * dx, j * dx));
  } else {
    for (int k = -reach; k <= reach; ++k)
      for (int j = -reach; j <= reach; ++j)
        for (int i = -reach; i <= reach; ++i) f(VecD<3>(i * dx, j * dx, k * dx));
  }
}

TYPED_TEST(KernelTest, NormalisedOverSpace) {
  // Radial quadrature of W: integral 2 pi r W dr (2D) or 4 pi r^2 W dr (3D) must be 1.
  constexpr int D = TypeParam::dimension;
  const double h = 0.7;
  TypeParam k(h);
  const int n = 200000;
  const double dr = k.support() / n;
  double s = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * dr;
    s += (D == 2 ? 2 * kPi * r : 4 * kPi * r * r) * k.W(r) * dr;
  }
  EXPECT_NEAR(s, 1.0, 1e-6);
}

TYPED_TEST(KernelTest, PartitionOfUnityOnLattice) {
  // sum_j V W(x_i - x_j) on a square lattice: close to 1 for h/dx = 1.3 (h/dx = 1.0 for the study is
  // coarser, see docs/numerics.md), and the zeroth moment gets better as h/dx grows.
  constexpr int D = TypeParam::dimension;
  const double dx = 0.1;
  for (double ratio : {1.3, 2.0}) {
    TypeParam k(ratio * dx);
    double s = 0.0;
    forLattice<D>(dx, 8, [&](const VecD<D>& x) { s += std::pow(dx, D) * k.W(x.norm()); });
    EXPECT_NEAR(s, 1.0, ratio < 1.5 ? 0.02 : 0.002) << "h/dx = " << ratio;
  }
}

TYPED_TEST(KernelTest, GradientSumVanishesOnLattice) {
  constexpr int D = TypeParam::dimension;
  const double dx = 0.1;
  TypeParam k(1.3 * dx);
  const VecD<D> xi = VecD<D>::Constant(0.37 * dx);  // off-lattice point: no symmetric cancellation
  VecD<D> g = VecD<D>::Zero(), gx = VecD<D>::Zero();
  double scale = 0.0;
  forLattice<D>(dx, 8, [&](const VecD<D>& xj) {
    const VecD<D> d = xi - xj;
    const VecD<D> grad = k.gradFactor(d.norm()) * d;
    g += std::pow(dx, D) * grad;
    scale += std::pow(dx, D) * grad.norm();
  });
  (void)gx;
  EXPECT_LT(g.norm(), 0.02 * scale);
  // On a lattice site the sum cancels exactly by symmetry.
  VecD<D> g0 = VecD<D>::Zero();
  forLattice<D>(dx, 8, [&](const VecD<D>& xj) {
    const VecD<D> d = -xj;
    if (d.norm() > 0) g0 += k.gradFactor(d.norm()) * d;
  });
  EXPECT_LT(g0.norm(), 1e-9 * scale / std::pow(dx, D));
}

TYPED_TEST(KernelTest, SymmetricAndCompact) {
  constexpr int D = TypeParam::dimension;
  TypeParam k(0.5);
  VecD<D> d = VecD<D>::LinSpaced(0.1, 0.35);
  const VecD<D> gij = k.gradFactor(d.norm()) * d;
  const VecD<D> gji = k.gradFactor((-d).norm()) * (-d);
  EXPECT_DOUBLE_EQ(k.W(d.norm()), k.W((-d).norm()));
  EXPECT_NEAR((gij + gji).norm(), 0.0, 1e-14);
  EXPECT_GT(k.W(0.0), 0.0);
  EXPECT_GT(k.W(k.support() * 0.999), 0.0);
  EXPECT_EQ(k.W(k.support()), 0.0);
  EXPECT_EQ(k.W(k.support() * 1.5), 0.0);
  EXPECT_EQ(k.gradFactor(k.support() * 1.01), 0.0);
  EXPECT_NEAR(k.W(k.support() * (1 - 1e-6)), 0.0, 1e-12 * k.W(0.0));
  // Monotone decreasing: gradFactor < 0 inside the support.
  for (double q = 0.05; q < 2.0; q += 0.05) EXPECT_LT(k.gradFactor(q * 0.5), 0.0) << q;
}

TYPED_TEST(KernelTest, DerivativeMatchesFiniteDifference) {
  TypeParam k(0.4);
  for (double q = 0.05; q < 1.99; q += 0.07) {
    const double r = q * k.h();
    const double e = 1e-6 * k.h();
    const double fd = (k.W(r + e) - k.W(r - e)) / (2 * e);
    EXPECT_NEAR(k.gradFactor(r) * r, fd, 1e-6 * std::abs(k.W(0.0)) / k.h()) << "q = " << q;
  }
}

}  // namespace
}  // namespace splat
