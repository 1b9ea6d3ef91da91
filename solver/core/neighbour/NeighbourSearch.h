#pragma once
// Cell-linked list with a counting sort into cell order, and packed per-particle neighbour lists
// (canonical order: ascending index) for the current positions at every update. Fluid particles see
// fluid and wall neighbours; wall particles see fluid neighbours only, unless wall-wall pairs are
// requested (conducting substrate).
// With a skin (setSkin, numerics.neighbour_skin; Verlet 1967) the cell search runs only now and then:
// it builds candidate lists out to support + skin, and each update filters them to the pairs closer
// than the support. The candidates hold every such pair as long as no particle has moved more than
// skin/2 since they were built (then no pair has closed by more than the skin); past that, or when the
// particles' order, retirement or the wall-wall setting changed, the cell search runs again. The
// filtered lists are the lists the cell search would give, in the same order, so no result depends on
// the skin or on when the candidates were built. Without a skin there are no candidates: the cell
// search writes the lists, at half the memory (the trade is measured in docs/performance.md).
// Lists are stored in blocks of PackedLists::kBlock particles, each block's lists packed in one array
// that keeps its capacity between updates: memory follows the pairs (a deep wall particle's empty list
// costs only its offset and count), and an update allocates nothing once the blocks have grown.
#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "neighbour/CellGrid.h"

namespace splat {

/// Per-particle index lists packed block by block: particle i's list is
/// block[i / kBlock][start[i] .. start[i] + count[i]).
struct PackedLists {
  static constexpr long kBlock = 256;  ///< particles per block (and per unit of parallel work)
  std::vector<std::vector<std::uint32_t>> block;
  std::vector<std::uint32_t> start;
  std::vector<int> count;

  /// Room for n particles' lists; the blocks keep their capacity.
  long resize(long n) {
    const long nblocks = (n + kBlock - 1) / kBlock;
    start.resize(n);
    count.resize(n);
    if (static_cast<long>(block.size()) < nblocks) block.resize(nblocks);
    return nblocks;
  }
  const std::uint32_t* of(std::size_t i) const { return block[i / kBlock].data() + start[i]; }
  /// Appends j to a block, growing it by a quarter when full (a vector's own doubling would leave up to
  /// half of a block unused).
  static void append(std::vector<std::uint32_t>& b, std::uint32_t j) {
    if (b.size() == b.capacity()) b.reserve(b.size() + b.size() / 4 + 256);
    b.push_back(j);
  }
  /// Fills the lists of n particles: list(i, out) appends particle i's entries to its block's array
  /// `out`. Blocks are shared out over the threads; each is filled in a local vector swapped in and out,
  /// since neighbouring blocks' vector headers share cache lines (filled in place, they cost 7 % at 2
  /// threads).
  template <class List>
  void fill(long n, List&& list) {
    const long nblocks = resize(n);
#pragma omp parallel for schedule(dynamic, 1)
    for (long b = 0; b < nblocks; ++b) {
      std::vector<std::uint32_t> out;
      out.swap(block[b]);
      out.clear();
      const long last = std::min(n, (b + 1) * kBlock);
      for (long i = b * kBlock; i < last; ++i) {
        start[i] = static_cast<std::uint32_t>(out.size());
        list(i, out);
        count[i] = static_cast<int>(out.size() - start[i]);
      }
      out.swap(block[b]);
    }
  }
  /// Bytes held: the blocks' capacity, offsets and counts.
  double bytes() const {
    double b = static_cast<double>(start.capacity() * sizeof(std::uint32_t) + count.capacity() * sizeof(int));
    for (const auto& v : block) b += static_cast<double>(v.capacity() * sizeof(std::uint32_t));
    return b;
  }
};

template <int D>
class NeighbourSearch {
 public:
  using Vec = VecD<D>;
  /// Most cell ranges one particle scans: fluid and wall blocks, (2 x 4 + 1)^D cells each.
  static constexpr int kMaxRanges = 2 * (D == 2 ? 81 : 729);

  explicit NeighbourSearch(double support) : grid_(support) {}

  CellGrid<D>& grid() { return grid_; }
  const CellGrid<D>& grid() const { return grid_; }
  void setWallWallPairs(bool on) {
    if (on != wall_wall_) built_skin_ = 0.0;
    wall_wall_ = on;
  }
  bool wallWallPairs() const { return wall_wall_; }
  /// The Verlet skin, m (0: the cell search at every update).
  void setSkin(double skin) {
    skin_ = std::max(0.0, skin);
    built_skin_ = 0.0;
  }
  /// Cell searches run and updates served from the candidate lists, since construction.
  long searches() const { return searches_; }
  long reuses() const { return reuses_; }

