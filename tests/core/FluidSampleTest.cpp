// The drivers' access to a running simulation (sim/Simulation.h: fluidSample, setFluidMotion) and
// the pairwise-cosine model's per-particle virial pressure (physics/surface/PairwiseCosine.h), which
// the calibration's mechanical pressure reads (solver/app/Calibration.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

#include "physics/surface/PairForces.h"
#include "sim/Simulation.h"

namespace splat {
namespace {

/// A free drop at rest with the pairwise-cosine force at a given strength (no substrate, no heat).
Case cosineDrop(int dim) {
  Case c;
  c.dimension = dim;
  c.numerics.spacing = dim == 2 ? 1.5e-6 : 3e-6;
  c.numerics.kernel = KernelType::WendlandC2;
  c.numerics.smoothing_ratio = 1.5;
  c.numerics.sound_speed = 30.0;
  c.droplet.diameter = 16 * c.numerics.spacing;
  c.droplet.speed = 0.0;
  c.substrate.enabled = false;
  c.physics.gravity = {0, 0, 0};
  c.physics.heat = HeatModel::None;
  c.physics.phase = PhaseModelType::None;
  c.physics.surface_tension = SurfaceTensionModel::PairwiseCosine;
  c.physics.lj_epsilon_source = LjEpsilonSource::Direct;
  c.physics.lj_epsilon = dim == 2 ? 0.1 : 1.3e-7;
  return c;
}

TEST(FluidSample, PositionsAndFieldsAreTheFramesFluidPart) {
  for (int dim : {2, 3}) {
    const std::unique_ptr<Simulation> sim = makeSimulation(cosineDrop(dim));
    const Frame f = sim->frame();
    const FluidSample s = sim->fluidSample({"Pressure", "Density", "Mass"});
    ASSERT_GT(s.size(), 0u);
    ASSERT_EQ(s.fields.size(), 3u);
    const NamedArray* kind = f.pointArray("Kind");
    std::size_t nf = 0;
    for (double k : kind->values) nf += k == 0.0;
    ASSERT_EQ(s.size(), nf);
    for (std::size_t i = 0; i < 3 * nf; ++i) EXPECT_EQ(s.positions[i], f.points[i]) << dim << "D, " << i;
    const char* names[] = {"Pressure", "Density", "Mass"};
    for (int k = 0; k < 3; ++k)
      for (std::size_t i = 0; i < nf; ++i) EXPECT_EQ(s.fields[k][i], f.pointArray(names[k])->values[i]);
    EXPECT_THROW(sim->fluidSample({"NoSuchField"}), std::invalid_argument);
    EXPECT_EQ(f.pointArray(kPairVirialPressureField), nullptr);  // not part of the frame contract
  }
}

TEST(FluidSample, PairVirialPressureIsTheVirialOfThePairForce) {
  for (int dim : {2, 3}) {
    const Case c = cosineDrop(dim);
    const std::unique_ptr<Simulation> sim = makeSimulation(c);
    sim->step();
    const FluidSample s = sim->fluidSample({kPairVirialPressureField, "Density", "Mass"});
    const double R = c.physics.lj_cutoff_ratio * c.smoothingLength();
    // Brute force over all pairs: p_vir,i = rho_i/(2 D m_i) sum_j s cos(3 pi r/2R) r.
    double worst = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      double vir = 0.0;
      for (std::size_t j = 0; j < s.size(); ++j) {
        if (j == i) continue;
        double r2 = 0.0;
        for (int a = 0; a < 3; ++a) r2 += std::pow(s.positions[3 * i + a] - s.positions[3 * j + a], 2);
        const double r = std::sqrt(r2);
        if (r < R) vir += c.physics.lj_epsilon * cosinePairForce(r, R) * r;
      }
      vir *= s.fields[1][i] / (2.0 * dim * s.fields[2][i]);
      worst = std::max(worst, std::abs(s.fields[0][i] - vir));
      scale = std::max(scale, std::abs(vir));
    }
    std::printf("%dD: largest |p_vir| %.4g Pa, worst difference from the brute-force virial %.3g Pa\n", dim,
                scale, worst);
    EXPECT_GT(scale, 1e4);  // the lattice pressure is ~MPa: a field left at 0 fails
    EXPECT_LT(worst, 1e-9 * scale);
  }
}

TEST(FluidSample, SetFluidMotionGivesVelocitiesInFrameAxes) {
  for (int dim : {2, 3}) {
    const std::unique_ptr<Simulation> sim = makeSimulation(cosineDrop(dim));
    const std::size_t n = sim->fluidSample().size();
    std::vector<double> v(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
      v[3 * i] = 1.0;
      v[3 * i + 1] = 2.0;
      v[3 * i + 2] = -0.5 * static_cast<double>(i % 3);
    }
    sim->setFluidMotion(v, 0.5);
    const Frame f = sim->frame();
    const NamedArray* vel = f.pointArray("Velocity");
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_EQ(vel->values[3 * i], 1.0);
      EXPECT_EQ(vel->values[3 * i + 1], dim == 2 ? 0.0 : 2.0);  // 2D has no y
      EXPECT_EQ(vel->values[3 * i + 2], v[3 * i + 2]);
    }
    EXPECT_THROW(sim->setFluidMotion(std::vector<double>(3 * n - 1), 0.5), std::invalid_argument);
  }
}

}  // namespace
}  // namespace splat
