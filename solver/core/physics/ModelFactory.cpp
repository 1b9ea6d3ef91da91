#include "physics/ModelFactory.h"

#include "common/Error.h"
#include "kernel/CubicSpline.h"
#include "kernel/WendlandC2.h"
#include "kernel/WendlandC4.h"
#include "physics/heat/EnergyEquation.h"
#include "physics/hydro/ParticleShifting.h"
#include "physics/hydro/TransportVelocity.h"
#include "physics/phase/EnthalpyPhase.h"
#include "physics/phase/FrozenSkin.h"
#include "physics/surface/ContinuumSurfaceForce.h"
#include "physics/surface/LennardJones.h"
#include "physics/surface/PairwiseCosine.h"

namespace splat {

template <int D, class K>
std::vector<std::unique_ptr<PhysicsModel<D, K>>> makeModels(const Case& c) {
  std::vector<std::unique_ptr<PhysicsModel<D, K>>> models;
  // Order = call order within each stage: particle shifting (its surface indicator in beforeForces,
  // before the momentum equation reads it; the shift in afterDrift), the phase rule (freezing, mushy
  // viscosity in beforeForces), surface tension (addForces), the energy equation (its rates in afterForces,
  // after every force), the frozen skin (after the energy kick).
  if (c.numerics.shifting == ShiftingModel::DeltaPlus)
    models.push_back(std::make_unique<ParticleShifting<D, K>>(c));
  if (c.numerics.shifting == ShiftingModel::TransportVelocity)
    models.push_back(std::make_unique<TransportVelocity<D, K>>(c));
  if (c.physics.phase == PhaseModelType::Enthalpy) models.push_back(std::make_unique<EnthalpyPhase<D, K>>(c));
  if (c.physics.surface_tension == SurfaceTensionModel::PairwiseCosine)
    models.push_back(std::make_unique<PairwiseCosine<D, K>>(c));
  if (c.physics.surface_tension == SurfaceTensionModel::LennardJones)
    models.push_back(std::make_unique<LennardJones<D, K>>(c));
  if (c.physics.surface_tension == SurfaceTensionModel::Csf)
    models.push_back(std::make_unique<ContinuumSurfaceForce<D, K>>(c));
  if (c.physics.heat != HeatModel::None) models.push_back(std::make_unique<EnergyEquation<D, K>>(c));
  // The frozen skin banks what the energy kick took below the liquidus: after the energy equation.
  if (c.physics.contact_freezing == ContactFreezing::Skin)
    models.push_back(std::make_unique<FrozenSkin<D, K>>(c));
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
