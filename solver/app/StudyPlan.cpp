#include "StudyPlan.h"

#include <algorithm>
#include <cstdio>
#include <set>

#include "common/Error.h"

namespace splat {

GridAxis defaultLadder(int dimension) {
  GridAxis a;
  a.key = "numerics.spacing";
  a.values = dimension == 3 ? std::vector<std::string>{"3e-6", "2e-6", "1.5e-6"}
                            : std::vector<std::string>{"3e-6", "1.5e-6", "0.75e-6", "0.375e-6"};
  return a;
}

std::vector<StudyRun> planStudy(const StudyPlan& plan) {
  std::set<std::string> keys;
  if (!plan.ladder.key.empty()) keys.insert(plan.ladder.key);
  if (!plan.noise.key.empty() && !keys.insert(plan.noise.key).second)
    throw CaseError("command line --noise " + plan.noise.key, 0, "", "the key is the ladder's too");
  for (const auto& v : plan.variations)
    if (!keys.insert(v.key).second)
      throw CaseError("command line --vary " + v.key, 0, "",
                      v.key == plan.ladder.key  ? "the key is the ladder's: vary it with --ladder"
                      : v.key == plan.noise.key ? "the key is the noise runs' (--noise)"
                                                : "the key is varied twice: give its values in one --vary");
  std::vector<StudyRun> runs;
  std::set<std::string> names;
  auto add = [&](const std::string& axis, const std::string& value, SweepRun r) {
    StudyRun s;
    r.index = static_cast<long>(runs.size());
    if (!names.insert(r.name).second) r.name += "-" + std::to_string(r.index);  // keys ending alike
    names.insert(r.name);
    s.run = std::move(r);
    s.axis = axis;
    s.value = value;
    runs.push_back(std::move(s));
  };
  SweepRun base;
  base.name = "baseline";
  add("baseline", "", base);
  auto axisRuns = [&](const GridAxis& a, const std::string& axis) {
    for (const std::string& value : a.values) {
      // "value&key2=value2&...": the keys a choice needs with it, named by its first value alone.
      std::vector<std::string> parts;
      std::size_t from = 0;
      for (std::size_t at; (at = value.find('&', from)) != std::string::npos; from = at + 1)
        parts.push_back(value.substr(from, at - from));
      parts.push_back(value.substr(from));
      SweepRun r = planSweep({GridAxis{a.key, {parts.front()}}}).front();
      for (std::size_t k = 1; k < parts.size(); ++k) {
        if (parts[k].find('=') == std::string::npos)
          throw CaseError("command line --vary " + a.key, 0, "",
                          "'" + parts[k] + "' after '&' in '" + value + "' is not key=value");
        r.grid.push_back(parseOverride(parts[k]));
      }
      r.values = {value};
      add(axis, value, std::move(r));
    }
  };
  if (!plan.ladder.key.empty()) axisRuns(plan.ladder, "ladder");
  for (const auto& v : plan.variations) axisRuns(v, v.key);
  if (!plan.noise.key.empty()) axisRuns(plan.noise, "noise");
  return runs;
}

void mergeIdenticalRuns(std::vector<StudyRun>& runs, const std::vector<std::string>& resolved) {
  for (std::size_t i = 0; i < runs.size(); ++i) {
    runs[i].same_as = -1;
    for (std::size_t k = 0; k < i; ++k)
      if (runs[k].same_as < 0 && resolved[k] == resolved[i]) {
        runs[i].same_as = static_cast<long>(k);
        break;
      }
  }
}

const std::string& studyRunFolder(const std::vector<StudyRun>& runs, std::size_t i) {
  const long s = runs[i].same_as;
  return s >= 0 ? runs[static_cast<std::size_t>(s)].run.name : runs[i].run.name;
}

}  // namespace splat

namespace splat {

std::vector<GridAxis> defaultVariations(const StudyBaseline& b) {
  auto text = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return std::string(buf);
  };
  std::vector<GridAxis> v{
      {"numerics.kernel", {"cubic_spline", "wendland_c2", "wendland_c4"}},
      {"numerics.smoothing_ratio", {text(0.75 * b.smoothing_ratio), text(1.25 * b.smoothing_ratio)}},
      {"numerics.sound_speed", {text(0.5 * b.sound_speed), text(2.0 * b.sound_speed)}},
      {"time.cfl", {text(0.5 * b.cfl), text(std::min(1.0, 2.0 * b.cfl))}},
      // Summation density has no delta-SPH term to carry.
      {"numerics.density", {"summation&numerics.density_diffusion=0", "continuity"}},
      {"numerics.viscosity", {"newtonian_stress", "morris"}},
      // No heat: no phase change either, and the solid a contact forms stays with its particle.
      {"physics.heat", {"none&physics.phase=none&physics.contact_freezing=particle"}},
  };
  return v;
}

GridAxis defaultNoise(double impact_speed) {
  if (!(impact_speed > 0)) return {};
  char up[32], down[32];
  std::snprintf(up, sizeof up, "%.10g", impact_speed * (1 + 1e-6));
  std::snprintf(down, sizeof down, "%.10g", impact_speed * (1 - 1e-6));
  return {"droplet.speed", {up, down}};
}

}  // namespace splat
