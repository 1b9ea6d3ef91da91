// Scene construction from the case: droplet lattices, impact velocity, walls, masses, frames.
#include <gtest/gtest.h>

#include <cmath>

#include "kernel/CubicSpline.h"
#include "kernel/WendlandC2.h"
#include "scene/SceneBuilder.h"
#include "sim/SphSolver.h"

namespace splat {
namespace {

Case hydroCase(int dim) {
  Case c;
  c.dimension = dim;
  c.physics.heat = HeatModel::None;
  c.physics.phase = PhaseModelType::None;
  if (dim == 3) {
    c.numerics.spacing = 3e-6;
  }
  return c;
}

TEST(Scene, ReferenceDroplet2D) {
  Case c = hydroCase(2);
  c.droplet.impact_angle = 45.0 * kPi / 180.0;
  CubicSpline<2> k(c.smoothingLength());
  auto s = buildScene<2>(
      c, [&](double r) { return k.W(r); }, k.support());
  const auto& ps = s.particles;
  const double R = 30e-6, dx = 1.5e-6;
  // Square lattice inside the disk: the particle area matches pi R^2 within a ring of particles.
  EXPECT_NEAR(ps.fluidCount() * dx * dx, kPi * R * R, 2 * kPi * R * dx);
  double zmin = 1e9, vx = 0, vz = 0;
  VecD<2> centre = VecD<2>::Zero();
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    zmin = std::min(zmin, ps.x[i][1]);
    vx += ps.v[i][0];
    vz += ps.v[i][1];
    centre += ps.x[i];
  }
  centre /= ps.fluidCount();
  EXPECT_NEAR(zmin, k.support(), 1e-12);  // a kernel support above the substrate
  EXPECT_NEAR(centre[0], 0.0, 1e-9);
  EXPECT_NEAR(vx / ps.fluidCount(), 80.0 * std::sin(kPi / 4), 1e-9);  // v = V (sin th, -cos th)
  EXPECT_NEAR(vz / ps.fluidCount(), -80.0 * std::cos(kPi / 4), 1e-9);
  // Substrate: 6 d long, ceil(2h/dx) = 2 layers below z = 0.
  EXPECT_EQ(ps.wallCount(), static_cast<std::size_t>(std::lround(6 * 60e-6 / dx)) * 2);
  for (std::size_t w = ps.fluidCount(); w < ps.size(); ++w) EXPECT_LT(ps.x[w][1], 0.0);
}

TEST(Scene, HexagonalSphere3DVolume) {
  Case c = hydroCase(3);
  c.droplet.lattice = Lattice::Hexagonal;
  c.substrate.enabled = false;
  c.droplet.diameter = 30e-6;
  WendlandC2<3> k(c.smoothingLength());
  auto s = buildScene<3>(
      c, [&](double r) { return k.W(r); }, k.support());
  const double R = 15e-6, dx = 3e-6;
  const double volume = s.particles.fluidCount() * dx * dx * dx / std::sqrt(2.0);
  EXPECT_NEAR(volume, 4.0 / 3.0 * kPi * R * R * R, 0.15 * 4.0 / 3.0 * kPi * R * R * R);
  EXPECT_EQ(s.particles.wallCount(), 0u);
}

TEST(Scene, SummationDensityIsRho0InTheBulk) {
  // The mass is calibrated so that Eq. 1 returns rho0 inside a lattice block.
  Case c = hydroCase(2);
  c.droplet.enabled = false;
  c.substrate.enabled = false;
  c.numerics.spacing = 0.01;
  c.numerics.sound_speed = 10.0;
  c.material.density = 1000.0;
  c.fluid_boxes.push_back({{0, 0, 0}, {0.3, 0, 0.3}, {0, 0, 0}, 300.0});
  SphSolver<2, CubicSpline<2>> sim(c);
  const auto& ps = sim.particles();
  int interior = 0;
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    const auto& x = ps.x[i];
    if (x.minCoeff() > 0.05 && x.maxCoeff() < 0.25) {
      EXPECT_NEAR(ps.rho[i], 1000.0, 1e-9);
      ++interior;
    }
  }
  EXPECT_GT(interior, 100);
}

