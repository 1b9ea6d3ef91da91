#include "CaseWarnings.h"

#include <cmath>

#include "common/NumberText.h"

namespace splat {

std::vector<CaseWarning> caseWarnings(const Case& c, const RunEstimate& e) {
  std::vector<CaseWarning> w;
  // A fixed dt is not checked against the CFL, viscous and force limits while running: past them the
  // explicit scheme blows up within a few steps (the stability guard then stops the run).
  if (c.time.mode == TimeStepMode::Fixed && e.stable_dt > 0 && c.time.dt > e.stable_dt * (1.0 + 1e-9))
    w.push_back({"time.dt", numberText(c.time.dt, 3) + " s is " + numberText(c.time.dt / e.stable_dt, 3) +
                                "x the stable limit " + numberText(e.stable_dt, 3) + " s (" + e.stable_limit +
                                " limit at the initial state): the run will go unstable; use time.dt <= " +
                                numberText(e.stable_dt, 3) + " s or time.mode = \"adaptive\""});
  // The continuity tension limit floors rho at the EOS inverse of -p_cav; the Tait EOS gives no tension
  // beyond B = rho0 c0^2/gamma, so a limit set for a faster c0 (the reference case's 2e7 Pa is for
  // 800 m/s) floors nothing: a slow droplet's splat at rest then went unstable at 65 us (V = 10 m/s).
  if (c.numerics.density == DensityModel::Continuity && c.numerics.cavitation_pressure > 0 &&
      e.sound_speed > 0) {
    const double B = c.material.density * e.sound_speed * e.sound_speed / c.numerics.eos_gamma;
    if (c.numerics.cavitation_pressure >= B)
      w.push_back({"numerics.cavitation_pressure",
                   numberText(c.numerics.cavitation_pressure, 3) +
                       " Pa is beyond the largest tension of the Tait EOS at c0 = " +
                       numberText(e.sound_speed, 3) + " m/s (rho0 c0^2/gamma = " + numberText(B, 3) +
                       " Pa), so it limits nothing: scale it with c0^2 (the same density floor needs " +
                       numberText(c.numerics.cavitation_pressure * std::pow(e.sound_speed / 800.0, 2), 3) +
                       " Pa if it was set for 800 m/s) or set numerics.sound_speed"});
  }
  if (c.droplet.enabled) {
    const double across = c.droplet.diameter / c.numerics.spacing;
    if (across < kCoarseDropletSpacings)
      w.push_back({"numerics.spacing",
                   "the droplet is only " + numberText(across, 3) + " spacings across" +
                       (c.fluid_boxes.empty() ? " (" + std::to_string(e.fluid_particles) + " particles)"
                                              : std::string()) +
                       ": too coarse for spread, splash and freezing "
                       "(about 20 are needed); lower numerics.spacing"});
  }
  // Frames that fill a disk are allowed (output.max_frames refuses only a mistyped interval) but said.
  const double frames = std::ceil(c.time.end / c.time.output_interval - 1e-9) + 1;
  const double bytes = frames * e.frame_bytes;
  if (bytes > kLargeOutputBytes)
    w.push_back({"time.output_interval", numberText(frames, 6) + " frames may take " +
                                             numberText(bytes / (1024.0 * 1024.0 * 1024.0), 3) +
                                             " GiB (before compression): a larger interval writes fewer"});
  return w;
}

}  // namespace splat
