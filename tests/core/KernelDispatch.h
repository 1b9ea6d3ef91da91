#pragma once
// Runs a test body templated on the kernel type with the kernel the case names (numerics.kernel),
// for scenes built by hand through SphSolver<D, K> (sim/MakeSimulation.cpp does the same for cases).
#include <stdexcept>

#include "case/Case.h"
#include "kernel/CubicSpline.h"
#include "kernel/WendlandC2.h"
#include "kernel/WendlandC4.h"

namespace splat::testing {

/// Calls body(K{h}) with the kernel of the case at its smoothing length; returns what body returns.
template <int D, class Body>
auto withCaseKernel(const Case& c, Body&& body) {
  const double h = c.smoothingLength();
  switch (c.numerics.kernel) {
    case KernelType::CubicSpline:
      return body(CubicSpline<D>(h));
    case KernelType::WendlandC2:
      return body(WendlandC2<D>(h));
    case KernelType::WendlandC4:
      return body(WendlandC4<D>(h));
  }
  throw std::invalid_argument("withCaseKernel: unknown kernel");
}

}  // namespace splat::testing
