// Neighbour search against brute force on random sets (fixed seeds, 2D and 3D, walls, periodic,
// cells of one, a half and a third of a support), and the canonical order of its lists.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "neighbour/NeighbourSearch.h"
#include "physics/PairLoop.h"

namespace splat {
namespace {

// Particle i's neighbours as every pair sum sees them (the pair loop's walk).
template <int D>
std::vector<std::uint32_t> neighboursOf(const ParticleSet<D>& ps, const NeighbourSearch<D>& ns,
                                        std::size_t i) {
  std::vector<std::uint32_t> out;
  PairLoop<D>(ps, ns).forEachNeighbour(i, [&](const Pair<D>& p) { out.push_back(p.j); });
  return out;
}

template <int D>
ParticleSet<D> randomSet(int nfluid, int nwall, double box, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, box);
  ParticleSet<D> ps;
  for (int k = 0; k < nfluid + nwall; ++k) {
    VecD<D> x;
    for (int a = 0; a < D; ++a) x[a] = u(rng);
    ps.add(k < nfluid ? ParticleKind::Fluid : ParticleKind::Wall, x, VecD<D>::Zero(), 1.0, 1.0, 0.0);
  }
  return ps;
}

template <int D>
void compareWithBruteForce(bool periodic, bool wall_wall, unsigned seed, int cells_per_support = 1) {
  const double box = 1.0, support = 0.13;
  ParticleSet<D> ps = randomSet<D>(D == 2 ? 1500 : 3000, D == 2 ? 500 : 1000, box, seed);
  NeighbourSearch<D> ns(support);
  ns.grid().setCellsPerSupport(cells_per_support);
  if (periodic) ns.grid().setPeriodic(0, 0.0, box);
  ns.setWallWallPairs(wall_wall);
  ns.update(ps);
  const std::size_t n = ps.size(), nf = ps.fluidCount();
  long total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::set<std::uint32_t> expected, found;
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      if (i >= nf && j >= nf && !wall_wall) continue;
      VecD<D> d = ps.x[i] - ps.x[j];
      if (periodic) d[0] -= box * std::round(d[0] / box);
      if (d.norm() < support) expected.insert(static_cast<std::uint32_t>(j));
    }
    const std::vector<std::uint32_t> nb = neighboursOf(ps, ns, i);
    found.insert(nb.begin(), nb.end());
    // Canonical order: ascending index, so pair sums do not depend on the search.
    ASSERT_TRUE(std::is_sorted(nb.begin(), nb.end())) << "particle " << i;
    ASSERT_EQ(found.size(), nb.size()) << "duplicate neighbour of " << i;
    ASSERT_EQ(found, expected) << "particle " << i;
    // Without a skin the candidates are the neighbours.
    ASSERT_EQ(ns.candidateCount(i), static_cast<int>(nb.size())) << "particle " << i;
    total += static_cast<long>(nb.size());
  }
  EXPECT_GT(total, 10L * static_cast<long>(n));  // the test is not vacuous
  EXPECT_EQ(ns.pairCount(0, n), static_cast<double>(total));
}

TEST(NeighbourSearch, MatchesBruteForce2D) { compareWithBruteForce<2>(false, false, 1u); }
TEST(NeighbourSearch, MatchesBruteForce3D) { compareWithBruteForce<3>(false, false, 2u); }
TEST(NeighbourSearch, MatchesBruteForceWallWall2D) { compareWithBruteForce<2>(false, true, 3u); }
TEST(NeighbourSearch, MatchesBruteForcePeriodic2D) { compareWithBruteForce<2>(true, false, 4u); }
TEST(NeighbourSearch, MatchesBruteForcePeriodic3D) { compareWithBruteForce<3>(true, true, 5u); }
TEST(NeighbourSearch, MatchesBruteForceHalfCells2D) { compareWithBruteForce<2>(false, true, 6u, 2); }
TEST(NeighbourSearch, MatchesBruteForceHalfCells3D) { compareWithBruteForce<3>(false, false, 7u, 2); }
TEST(NeighbourSearch, MatchesBruteForceThirdCellsPeriodic2D) { compareWithBruteForce<2>(true, false, 8u, 3); }
TEST(NeighbourSearch, MatchesBruteForceHalfCellsPeriodic3D) { compareWithBruteForce<3>(true, true, 9u, 2); }