 private:
  /// Counting sort of fluid and wall particles into cells. A retired fluid particle
  /// (ParticleSet::retired) gets the sentinel cell cellCount(), which the sort leaves out: no cell
  /// range holds it, so no list can name it and the pair scan needs no test for it.
  void sortIntoCells(const ParticleSet<D>& ps, CellGrid<D>& grid) {
    const long n = static_cast<long>(ps.size());
    const long nf = static_cast<long>(ps.fluidCount());
    fitToParticles(grid, ps);
    cell_.resize(n);
    const auto retired_cell = static_cast<std::uint32_t>(grid.cellCount());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
      cell_[i] = i < nf && ps.retired[i] ? retired_cell : static_cast<std::uint32_t>(grid.cellOf(ps.x[i]));
    countingSort(cell_, grid.cellCount(), 0, nf, fluid_start_, fluid_sorted_);
    countingSort(cell_, grid.cellCount(), nf, n, wall_start_, wall_sorted_);
  }

  /// Builds the candidate lists of all particles for the current positions out to grid.support()
  /// (after sortIntoCells(ps, grid)). Each list is in canonical order, ascending particle index (fluid
  /// before wall), whatever the cell size or scan order: every pair sum then adds its terms in an
  /// order that depends on the particles alone, so a change to the search never changes a result. A
  /// retired fluid particle (ParticleSet::retired) has an empty list and is in none.
  void buildLists(const ParticleSet<D>& ps, const CellGrid<D>& grid, PackedLists& lists) {
    const long n = static_cast<long>(ps.size());
    const long nf = static_cast<long>(ps.fluidCount());
    const double s2 = grid.support() * grid.support();
    const bool row0 = !grid.periodic(0);  // axis-0 rows contiguous (see below)
    const int n0 = grid.cells(0);
    const int reach = grid.cellsPerSupport();
    lists.fill(n, [&](long i, std::vector<std::uint32_t>& out) {
      const bool fluid = i < nf;
      if (fluid && ps.retired[i]) return;  // out of the flow: neither sees nor is seen
      const Vec xi = ps.x[i];
      const auto ci = grid.coords(xi);
      // The ranges of the sorted arrays to scan: rows of cells along axis 0 are consecutive, so
      // one range per row ((2 reach + 1)^(D-1) rows) unless axis 0 is periodic (then one per
      // cell). Fluid ranges first, then wall ranges: in a list of particles kept in cell order
      // that is already ascending, and the sort below has little to do.
      std::array<std::uint32_t, 2 * kMaxRanges> range;
      int nr = 0;
      auto collect = [&](const std::vector<std::uint32_t>& start) {
        forEachRow(reach, [&](const std::array<int, D>& off) {
          if (row0) {
            const long cell = grid.neighbourCell(ci, off);
            if (cell < 0) return;
            const long first = cell - std::min(ci[0], reach), end = cell + std::min(n0 - 1 - ci[0], reach);
            range[2 * nr] = start[first];
            range[2 * nr + 1] = start[end + 1];
            ++nr;
            return;
          }
          std::array<int, D> o = off;
          for (o[0] = -reach; o[0] <= reach; ++o[0]) {
            const long cell = grid.neighbourCell(ci, o);
            if (cell < 0) continue;
            range[2 * nr] = start[cell];
            range[2 * nr + 1] = start[cell + 1];
            ++nr;
          }
        });
      };
      collect(fluid_start_);
      const int nr_fluid = nr;
      if (fluid || wall_wall_) collect(wall_start_);
      for (int r = 0; r < nr; ++r) {
        const std::uint32_t* sorted = r < nr_fluid ? fluid_sorted_.data() : wall_sorted_.data();
        for (std::uint32_t q = range[2 * r]; q < range[2 * r + 1]; ++q) {
          const std::uint32_t j = sorted[q];
          const Vec d = grid.separation(xi, ps.x[j]);
          if (d.squaredNorm() < s2 && j != static_cast<std::uint32_t>(i)) PackedLists::append(out, j);
        }
      }
      const std::size_t first = lists.start[i];
      insertionSort(out.data() + first, static_cast<int>(out.size() - first));
    });
  }

