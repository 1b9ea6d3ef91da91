#include "FrameCheck.h"

#include <cmath>
#include <sstream>
#include <string>

#include "common/Error.h"
#include "common/NumberText.h"

namespace splat {

void checkFrame(const Frame& f, double max_speed) {
  const std::size_t n = f.size();
  const NamedArray* id = f.pointArray("Id");
  const NamedArray* kind = f.pointArray("Kind");
  auto idOf = [&](std::size_t i) { return id ? static_cast<long>(id->values[i]) : static_cast<long>(i); };
  auto fail = [&](std::size_t i, const std::string& quantity, const std::string& what) {
    throw InstabilityError(
        f.step, idOf(i), quantity,
        what + " in the frame at t = " + numberText(f.time, 4) + " s, which is not written");
  };
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a)
      if (!std::isfinite(f.points[3 * i + a])) fail(i, "position", "non-finite position");
  for (const auto& arr : f.point_data)
    for (std::size_t k = 0; k < arr.values.size(); ++k)
      if (!std::isfinite(arr.values[k]))
        fail(k / arr.components, arr.name, "non-finite " + arr.name + " " + numberText(arr.values[k], 4));
  if (const NamedArray* v = f.pointArray("Velocity"); v && v->components == 3)
    for (std::size_t i = 0; i < n; ++i) {
      if (kind && kind->values[i] != 0) continue;
      const double* u = &v->values[3 * i];
      const double speed = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      if (speed > max_speed)
        fail(i, "Velocity",
             "speed " + numberText(speed, 4) + " m/s above the stable bound " + numberText(max_speed, 4) +
                 " m/s");
    }
  for (const char* name : {"Density", "Temperature"})
    if (const NamedArray* s = f.pointArray(name); s && s->components == 1)
      for (std::size_t i = 0; i < n; ++i)
        if (!(s->values[i] > 0.0))
          fail(i, name, std::string(name) + " " + numberText(s->values[i], 4) + " is not positive");
}

}  // namespace splat
