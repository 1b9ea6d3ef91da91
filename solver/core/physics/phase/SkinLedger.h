#pragma once
// Who gave the frozen skin its solid, cell by cell (FrozenSkin.h).
//
// Why: a particle sliding over the cold substrate banks its deficit below the liquidus in the cells it
// passes and keeps its own mass. Its share of the skins' solid, b_i / L, is mass it no longer holds as
// liquid, so it must not exceed its mass m_i: a particle that has banked m_i L is solid. Without the
// ledger the skins can hold more solid than the liquid they came from: the torn 3D net of
// cases/ysz-3d-45deg.toml left partial skins in thousands of cells, and by 7 us they held the droplet's
// whole mass in solid while 4,070 of its 4,224 particles were liquid (docs/physics-models.md, "The 3D
// scene"). So each cell keeps each particle's contribution (by its stable id) and each particle the
// cells it gave to: a cell's skin that a particle takes realises its contributors' shares there
// (clearCell), a particle that stops takes back what it banked elsewhere (withdraw), and the liquid
// now over a cell can take a full particle's share there over (transferShare).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "common/StateArchive.h"

namespace splat {

class SkinLedger {
 public:
  void reset(std::size_t cells, std::size_t particles) {
    cell_.assign(cells, {});
    cells_of_.assign(particles, {});
    banked_.assign(particles, 0.0);
  }

  /// Particle `id` banks energy e (J; J/m in 2D) in `cell`.
  void add(std::size_t cell, std::size_t id, double e) {
    auto& shares = cell_[cell];
    auto it = std::find_if(shares.begin(), shares.end(), [&](const Share& s) { return s.id == id; });
    if (it == shares.end()) {
      shares.push_back({static_cast<std::uint32_t>(id), e});
      cells_of_[id].push_back(static_cast<std::uint32_t>(cell));
    } else {
      it->e += e;
    }
    banked_[id] += e;
  }

  /// The energy particle `id` has banked in skins that no particle has taken yet.
  double banked(std::size_t id) const { return banked_[id]; }

  /// A particle took the skin of `cell`: the contributors' shares there are realised.
  void clearCell(std::size_t cell) {
    for (const Share& s : cell_[cell]) {
      banked_[s.id] -= s.e;
      auto& of = cells_of_[s.id];
      of.erase(std::find(of.begin(), of.end(), static_cast<std::uint32_t>(cell)));
      if (of.empty()) banked_[s.id] = 0.0;  // no rounding residue on a particle that holds no share
    }
    cell_[cell].clear();
  }

  /// The cells in which particle `id` holds a share (a copy: transferShare changes them).
  std::vector<std::uint32_t> cellsOf(std::size_t id) const { return cells_of_[id]; }

  /// Particle `id`'s share in `cell` (0 if none).
  double shareOf(std::size_t cell, std::size_t id) const {
    for (const Share& s : cell_[cell])
      if (s.id == id) return s.e;
    return 0.0;
  }

  /// Particle `to` takes over particle `from`'s share in `cell` (the liquid now over the cell, which the
  /// solid there came from, FrozenSkin.h).
  void transferShare(std::size_t cell, std::size_t from, std::size_t to) {
    auto& shares = cell_[cell];
    auto src = std::find_if(shares.begin(), shares.end(), [&](const Share& s) { return s.id == from; });
    if (src == shares.end()) return;
    const double e = src->e;
    *src = shares.back();
    shares.pop_back();
    auto& of = cells_of_[from];
    of.erase(std::find(of.begin(), of.end(), static_cast<std::uint32_t>(cell)));
    banked_[from] = of.empty() ? 0.0 : banked_[from] - e;
    add(cell, to, e);
  }

  /// Particle `id` takes back everything it banked: `fromCell(cell, e)` for each share; returns the sum.
  template <class F>
  double withdraw(std::size_t id, F&& fromCell) {
    double total = 0.0;
    for (std::uint32_t c : cells_of_[id]) {
      auto& shares = cell_[c];
      auto it = std::find_if(shares.begin(), shares.end(), [&](const Share& s) { return s.id == id; });
      fromCell(static_cast<std::size_t>(c), it->e);
      total += it->e;
      *it = shares.back();
      shares.pop_back();
    }
    cells_of_[id].clear();
    banked_[id] = 0.0;
    return total;
  }

  void save(StateArchive& a, const std::string& prefix) const {
    std::vector<std::int64_t> keys;
    std::vector<double> energies;
    for (std::size_t c = 0; c < cell_.size(); ++c)
      for (const Share& s : cell_[c]) {
        keys.push_back(static_cast<std::int64_t>(c));
        keys.push_back(static_cast<std::int64_t>(s.id));
        energies.push_back(s.e);
      }
    a.putInts(prefix + "ledger_keys", keys);
    a.putDoubles(prefix + "ledger_energy", energies);
  }

  /// A checkpoint written before the ledger existed has none: its skins then have no contributors.
  void load(const StateArchive& a, const std::string& prefix) {
    reset(cell_.size(), banked_.size());
    if (!a.has(prefix + "ledger_keys")) return;
    const auto keys = a.ints(prefix + "ledger_keys");
    const auto energies = a.doubles(prefix + "ledger_energy");
    if (keys.size() != 2 * energies.size())
      throw StateError("state '" + prefix + "ledger_keys': " + std::to_string(keys.size()) + " values for " +
                       std::to_string(energies.size()) + " shares (2 each)");
    for (std::size_t k = 0; k < energies.size(); ++k) {
      const auto c = keys[2 * k], id = keys[2 * k + 1];
      if (c < 0 || static_cast<std::size_t>(c) >= cell_.size() || id < 0 ||
          static_cast<std::size_t>(id) >= banked_.size())
        throw StateError("state '" + prefix + "ledger_keys': share " + std::to_string(k) + " names cell " +
                         std::to_string(c) + " and particle " + std::to_string(id) + ", beyond the " +
                         std::to_string(cell_.size()) + " cells and " + std::to_string(banked_.size()) +
                         " fluid particles");
      add(static_cast<std::size_t>(c), static_cast<std::size_t>(id), energies[k]);
    }
  }

 private:
  struct Share {
    std::uint32_t id;
    double e;
  };
  std::vector<std::vector<Share>> cell_;              ///< each cell's contributions not yet taken
  std::vector<std::vector<std::uint32_t>> cells_of_;  ///< each particle's cells with a share of it
  std::vector<double> banked_;                        ///< each particle's sum over cells, J (J/m in 2D)
};

}  // namespace splat
