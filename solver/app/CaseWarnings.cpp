#include "CaseWarnings.h"

#include <sstream>

namespace splat {

namespace {

std::string number(double v) {
  std::ostringstream o;
  o.precision(3);
  o << v;
  return o.str();
}

}  // namespace

std::vector<CaseWarning> caseWarnings(const Case& c, const RunEstimate& e) {
  std::vector<CaseWarning> w;
  // A fixed dt is not checked against the CFL, viscous and force limits while running: past them the
  // explicit scheme blows up within a few steps (the stability guard then stops the run).
  if (c.time.mode == TimeStepMode::Fixed && e.stable_dt > 0 && c.time.dt > e.stable_dt * (1.0 + 1e-9))
    w.push_back({"time.dt", number(c.time.dt) + " s is " + number(c.time.dt / e.stable_dt) +
                                "x the stable limit " + number(e.stable_dt) + " s (" + e.stable_limit +
                                " limit at the initial state): the run will go unstable; use time.dt <= " +
                                number(e.stable_dt) + " s or time.mode = \"adaptive\""});
  if (c.droplet.enabled) {
    const double across = c.droplet.diameter / c.numerics.spacing;
    if (across < kCoarseDropletSpacings)
      w.push_back({"numerics.spacing",
                   "the droplet is only " + number(across) + " spacings across" +
                       (c.fluid_boxes.empty() ? " (" + std::to_string(e.fluid_particles) + " particles)"
                                              : std::string()) +
                       ": too coarse for spread, splash and freezing "
                       "(about 20 are needed); lower numerics.spacing"});
  }
  return w;
}

}  // namespace splat
