// Main splat, ejecta mass fraction, Sauter diameter and the splash verdict from given labels.
#include <gtest/gtest.h>

#include <cmath>

#include "SyntheticParticles.h"
#include "metrics/FragmentAnalysis.h"
#include "metrics/PhaseFractions.h"

namespace splat::metrics {
namespace {

using splat::testing::addBlock;
using splat::testing::frameInfo;

// A 10x10x10 splat on the substrate (label 0) and a detached n-particle column above (label 1).
FrameDroplets splatWithFragment(int fragmentParticles, std::vector<int>& labels) {
  FrameDroplets s;
  s.info = frameInfo(3, 1e-6, 20e-6);
  addBlock(s, {0.0, 0.0, 0.5e-6}, 10, 10, 10);
  labels.assign(s.size(), 0);
  addBlock(s, {30e-6, 0.0, 20e-6}, 1, 1, fragmentParticles);
  labels.resize(s.size(), 1);
  return s;
}

TEST(FragmentAnalysis, DetachedClusterIsOneFragmentWithItsMassFraction) {
  std::vector<int> labels;
  const FrameDroplets s = splatWithFragment(20, labels);
  const FragmentResult r = analyzeFragments(s, labels, FragmentOptions{});
  EXPECT_EQ(r.mainLabel, 0);
  EXPECT_TRUE(r.mainTouchesSubstrate);
  EXPECT_EQ(r.mainMembers.size(), 1000u);
  EXPECT_EQ(r.ejecta, 1);
  EXPECT_NEAR(r.ejectedMassFraction, 20.0 / 1020.0, 1e-12);
  EXPECT_TRUE(r.splashed);  // 1.96 % > 1 %
  // One fragment: D32 is its volume-equivalent sphere diameter.
  const double volume = 20 * 1e-18;
  EXPECT_NEAR(r.sauterMeanDiameter, std::cbrt(6 * volume / splat::testing::kPi), 1e-15);
}

TEST(FragmentAnalysis, FrozenEjectaPiledAtTheSubstratesEdgeAreNotTheSplat) {
  // The splat (1000 particles) and, beside it on the substrate, a heavier block of particles the solver
  // froze as they left the box (Ejected = 1): the splat stays the main cluster, the pile is ejecta.
  std::vector<int> labels;
  FrameDroplets s = splatWithFragment(20, labels);
  const std::size_t before = s.size();
  addBlock(s, {60e-6, 0.0, 0.5e-6}, 2, 2, 400);  // 1600 particles standing on the substrate
  labels.resize(s.size(), 2);
  s.ejectedKnown = true;
  s.ejected.assign(s.size(), 0);
  for (std::size_t i = before; i < s.size(); ++i) s.ejected[i] = 1;
  const FragmentResult r = analyzeFragments(s, labels, FragmentOptions{});
  EXPECT_EQ(r.mainLabel, 0);
  EXPECT_EQ(r.mainMembers.size(), 1000u);
  EXPECT_EQ(r.ejecta, 2);
  EXPECT_NEAR(r.ejectedMassFraction, 1620.0 / 2620.0, 1e-12);
  // Without the flag the pile, touching and heavier, would be the splat.
  s.ejectedKnown = false;
  EXPECT_EQ(analyzeFragments(s, labels, FragmentOptions{}).mainLabel, 2);
}

TEST(FragmentAnalysis, SplashVerdictFlipsAtTheThreshold) {
  std::vector<int> labels;
  const FrameDroplets s = splatWithFragment(20, labels);
  const double f = 20.0 / 1020.0;
  FragmentOptions o;
  o.splashThreshold = f * 0.99;
  EXPECT_TRUE(analyzeFragments(s, labels, o).splashed);
  o.splashThreshold = f * 1.01;
  EXPECT_FALSE(analyzeFragments(s, labels, o).splashed);
}

TEST(FragmentAnalysis, ClustersBelowTheSizeLimitAreDebris) {
  std::vector<int> labels;
  const FrameDroplets s = splatWithFragment(4, labels);
  const FragmentResult r = analyzeFragments(s, labels, FragmentOptions{});
  EXPECT_EQ(r.ejecta, 0);
  EXPECT_DOUBLE_EQ(r.ejectedMassFraction, 0.0);
  EXPECT_NEAR(r.debrisMassFraction, 4.0 / 1004.0, 1e-12);
  EXPECT_FALSE(r.splashed);
  EXPECT_TRUE(std::isnan(r.sauterMeanDiameter));
  FragmentOptions o;
  o.minFragmentParticles = 4;
  EXPECT_EQ(analyzeFragments(s, labels, o).ejecta, 1);
}

TEST(FragmentAnalysis, MainSplatIsTheLargestClusterTouchingTheSubstrate) {
  FrameDroplets s;
  s.info = frameInfo(3, 1e-6, 20e-6);
  addBlock(s, {0.0, 0.0, 0.5e-6}, 5, 5, 2);  // 50 on the substrate
  std::vector<int> labels(s.size(), 0);
  addBlock(s, {0.0, 0.0, 30e-6}, 6, 6, 6);  // 216 in the air
  labels.resize(s.size(), 1);
  const FragmentResult r = analyzeFragments(s, labels, FragmentOptions{});
  EXPECT_EQ(r.mainLabel, 0);
  EXPECT_EQ(r.ejecta, 1);
  EXPECT_NEAR(r.ejectedMassFraction, 216.0 / 266.0, 1e-12);
}

TEST(FragmentAnalysis, BeforeImpactTheDropletItselfIsTheMainCluster) {
  FrameDroplets s;
  s.info = frameInfo(3, 1e-6, 20e-6);
  addBlock(s, {0.0, 0.0, 10e-6}, 4, 4, 4);
  const FragmentResult r = analyzeFragments(s, std::vector<int>(s.size(), 0), FragmentOptions{});
  EXPECT_EQ(r.mainLabel, 0);
  EXPECT_FALSE(r.mainTouchesSubstrate);
  EXPECT_EQ(r.ejecta, 0);
}

TEST(FragmentAnalysis, RejectsLabelsOfTheWrongLength) {
  FrameDroplets s;
  s.info = frameInfo(3, 1e-6, 20e-6);
  addBlock(s, {0.0, 0.0, 0.5e-6}, 2, 2, 2);
  EXPECT_THROW(analyzeFragments(s, std::vector<int>(3, 0), FragmentOptions{}), std::invalid_argument);
}

TEST(PhaseFractions, MassWeightedByPhase) {
  FrameDroplets s;
  s.info = frameInfo(3, 1e-6, 20e-6);
  s.add({0, 0, 0}, 1.0, 1.0, 0.0, 0);
  s.add({0, 0, 0}, 2.0, 1.0, 0.5, 1);
  s.add({0, 0, 0}, 3.0, 1.0, 0.5, 1);
  s.add({0, 0, 0}, 4.0, 1.0, 1.0, 2);
  const PhaseFractions f = computePhaseFractions(s);
  EXPECT_DOUBLE_EQ(f.solid, 0.1);
  EXPECT_DOUBLE_EQ(f.mushy, 0.5);
  EXPECT_DOUBLE_EQ(f.liquid, 0.4);
  EXPECT_EQ(f.mushyCount, 2u);
  s.add({0, 0, 0}, 1.0, 1.0, 1.0, 3);
  EXPECT_THROW(computePhaseFractions(s), std::invalid_argument);
}

}  // namespace
}  // namespace splat::metrics
