// Checkpoint state (issue 14, item 9): a simulation that loads the state another one saved continues
// exactly as the one that saved it. Each scene (the smoke case with one family of models switched on)
// runs N steps, saves its state through the file form (serialise -> parse), and runs M more; a second
// simulation built from the same case loads that state and runs the same M steps. Every particle array
// and field, the clock, the dt record and the diagnostics must be identical bit for bit (the issue asks
// for 1e-12 relative; bitwise is what an exact restore gives). M crosses particle re-sorts, the models
// act during it (contact freezing, the skin, the quiescence clock), and the controls show that the
// comparison sees a one-ulp difference and each model's own saved state.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "case/CaseReader.h"
#include "common/StateArchive.h"
#include "sim/Simulation.h"

namespace splat {
namespace {

struct Scene {
  const char* name;
  std::vector<std::string> sets;
  long first_steps = 300;
  long more_steps = 120;
  bool freezes_during = false;  ///< the quiescence rule must freeze the splat during the continuation
};

Case sceneCase(const Scene& s) {
  std::vector<KeyOverride> o;
  for (const char* kv : {"numerics.reorder_interval=7", "time.end=1e-5"}) o.push_back(parseOverride(kv));
  for (const auto& kv : s.sets) o.push_back(parseOverride(kv));
  return readCase(std::string(SPLAT_SOURCE_DIR) + "/cases/smoke-2d.toml", o);
}

void steps(Simulation& sim, long n) {
  for (long k = 0; k < n; ++k) sim.step();
}

/// Every value of the complete state (every particle array and field, the solver's and the models'
/// own state, the dt record) and of each frame array, as raw bits: equal means bitwise equal.
std::vector<double> everything(const Simulation& sim) {
  StateArchive st;
  sim.saveState(st);
  std::vector<double> all;
  for (const auto& key : st.keys()) {
    try {
      const auto v = st.doubles(key);
      all.insert(all.end(), v.begin(), v.end());
    } catch (const StateError&) {
      try {
        for (auto i : st.ints(key)) all.push_back(static_cast<double>(i));
      } catch (const StateError&) {
        try {
          for (auto b : st.bytes(key)) all.push_back(b);
        } catch (const StateError&) {
          for (char ch : st.text(key)) all.push_back(ch);
        }
      }
    }
  }
  const Frame f = sim.frame();
  all.insert(all.end(), f.points.begin(), f.points.end());
  for (const auto& arr : f.point_data) all.insert(all.end(), arr.values.begin(), arr.values.end());
  const Diagnostics d = sim.diagnostics();
  for (double v : {d.time, d.mass, d.momentum[0], d.momentum[2], d.kinetic_energy, d.internal_energy,
                   d.total_energy, d.substrate_heat, d.solid_fraction, d.liquid_fraction})
    all.push_back(v);
  return all;
}

/// Values that differ bit for bit, with the largest relative difference.
struct Difference {
  long count = 0;
  double worst = 0.0;
};
Difference compare(const std::vector<double>& a, const std::vector<double>& b) {
  Difference d;
  if (a.size() != b.size()) return {static_cast<long>(std::max(a.size(), b.size())), INFINITY};
  for (std::size_t k = 0; k < a.size(); ++k)
    if (std::memcmp(&a[k], &b[k], sizeof(double)) != 0) {
      ++d.count;
      const double scale = std::max(std::abs(a[k]), std::abs(b[k]));
      d.worst = std::max(d.worst, scale > 0 ? std::abs(a[k] - b[k]) / scale : INFINITY);
    }
  return d;
}

/// Runs the scene both ways; `edit` may change the saved state before it is loaded (controls).
Difference restartDifference(const Scene& s, void (*edit)(StateArchive&) = nullptr, bool print = true) {
  const Case c = sceneCase(s);
  auto a = makeSimulation(c);
  steps(*a, s.first_steps);
  StateArchive saved;
  a->saveState(saved);
  const std::string file = saved.serialise();
  StateArchive back = StateArchive::parse(file, "test state");
  if (edit) edit(back);
  const Diagnostics at_save = a->diagnostics();
  const double dt_at_save = a->lastDt();
  steps(*a, s.more_steps);
  if (s.freezes_during) {  // after the freeze only the thermal limit is left: dt grows by > 10x
    EXPECT_GT(at_save.kinetic_energy, 0.0) << "frozen before the save";
    EXPECT_GT(a->lastDt(), 10 * dt_at_save) << "not frozen during the continuation";
  }

  auto b = makeSimulation(c);
  b->loadState(back);
  EXPECT_EQ(b->time(), at_save.time);
  steps(*b, s.more_steps);
  const Diagnostics end = a->diagnostics();
  if (print)
    std::printf(
        "%-26s saved at t = %.3g us (step %ld, %.0f kB), continued to %.3g us: solid %.3f, "
        "substrate heat %.3g\n",
        s.name, 1e6 * at_save.time, at_save.step, file.size() / 1024.0, 1e6 * end.time, end.solid_fraction,
        end.substrate_heat);
  return compare(everything(*a), everything(*b));
}

class RestartScene : public ::testing::TestWithParam<Scene> {};

TEST_P(RestartScene, ContinuesBitForBit) {
  const Difference d = restartDifference(GetParam());
  EXPECT_EQ(d.count, 0) << "values differing; largest relative difference " << d.worst;
}

INSTANTIATE_TEST_SUITE_P(
    Models, RestartScene,
    ::testing::Values(
        // The smoke case: summation density, conduction to an isothermal wall, the enthalpy rule,
        // solid as wall (particles freeze at the contact during the continuation).
        Scene{"summation_enthalpy", {}},
        // delta+-SPH family: continuity, delta-SPH, cavitation floor, shifting, the Riemann term, the skin.
        Scene{"continuity_shift_skin",
              {"numerics.density=continuity", "numerics.density_diffusion=0.1",
               "numerics.cavitation_pressure=1e6", "numerics.shifting=delta_plus",
               "numerics.pressure_term=riemann", "physics.contact_freezing=skin",
               "physics.skin_anchor_fraction=0.3", "numerics.kernel=wendland_c2",
               "numerics.smoothing_ratio=1.5"}},
        // The study's artificial heat, a conducting substrate, the continuum surface force.
        Scene{"artificial_heat_csf",
              {"physics.heat=artificial_heat", "substrate.thermal=conducting", "physics.surface_tension=csf",
               "numerics.smoothing_ratio=1.5", "numerics.density=continuity"}},
        // Pairwise surface tension, tensile control, Morris viscosity, artificial stress.
        Scene{"lj_morris_artificial_stress",
              {"physics.surface_tension=lennard_jones", "physics.lj_epsilon_source=direct",
               "physics.lj_epsilon=1e-15", "numerics.viscosity=morris", "numerics.artificial_stress=0.2"}},
        // Tensile-instability control (Sun et al. 2018) with its free-surface indicator.
        Scene{"tensile_control", {"numerics.pressure_term=tensile_control", "numerics.shifting=delta_plus"}},
        // The quiescence clock starts before the save and freezes the splat after it.
        Scene{"quiescence_clock",
              {"physics.quiescent_speed_ratio=0.99", "physics.quiescent_duration=1.2e-7"},
              300,
              120,
              true},
        // 3D, coarse.
        Scene{"three_d",
              {"dimension=3", "droplet.diameter=20e-6", "numerics.spacing=4e-6", "substrate.length=40e-6",
               "substrate.width=40e-6"},
              150,
              60}),
    [](const ::testing::TestParamInfo<Scene>& info) { return std::string(info.param.name); });

// Controls: the comparison is not blind. One ulp on one velocity component grows into many differing
// values; the skin's store and the energy equation's substrate heat, if not restored, show up.
TEST(RestartControls, OneUlpInOneVelocityIsSeen) {
  const Difference d = restartDifference(
      Scene{"one_ulp", {}},
      [](StateArchive& a) {
        auto v = a.doubles("particles/v");
        v[0] = std::nextafter(v[0], INFINITY);
        a.putDoubles("particles/v", v);
      },
      false);
  EXPECT_GT(d.count, 100);
}

TEST(RestartControls, TheSkinsStoreIsPartOfTheState) {
  const Scene s{
      "skin_lost",
      {"physics.contact_freezing=skin", "physics.skin_anchor_fraction=0.3", "numerics.kernel=wendland_c2"}};
  const Difference d = restartDifference(
      s,
      [](StateArchive& a) {
        for (const auto& key : a.keys("model/"))
          if (key.find("/skin") != std::string::npos)
            a.putDoubles(key, std::vector<double>(a.doubles(key).size(), 0.0));
      },
      false);
  EXPECT_GT(d.count, 0);
}

TEST(RestartControls, TheSubstrateHeatIsPartOfTheState) {
  const Difference d = restartDifference(
      Scene{"heat_lost", {}},
      [](StateArchive& a) {
        for (const auto& key : a.keys("model/"))
          if (key.find("qmax_wall0_substrate") != std::string::npos)
            a.putDoubles(key, std::vector<double>{0, 0, 0});
      },
      false);
  EXPECT_GT(d.count, 0);
}

TEST(RestartControls, AnotherCaseIsRefusedWithWhatDiffers) {
  auto a = makeSimulation(sceneCase(Scene{"a", {}}));
  StateArchive saved;
  a->saveState(saved);
  auto other = makeSimulation(sceneCase(Scene{"b", {"droplet.diameter=20e-6"}}));
  try {
    other->loadState(saved);
    FAIL() << "a state of another particle count was loaded";
  } catch (const StateError& e) {
    EXPECT_NE(std::string(e.what()).find("particles where this case builds"), std::string::npos) << e.what();
  }
  auto models = makeSimulation(sceneCase(Scene{"c", {"physics.contact_freezing=skin"}}));
  EXPECT_THROW(models->loadState(saved), StateError);
}

TEST(StateArchiveFile, RefusesDamagedAndForeignFiles) {
  StateArchive a;
  a.putDoubles("x", std::vector<double>{1.0, 2.0, 3.0});
  a.putText("t", "hello");
  const std::string file = a.serialise();
  const StateArchive b = StateArchive::parse(file, "f.bin");
  EXPECT_EQ(b.doubles("x"), (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_EQ(b.text("t"), "hello");
  auto message = [](const std::string& data) {
    try {
      StateArchive::parse(data, "f.bin");
    } catch (const StateError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message(file.substr(0, file.size() - 9)).find("f.bin: "), std::string::npos);
  EXPECT_NE(message(file.substr(0, 10)).find("truncated"), std::string::npos);
  std::string flipped = file;
  flipped[40] ^= 1;
  EXPECT_NE(message(flipped).find("checksum"), std::string::npos);
  EXPECT_NE(message("<VTKFile>").find("not a SplatSPH state file"), std::string::npos);
  EXPECT_NE(message("").find("not a SplatSPH state file"), std::string::npos);
  try {
    b.getDouble("y");
    FAIL();
  } catch (const StateError& e) {
    EXPECT_NE(std::string(e.what()).find("no 'y'"), std::string::npos);
  }
  // The fuzzer's seed, written by a separate implementation of the format (tests/data/state/README.md).
  std::ifstream seed(std::string(SPLAT_SOURCE_DIR) + "/tests/data/state/small.bin", std::ios::binary);
  const StateArchive s = StateArchive::parse(
      std::string((std::istreambuf_iterator<char>(seed)), std::istreambuf_iterator<char>()), "small.bin");
  EXPECT_EQ(s.doubles("particles/x"), (std::vector<double>{1e-6, 2e-6, 3e-6, 4e-6}));
  EXPECT_EQ(s.getInt("solver/steps"), 300);
  EXPECT_EQ(s.text("solver/models"), "phase/enthalpy\n");
  EXPECT_EQ(s.bytes("particles/frozen"), (std::vector<std::uint8_t>{0, 1}));
  EXPECT_THROW(b.getDouble("x"), StateError);  // three numbers, not one
  EXPECT_THROW(b.text("x"), StateError);       // numbers, not text
}

}  // namespace
}  // namespace splat
