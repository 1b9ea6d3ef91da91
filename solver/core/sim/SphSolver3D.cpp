// Instantiates the 3D solvers (one per kernel).
#include "kernel/CubicSpline.h"
#include "kernel/WendlandC2.h"
#include "kernel/WendlandC4.h"
#include "sim/SphSolverImpl.h"
#include "sim/SphSolverOutputImpl.h"

namespace splat {
template class SphSolver<3, CubicSpline<3>>;
template class SphSolver<3, WendlandC2<3>>;
template class SphSolver<3, WendlandC4<3>>;
}  // namespace splat
