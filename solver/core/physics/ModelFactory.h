#pragma once
// The single registration point of the optional physics families: heat (physics.heat), phase
// change (physics.phase) and surface tension (physics.surface_tension). makeModels() returns the
// models a case selects, in the order the stepper calls them; a family the case switches off
// contributes nothing.
#include <memory>
#include <vector>

#include "case/Case.h"
#include "physics/PhysicsModel.h"

namespace splat {

template <int D, class K>
std::vector<std::unique_ptr<PhysicsModel<D, K>>> makeModels(const Case& c);

}  // namespace splat