  /// The candidates filtered to the pairs closer than the support, in their (ascending) order.
  /// (Retired particles need no test: a retirement since the candidates were built rebuilds them.)
  void filterCandidates(const ParticleSet<D>& ps) {
    const double s2 = grid_.support() * grid_.support();
    list_.fill(static_cast<long>(ps.size()), [&](long i, std::vector<std::uint32_t>& out) {
      const Vec xi = ps.x[i];
      const std::uint32_t* c = cand_.of(i);
      for (int q = 0; q < cand_.count[i]; ++q)
        if (grid_.separation(xi, ps.x[c[q]]).squaredNorm() < s2) PackedLists::append(out, c[q]);
    });
  }

  /// The skin, shrunk where a periodic axis holds too few wide cells for the scan to see each cell once
  /// (2 reach + 1); 0 where even the support alone leaves no room.
  double usableSkin() const {
    double skin = skin_;
    const int reach = grid_.cellsPerSupport();
    for (int a = 0; a < D; ++a)
      if (grid_.periodic(a)) {
        const double widest = grid_.periodLength(a) / (2 * reach + 1) * reach;  // support + skin at most
        skin = std::min(skin, 0.999 * (widest - grid_.support()));
      }
    return skin > 0.0 ? skin : 0.0;
  }

  /// Whether the candidates still hold every pair: the same particles in the same order, none
  /// retired or returned, none moved more than skin/2 since they were built.
  bool candidatesHold(const ParticleSet<D>& ps, double skin) const {
    const long n = static_cast<long>(ps.size());
    if (skin != built_skin_ || n != static_cast<long>(ref_x_.size()) || ps.fluidCount() != ref_fluid_)
      return false;
    const double h2 = 0.25 * skin * skin;
    bool hold = true;
#pragma omp parallel for schedule(static) reduction(&& : hold)
    for (long i = 0; i < n; ++i)
      hold = hold && ps.id[i] == ref_id_[i] && ps.retired[i] == ref_retired_[i] &&
             grid_.separation(ps.x[i], ref_x_[i]).squaredNorm() < h2;
    return hold;
  }

 public:
  /// The lists for the current positions: the cell search (sort into cells, then build the lists),
  /// or, with a skin, the candidates filtered when they still hold (see the file's head).
  void update(const ParticleSet<D>& ps) {
    const double skin = usableSkin();
    if (skin <= 0.0) {
      sortIntoCells(ps, grid_);
      buildLists(ps, grid_, list_);
      built_skin_ = 0.0;
      ++searches_;
      return;
    }
    if (candidatesHold(ps, skin)) {
      filterCandidates(ps);
      ++reuses_;
      return;
    }
    CellGrid<D> wide = gridWithPeriods(grid_.support() + skin);
    wide.setCellsPerSupport(grid_.cellsPerSupport());
    sortIntoCells(ps, wide);
    buildLists(ps, wide, cand_);
    ref_x_ = ps.x;
    ref_id_ = ps.id;
    ref_retired_ = ps.retired;
    ref_fluid_ = ps.fluidCount();
    built_skin_ = skin;
    filterCandidates(ps);
    ++searches_;
  }

  int count(std::size_t i) const { return list_.count[i]; }
  const std::uint32_t* neighbours(std::size_t i) const { return list_.of(i); }
  /// The candidates the lists were filtered from (with a skin; else the lists themselves).
  int candidateCount(std::size_t i) const { return built_skin_ > 0.0 ? cand_.count[i] : list_.count[i]; }
  /// Ordered pairs stored (sum of list lengths).
  double pairCount(std::size_t first, std::size_t last) const {
    double s = 0;
    for (std::size_t i = first; i < last; ++i) s += list_.count[i];
    return s;
  }

  /// The permutation that re-sorts particles (numerics.reorder_interval): fluid block, then wall
  /// block, each in the cell order of a grid of cells one kernel support wide over the particles'
  /// bounding box, stable within a cell. It does not depend on the search's own cell size, so
  /// neither do particle indices nor (with the canonical lists) any result.
  std::vector<std::uint32_t> reorderPermutation(const ParticleSet<D>& ps) const {
    CellGrid<D> g = gridWithPeriods(grid_.support());
    const long n = static_cast<long>(ps.size()), nf = static_cast<long>(ps.fluidCount());
    fitToParticles(g, ps);
    std::vector<std::uint32_t> cell(n), order;
    order.reserve(n);
    for (long i = 0; i < n; ++i) cell[i] = static_cast<std::uint32_t>(g.cellOf(ps.x[i]));
    for (auto [first, last] : {std::pair<long, long>{0, nf}, std::pair<long, long>{nf, n}}) {
      std::vector<std::uint32_t> start, sorted;
      countingSort(cell, g.cellCount(), first, last, start, sorted);
      order.insert(order.end(), sorted.begin(), sorted.end());
    }
    return order;
  }