// The lists, and the re-sort permutation, are the same whatever the cell size.
// With a Verlet skin the lists are the cell search's own at every update, in the same order, while particles
// move (up to a tenth of the skin a step), retire and are re-sorted; the candidates must have been reused and
// must hold pairs beyond the support (else the test says nothing about them).
template <int D>
void skinListsEqualFreshLists(bool periodic, bool wall_wall, unsigned seed) {
  const double box = 1.0, support = 0.13, skin = 0.2 * support;
  ParticleSet<D> ps = randomSet<D>(D == 2 ? 1500 : 3000, D == 2 ? 500 : 1000, box, seed);
  NeighbourSearch<D> fresh(support), verlet(support);
  verlet.setSkin(skin);
  for (NeighbourSearch<D>* ns : {&fresh, &verlet}) {
    if (periodic) ns->grid().setPeriodic(0, 0.0, box);
    ns->setWallWallPairs(wall_wall);
  }
  std::mt19937 rng(seed + 100);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  long beyond = 0;
  for (int step = 0; step < 60; ++step) {
    for (auto& x : ps.x) {
      for (int a = 0; a < D; ++a) x[a] += 0.1 * skin / std::sqrt(double(D)) * u(rng);
      if (periodic) fresh.grid().wrap(x);
    }
    if (step == 20)
      for (std::size_t i = 0; i < ps.fluidCount(); i += 150) ps.retired[i] = 1;
    if (step == 40) ps.permute(fresh.reorderPermutation(ps));
    fresh.update(ps);
    verlet.update(ps);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const std::vector<std::uint32_t> nb = neighboursOf(ps, verlet, i);
      ASSERT_EQ(nb, neighboursOf(ps, fresh, i)) << "step " << step << ", particle " << i;
      beyond += verlet.candidateCount(i) - static_cast<long>(nb.size());
    }
  }
  EXPECT_GT(beyond, 0);
  EXPECT_GT(verlet.reuses(), 2 * verlet.searches());
  EXPECT_GE(verlet.searches(), 3);  // the move, the retirement and the re-sort each forced one
}
TEST(NeighbourSearch, SkinListsEqualFreshLists2D) { skinListsEqualFreshLists<2>(false, false, 11u); }
TEST(NeighbourSearch, SkinListsEqualFreshListsWallWall2D) { skinListsEqualFreshLists<2>(false, true, 12u); }
TEST(NeighbourSearch, SkinListsEqualFreshListsPeriodic3D) { skinListsEqualFreshLists<3>(true, true, 13u); }

TEST(NeighbourSearch, ListsAndReorderDoNotDependOnCellSize) {
  ParticleSet<3> ps = randomSet<3>(2000, 600, 1.0, 11u);
  NeighbourSearch<3> a(0.13), b(0.13);
  b.grid().setCellsPerSupport(2);
  a.update(ps);
  b.update(ps);
  EXPECT_EQ(a.reorderPermutation(ps), b.reorderPermutation(ps));
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ASSERT_EQ(a.count(i), b.count(i));
    ASSERT_TRUE(std::equal(a.neighbours(i), a.neighbours(i) + a.count(i), b.neighbours(i)))
        << "particle " << i;
  }
}

// Memory follows the pairs: wall particles out of reach of the fluid cost their offset and count,
// not a list as long as the longest (the fixed stride this replaced held 10x the pairs here).
TEST(NeighbourSearch, ListMemoryFollowsThePairs) {
  ParticleSet<3> ps = randomSet<3>(2000, 0, 0.5, 21u);
  std::mt19937 rng(22u);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 18000; ++k)  // walls in a slab far below the fluid
    ps.add(ParticleKind::Wall, VecD<3>(u(rng), u(rng), -2.0 - 0.5 * u(rng)), VecD<3>::Zero(), 1.0, 1.0, 0.0);
  for (double skin : {0.0, 0.1}) {
    NeighbourSearch<3> ns(0.1);
    ns.setSkin(skin * 0.1);
    ns.update(ps);
    double candidates = 0.0;
    for (std::size_t i = 0; i < ps.size(); ++i) candidates += ns.candidateCount(i);
    const double pairs = ns.pairCount(0, ps.size());
    ASSERT_GT(pairs, 20.0 * 2000);  // the fluid is dense enough to matter
    const double lists = (skin > 0 ? candidates + pairs : pairs) * sizeof(std::uint32_t) / ps.size();
    EXPECT_LT(ns.bytesPerParticle(), 1.3 * lists + 64.0) << "skin " << skin;
    EXPECT_GT(ns.bytesPerParticle(), lists) << "skin " << skin;
  }
}

TEST(NeighbourSearch, CellOrderKeepsBlocksAndIds) {
  ParticleSet<2> ps = randomSet<2>(800, 200, 1.0, 7u);
  const int f = ps.addField("Temperature");
  for (std::size_t i = 0; i < ps.size(); ++i) ps.fields.values(f)[i] = 1000.0 + ps.id[i];
  NeighbourSearch<2> ns(0.1);
  ns.update(ps);
  const auto order = ns.reorderPermutation(ps);
  std::vector<VecD<2>> before(ps.x);
  ps.permute(order);
  ASSERT_EQ(ps.fluidCount(), 800u);
  std::set<std::int64_t> fluid_ids;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    EXPECT_EQ(ps.x[i], before[ps.id[i]]);                  // positions travel with ids
    EXPECT_EQ(ps.fields.values(f)[i], 1000.0 + ps.id[i]);  // registered fields too
    if (i < 800) fluid_ids.insert(ps.id[i]);
  }
  EXPECT_EQ(fluid_ids.size(), 800u);
  EXPECT_LT(*fluid_ids.rbegin(), 800);  // the fluid block keeps the fluid particles
  // Cell order: the cell index never decreases along the fluid block.
  const auto& g = ns.grid();
  for (std::size_t i = 1; i < 800; ++i) EXPECT_LE(g.cellOf(ps.x[i - 1]), g.cellOf(ps.x[i]));
}

}  // namespace
}  // namespace splat