TEST(Scene, WallBoxSurroundsFluid) {
  Case c = hydroCase(2);
  c.droplet.enabled = false;
  c.substrate.enabled = false;
  c.numerics.spacing = 0.01;
  c.fluid_boxes.push_back({{0, 0, 0}, {0.1, 0, 0.1}, {0, 0, 0}, 300.0});
  c.wall_boxes.push_back({{0, 0, 0}, {0.4, 0, 0.2}, true, 300.0});
  CubicSpline<2> k(c.smoothingLength());
  auto s = buildScene<2>(
      c, [&](double r) { return k.W(r); }, k.support());
  EXPECT_EQ(s.particles.fluidCount(), 100u);
  // Bottom: (40 + 2*2) x 2 layers; sides: 20 rows x 2 layers x 2 sides.
  EXPECT_EQ(s.particles.wallCount(), 44u * 2 + 20u * 2 * 2);
}

TEST(Scene, FrameFollowsTheContract) {
  Case c = hydroCase(2);
  auto sim = makeSimulation(c);
  const Frame f = sim->frame();
  const char* names[] = {"Velocity",       "Density",        "Pressure", "Mass", "Temperature",
                         "InternalEnergy", "LiquidFraction", "Phase",    "Kind", "Id"};
  ASSERT_GE(f.point_data.size(), 10u);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(f.point_data[k].name, names[k]);
  EXPECT_EQ(f.pointArray("Velocity")->components, 3);
  EXPECT_EQ(f.pointArray("Phase")->type, ArrayType::Int32);
  EXPECT_EQ(f.pointArray("Id")->type, ArrayType::Int64);
  // 2D lies in the x-z plane; the droplet at 3000 K > T_m is liquid with the two-c_p enthalpy.
  const auto* T = f.pointArray("Temperature");
  const auto* u = f.pointArray("InternalEnergy");
  const auto* kind = f.pointArray("Kind");
  for (std::size_t i = 0; i < f.size(); ++i) {
    EXPECT_EQ(f.points[3 * i + 1], 0.0);
    if (kind->values[i] == 0) {
      EXPECT_EQ(T->values[i], 3000.0);
      EXPECT_NEAR(u->values[i], 580.0 * 2950 + 7.07e5 + 713.0 * 50, 1e-6);
      EXPECT_EQ(f.pointArray("Phase")->values[i], 2.0);
    } else {
      EXPECT_EQ(T->values[i], 500.0);
      EXPECT_LT(f.points[3 * i + 2], 0.0);
    }
  }
  ASSERT_NE(f.fieldArray("SubstrateNormal"), nullptr);
  EXPECT_EQ(f.fieldArray("SubstrateNormal")->values[2], 1.0);
  EXPECT_EQ(f.fieldArray("Dimension")->values[0], 2.0);
  // Estimates: c0 = 10 V; CFL governs the reference scene (~0.4 ns).
  const RunEstimate e = sim->estimate();
  EXPECT_NEAR(e.sound_speed, 800.0, 1e-9);
  EXPECT_EQ(e.governing_limit, "cfl");
  EXPECT_NEAR(e.dt, 0.25 * 1.5e-6 / (800.0 + 80.0), 1e-15);
}

TEST(Scene, DefaultCaseBuildsWithItsThermalModelsAndBadDimensionIsRefused) {
  Case c;  // default: conduction + enthalpy phase (the thermal models are registered now)
  const auto sim = makeSimulation(c);
  EXPECT_GT(sim->estimate().fluid_particles, 0);
  c.dimension = 4;
  EXPECT_THROW(makeSimulation(c), CaseError);
}

}  // namespace
}  // namespace splat
