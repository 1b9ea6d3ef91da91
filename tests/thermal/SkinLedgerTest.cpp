// The frozen skin's ledger (physics/phase/SkinLedger.h): every share is one particle's, in one cell, and
// the sums follow every move exactly; the checkpoint form gives the same ledger back.
#include <gtest/gtest.h>

#include "physics/phase/SkinLedger.h"

namespace splat {
namespace {

/// The ledger's particle sums and its cell sums, from shareOf, which reads the cells.
double cellSum(const SkinLedger& l, std::size_t cell, std::size_t particles) {
  double s = 0.0;
  for (std::size_t id = 0; id < particles; ++id) s += l.shareOf(cell, id);
  return s;
}

TEST(SkinLedger, SharesMoveBetweenParticlesAndCellsExactly) {
  SkinLedger l;
  l.reset(4, 3);
  l.add(0, 0, 1.0);
  l.add(1, 0, 2.0);
  l.add(1, 0, 0.5);  // the same particle and cell: one share
  l.add(1, 1, 4.0);
  l.add(2, 2, 8.0);
  EXPECT_DOUBLE_EQ(l.banked(0), 3.5);
  EXPECT_DOUBLE_EQ(l.shareOf(1, 0), 2.5);
  EXPECT_EQ(l.cellsOf(0).size(), 2u);

  l.transferShare(1, 0, 1);  // particle 1 takes particle 0's share in cell 1: merged with its own
  EXPECT_DOUBLE_EQ(l.banked(0), 1.0);
  EXPECT_DOUBLE_EQ(l.banked(1), 6.5);
  EXPECT_DOUBLE_EQ(l.shareOf(1, 1), 6.5);
  EXPECT_DOUBLE_EQ(l.shareOf(1, 0), 0.0);
  EXPECT_EQ(l.cellsOf(0), std::vector<std::uint32_t>{0});

  l.transferShare(0, 0, 2);  // into a cell where particle 2 had none
  EXPECT_DOUBLE_EQ(l.banked(0), 0.0);
  EXPECT_TRUE(l.cellsOf(0).empty());
  EXPECT_DOUBLE_EQ(l.banked(2), 9.0);

  l.clearCell(1);  // a particle took cell 1's skin: particle 1's share there is realised
  EXPECT_DOUBLE_EQ(l.banked(1), 0.0);
  EXPECT_DOUBLE_EQ(cellSum(l, 1, 3), 0.0);

  double from_cells = 0.0;
  int calls = 0;
  const double back = l.withdraw(2, [&](std::size_t, double e) { from_cells += e, ++calls; });
  EXPECT_DOUBLE_EQ(back, 9.0);
  EXPECT_DOUBLE_EQ(from_cells, 9.0);
  EXPECT_EQ(calls, 2);  // cells 0 and 2
  EXPECT_DOUBLE_EQ(l.banked(2), 0.0);
  for (std::size_t c = 0; c < 4; ++c) EXPECT_DOUBLE_EQ(cellSum(l, c, 3), 0.0) << "cell " << c;
}

TEST(SkinLedger, TheCheckpointFormGivesTheSameLedgerBack) {
  SkinLedger a;
  a.reset(5, 4);
  a.add(0, 3, 0.25);
  a.add(4, 3, 1.0 / 3.0);
  a.add(4, 1, 7.0);
  a.add(2, 0, 1e-30);
  StateArchive s;
  a.save(s, "m/");
  SkinLedger b;
  b.reset(5, 4);
  b.load(StateArchive::parse(s.serialise(), "test"), "m/");
  for (std::size_t id = 0; id < 4; ++id) {
    EXPECT_EQ(b.banked(id), a.banked(id)) << "particle " << id;  // bit for bit
    for (std::size_t c = 0; c < 5; ++c) EXPECT_EQ(b.shareOf(c, id), a.shareOf(c, id));
  }

  StateArchive old;  // a checkpoint from before the ledger: its skins have no contributors
  b.load(old, "m/");
  for (std::size_t id = 0; id < 4; ++id) EXPECT_EQ(b.banked(id), 0.0);

  StateArchive bad;  // a share naming a particle beyond the fluid
  bad.putInts("m/ledger_keys", {1, 9});
  bad.putDoubles("m/ledger_energy", std::vector<double>{1.0});
  EXPECT_THROW(b.load(bad, "m/"), StateError);
}

}  // namespace
}  // namespace splat
