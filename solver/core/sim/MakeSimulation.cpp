// makeSimulation(): dispatch on the case's dimension and kernel to SphSolver<D, K>.
#include <cmath>

#include "common/Error.h"
#include "kernel/CubicSpline.h"
#include "kernel/WendlandC2.h"
#include "kernel/WendlandC4.h"
#include "sim/SphSolver.h"

namespace splat {

namespace {
template <int D>
std::unique_ptr<Simulation> makeForDimension(const Case& c) {
  switch (c.numerics.kernel) {
    case KernelType::CubicSpline:
      return std::make_unique<SphSolver<D, CubicSpline<D>>>(c);
    case KernelType::WendlandC2:
      return std::make_unique<SphSolver<D, WendlandC2<D>>>(c);
    case KernelType::WendlandC4:
      return std::make_unique<SphSolver<D, WendlandC4<D>>>(c);
  }
  throw CaseError(c.source_file, 0, "numerics.kernel", "unknown kernel");
}
}  // namespace

std::unique_ptr<Simulation> makeSimulation(const Case& c) {
  if (c.dimension == 2) return makeForDimension<2>(c);
  if (c.dimension == 3) return makeForDimension<3>(c);
  throw CaseError(c.source_file, 0, "dimension", "must be 2 or 3, got " + std::to_string(c.dimension));
}

double resolveSoundSpeed(const Case& c, double max_initial_speed, double fluid_height) {
  if (c.numerics.sound_speed > 0) return c.numerics.sound_speed;
  const auto& g = c.physics.gravity;
  const double gmag = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  const double vmax = std::max(max_initial_speed, std::sqrt(2.0 * gmag * fluid_height));
  if (!(vmax > 0))
    throw CaseError(c.source_file, 0, "numerics.sound_speed",
                    "the scene has no speed scale (no initial speed, no gravity): set c0 explicitly");
  return 10.0 * vmax;
}

}  // namespace splat
