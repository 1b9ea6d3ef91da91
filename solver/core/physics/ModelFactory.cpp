#include "physics/ModelFactory.h"

#include "common/Error.h"
#include "kernel/CubicSpline.h"
#include "kernel/WendlandC2.h"
#include "kernel/WendlandC4.h"

namespace splat {

template <int D, class K>
std::vector<std::unique_ptr<PhysicsModel<D, K>>> makeModels(const Case& c) {
  std::vector<std::unique_ptr<PhysicsModel<D, K>>> models;
  // Heat, phase and surface tension arrive with the thermal engineer's models (issue 4): until a
  // family is implemented here, selecting it is an error rather than a silent no-op.
  const std::string file = c.source_file;
  if (c.physics.heat != HeatModel::None)
    throw CaseError(file, 0, "physics.heat",
                    "heat transfer is not implemented in this build yet; set physics.heat = \"none\"");
  if (c.physics.phase != PhaseModelType::None)
    throw CaseError(file, 0, "physics.phase",
                    "phase change is not implemented in this build yet; set physics.phase = \"none\"");
  if (c.physics.surface_tension != SurfaceTensionModel::None)
    throw CaseError(file, 0, "physics.surface_tension",
                    "surface tension is not implemented in this build yet; set physics.surface_tension = \"none\"");
  return models;
}

#define SPLAT_INSTANTIATE_MODELS(D, K) \
  template std::vector<std::unique_ptr<PhysicsModel<D, K<D>>>> makeModels<D, K<D>>(const Case&);
SPLAT_INSTANTIATE_MODELS(2, CubicSpline)
SPLAT_INSTANTIATE_MODELS(3, CubicSpline)
SPLAT_INSTANTIATE_MODELS(2, WendlandC2)
SPLAT_INSTANTIATE_MODELS(3, WendlandC2)
SPLAT_INSTANTIATE_MODELS(2, WendlandC4)
SPLAT_INSTANTIATE_MODELS(3, WendlandC4)
#undef SPLAT_INSTANTIATE_MODELS

}  // namespace splat