  /// The search's memory per particle: the lists and, with a skin, the candidates (their blocks'
  /// capacity, offsets and counts), each particle's cell, the sorted cell arrays, and the positions, ids
  /// and retirement the candidates were built for.
  double bytesPerParticle() const {
    const double n = std::max<double>(1.0, static_cast<double>(list_.start.size()));
    double per = (list_.bytes() + cand_.bytes()) / n + 3 * sizeof(std::uint32_t);
    if (built_skin_ > 0.0) per += sizeof(Vec) + sizeof(std::int64_t) + 1;
    return per;
  }

 private:
  /// A grid of cells `support` wide with this search's periodic axes.
  CellGrid<D> gridWithPeriods(double support) const {
    CellGrid<D> g(support);
    for (int a = 0; a < D; ++a)
      if (grid_.periodic(a)) g.setPeriodic(a, grid_.periodLow(a), grid_.periodLow(a) + grid_.periodLength(a));
    return g;
  }
  /// Fits a grid over the particles' bounding box (the origin of cell indices).
  static void fitToParticles(CellGrid<D>& g, const ParticleSet<D>& ps) {
    Vec lo = Vec::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      lo = lo.cwiseMin(ps.x[i]);
      hi = hi.cwiseMax(ps.x[i]);
    }
    if (ps.size() == 0) lo = hi = Vec::Zero();
    g.fit(lo, hi);
  }
  /// Offsets (0, o1[, o2]) of the rows of neighbour cells along axis 0, |o| <= reach.
  template <class F>
  static void forEachRow(int reach, F&& f) {
    std::array<int, D> off{};
    if constexpr (D == 2) {
      for (off[1] = -reach; off[1] <= reach; ++off[1]) f(off);
    } else {
      for (off[2] = -reach; off[2] <= reach; ++off[2])
        for (off[1] = -reach; off[1] <= reach; ++off[1]) f(off);
    }
  }
  /// Ascending order; the lists come out (nearly) sorted, so this is close to one pass.
  static void insertionSort(std::uint32_t* a, int n) {
    for (int k = 1; k < n; ++k) {
      const std::uint32_t v = a[k];
      int m = k - 1;
      if (a[m] <= v) continue;
      while (m >= 0 && a[m] > v) {
        a[m + 1] = a[m];
        --m;
      }
      a[m + 1] = v;
    }
  }
  static void countingSort(const std::vector<std::uint32_t>& cell, long nc, long first, long last,
                           std::vector<std::uint32_t>& start, std::vector<std::uint32_t>& sorted) {
    // cell[i] == nc: retired (sortIntoCells), in no cell.
    start.assign(nc + 1, 0);
    for (long i = first; i < last; ++i)
      if (cell[i] < static_cast<std::uint32_t>(nc)) ++start[cell[i] + 1];
    for (long c = 0; c < nc; ++c) start[c + 1] += start[c];
    sorted.resize(start[nc]);
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (long i = first; i < last; ++i)
      if (cell[i] < static_cast<std::uint32_t>(nc)) sorted[fill[cell[i]]++] = static_cast<std::uint32_t>(i);
  }

  CellGrid<D> grid_;
  bool wall_wall_ = false;
  double skin_ = 0.0;
  // The candidate lists (skin > 0) and the particles they were built for.
  PackedLists cand_;
  std::vector<Vec> ref_x_;
  std::vector<std::int64_t> ref_id_;
  std::vector<std::uint8_t> ref_retired_;
  std::size_t ref_fluid_ = 0;
  double built_skin_ = 0.0;  ///< the skin the candidates were built with (0: none built)
  long searches_ = 0, reuses_ = 0;
  std::vector<std::uint32_t> cell_;
  std::vector<std::uint32_t> fluid_start_, fluid_sorted_, wall_start_, wall_sorted_;
  PackedLists list_;  ///< the neighbour lists, closer than the support
};

}  // namespace splat
