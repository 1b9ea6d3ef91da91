// Instantiates the 2D solvers (one per kernel).
#include "kernel/CubicSpline.h"
#include "kernel/WendlandC2.h"
#include "kernel/WendlandC4.h"
#include "sim/SphSolverImpl.h"
#include "sim/SphSolverOutputImpl.h"

namespace splat {
template class SphSolver<2, CubicSpline<2>>;
template class SphSolver<2, WendlandC2<2>>;
template class SphSolver<2, WendlandC4<2>>;
}  // namespace splat
