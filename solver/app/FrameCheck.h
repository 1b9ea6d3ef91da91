#pragma once
// The last check before a frame goes to disk: a frame holding a non-finite or absurd value is never
// written (the run stops as unstable and the previous frame stays the last one). The stepper's
// StabilityGuard checks each step before the neighbour search; a step that blows up and lands on an
// output time would otherwise be written before the next step sees it.
#include "output/Frame.h"

namespace splat {

/// Throws InstabilityError naming the frame's step, the particle's Id and the array when a point or a
/// point-data value is not finite, a fluid particle (Kind 0) is faster than max_speed, or a density or
/// temperature is not positive.
void checkFrame(const Frame& frame, double max_speed);

}  // namespace splat
