#pragma once
// Blow-up detection for the WCSPH stepper. Weak compressibility assumes Mach < 0.1 (c0 = 10 V_max,
// density errors ~ Ma^2 ~ 1 %). A fluid particle faster than kMaxMach c0 = 2 c0 is 20x the design
// speed: at Ma = 2 the Tait pressure of the compression it meets is ~10^4 x the design value, so no
// physical flow of a valid case gets there (impact jets reach a few V, i.e. Ma <= 0.5), and it is
// reached within a few steps once dt is above the CFL limit. Also caught: non-finite or
// non-positive density, non-finite position, velocity, pressure or acceleration, and a fluid
// particle below the substrate's last wall layer inside its footprint (it passed through the wall).
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "common/Error.h"
#include "particles/ParticleSet.h"
#include "physics/PairLoop.h"
#include "scene/SubstrateSlab.h"

namespace splat {

class StabilityGuard {
 public:
  /// Largest fluid speed allowed, in units of c0 (see the header comment for why 2).
  static constexpr double kMaxMach = 2.0;

  /// Checks the positions and velocities (before the neighbour search): throws InstabilityError.
  template <int D>
  static void checkKinematics(const ParticleSet<D>& ps, double c0, const SubstrateSlab<D>& slab, long step) {
    const long nf = static_cast<long>(ps.fluidCount());
    const double vmax2 = kMaxMach * kMaxMach * c0 * c0;
    const double bad =
        maxOverParticles(0, nf, [&](std::size_t i) { return kinematicsOk(ps, i, vmax2, slab) ? 0.0 : 1.0; });
    if (bad == 0.0) return;
    for (long i = 0; i < nf; ++i) {
      const auto& x = ps.x[i];
      const auto& v = ps.v[i];
      if (!x.allFinite())
        fail(step, ps.id[i], "position",
             "non-finite position " + vec(x) + "; reduce dt (time.cfl or time.dt)");
      if (!v.allFinite())
        fail(step, ps.id[i], "velocity",
             "non-finite velocity " + vec(v) + "; reduce dt (time.cfl or time.dt)");
      if (v.squaredNorm() > vmax2)
        fail(step, ps.id[i], "velocity",
             "speed " + num(v.norm()) + " m/s = " + num(v.norm() / c0) + " c0 exceeds " + num(kMaxMach) +
                 " c0 (c0 = " + num(c0) +
                 " m/s; WCSPH needs Mach < 0.1); reduce dt (time.cfl or time.dt) or "
                 "raise numerics.sound_speed");
      if (belowSubstrate(x, slab))
        fail(step, ps.id[i], "position",
             "fluid particle at z = " + num(x[D - 1]) + " m passed through the substrate (wall thickness " +
                 num(slab.depth) +
                 " m); reduce dt or raise numerics.sound_speed so the wall pressure stops it");
    }
  }

  /// Checks density, pressure and acceleration after a force evaluation.
  template <int D>
  static void checkFields(const ParticleSet<D>& ps, long step) {
    const long nf = static_cast<long>(ps.fluidCount());
    const double bad = maxOverParticles(0, nf, [&](std::size_t i) {
      return ps.rho[i] > 0.0 && std::isfinite(ps.rho[i]) && std::isfinite(ps.p[i]) && ps.a[i].allFinite()
                 ? 0.0
                 : 1.0;
    });
    if (bad == 0.0) return;
    // Name the cause, not its spread: a bad density poisons its neighbours' accelerations.
    for (long i = 0; i < nf; ++i)
      if (!(ps.rho[i] > 0.0 && std::isfinite(ps.rho[i])))
        fail(step, ps.id[i], "density",
             "density " + num(ps.rho[i]) +
                 " kg/m^3 (must be finite and positive); reduce dt or raise "
                 "numerics.sound_speed");
    for (long i = 0; i < nf; ++i)
      if (!std::isfinite(ps.p[i]))
        fail(step, ps.id[i], "pressure", "non-finite pressure " + num(ps.p[i]) + " Pa; reduce dt");
    for (long i = 0; i < nf; ++i)
      if (!ps.a[i].allFinite())
        fail(step, ps.id[i], "acceleration", "non-finite acceleration " + vec(ps.a[i]) + "; reduce dt");
  }

 private:
  template <int D>
  static bool belowSubstrate(const VecD<D>& x, const SubstrateSlab<D>& slab) {
    if (!slab.enabled || !(x[D - 1] < -slab.depth)) return false;
    for (int a = 0; a < D - 1; ++a)
      // Fell past the edge, or was drawn round it (a wetted wall's tension, numerics.wall_tension,
      // pulls liquid round the end face): within a wall thickness of the edge it is not a crossing.
      if (std::abs(x[a]) > slab.half_extent[a] - slab.depth) return false;
    return true;
  }
  template <int D>
  static bool kinematicsOk(const ParticleSet<D>& ps, long i, double vmax2, const SubstrateSlab<D>& slab) {
    const auto& x = ps.x[i];
    const auto& v = ps.v[i];
    return x.allFinite() && v.allFinite() && v.squaredNorm() <= vmax2 && !belowSubstrate(x, slab);
  }
  [[noreturn]] static void fail(long step, std::int64_t id, const std::string& quantity,
                                const std::string& what) {
    throw InstabilityError(step, static_cast<long>(id), quantity, what);
  }
  static std::string num(double v) {
    std::ostringstream s;
    s.precision(4);
    s << v;
    return s.str();
  }
  template <class V>
  static std::string vec(const V& v) {
    std::ostringstream s;
    s.precision(4);
    s << "(";
    for (int a = 0; a < v.size(); ++a) s << (a ? ", " : "") << v[a];
    s << ")";
    return s.str();
  }
};

}  // namespace splat
