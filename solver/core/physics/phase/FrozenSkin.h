#pragma once
// The frozen skin on the substrate (physics.contact_freezing = "skin"; docs/physics-models.md,
// "Freezing at the contact").
//
// Why: the solid a liquid forms on a cold wall stays on the wall; the liquid slides on over it. A
// particle in wall contact (centre below dx) is a whole slab of thickness dx, so with the enthalpy rule
// alone the solid it forms rides along with it: a lamella's first row slides at the lamella's speed,
// its particles are the ones that touched first, and they freeze at the lamella tip about 1.5 us after
// the contact (the Neumann front s = 2 lambda sqrt(alpha_s t) reaches dx = 1.5 um at 1.6 us), where
// their solid ramps the rest of the lamella off the wall. On the substrate, the local contact time
// decides instead: the skin is thickest where the liquid arrived first, thin at the contact line.
//
// The closure: the substrate's surface is cut into cells of dx (dx^2 in 3D) under the fluid. An
// unfrozen fluid particle in wall contact whose energy drops below the liquidus u_l = c_s T_m + L (the
// heat the wall conduction takes from it, EnergyEquation.h) keeps u_l; the deficit m (u_l - u) goes into
// the skin of the cell under it (E_c, J; J/m in 2D). The skin's solid mass is E_c / L. Once it holds
// physics.skin_anchor_fraction of a particle's mass (default 1: the skin is a particle's worth of solid;
// 0.5: the front has passed a first-row centre), the unfrozen contact particle nearest the cell's centre
// takes the skin (u -= E_c / m) and stops there for good (anchored: particles.frozen, velocity 0 and its
// kinetic energy to heat as for any freezing; released only if it melts completely). The cell's frozen
// layer then reaches that particle's top, and the particles less than dx above it are the cell's contact
// particles: the next skin banks in the same cell, so the front stays in the cell row after row. Mass:
// each skin records who gave it (SkinLedger.h); a particle banks at most its own mass's worth, m L, then
// hands its shares to the liquid over their cells or, where none has room, stops, solid, and takes them
// back (handOver, stop). Energy:
// the skins' deficit counts in Diagnostics.internal_energy and their solid mass in solid_fraction, so the
// budget stays closed. Exported: "FrozenSkin" on the substrate's top row, the skin thickness
// E_c / (rho0 L dx^(D-1)), m.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "physics/PhysicsModel.h"
#include "physics/heat/ThermalFields.h"
#include "physics/phase/EnthalpyRule.h"
#include "physics/phase/SkinLedger.h"
#include "scene/SubstrateSlab.h"

namespace splat {

template <int D, class K>
class FrozenSkin final : public PhysicsModel<D, K> {
 public:
  using Context = ModelContext<D, K>;
  using Vec = VecD<D>;

  explicit FrozenSkin(const Case& c)
      : rule_(EnthalpyRule::of(c.material, true)),
        latent_(c.material.latent_heat),
        dx_(c.numerics.spacing),
        anchor_(c.physics.skin_anchor_fraction),
        half_(substrateHalfExtent(c)) {
    for (int a = 0; a < D - 1; ++a)
      n_[a] = std::max(1, static_cast<int>(std::ceil(2.0 * half_[a] / dx_ - 1e-9)));
  }

  std::string name() const override { return "phase/frozen_skin"; }

  void initialise(Context& ctx) override {
    auto& ps = ctx.particles;
    f_ = ThermalFields::find(ps);
    skin_field_ = ps.addField("FrozenSkin", 0.0);
    anchored_ = ps.addField("Anchored", 0.0, 1, ArrayType::Int32, false);
    std::size_t cells = 1;
    for (int a = 0; a < D - 1; ++a) cells *= static_cast<std::size_t>(n_[a]);
    skin_.assign(cells, 0.0);
    top_.assign(cells, 0.0);
    ledger_.reset(cells, ps.fluidCount());
    for (std::size_t i = 0; i < ps.fluidCount(); ++i)
      if (ps.id[i] < 0 || static_cast<std::size_t>(ps.id[i]) >= ps.fluidCount())
        throw std::logic_error("FrozenSkin: fluid particle ids must be 0 .. fluid count - 1");
    rho0_ = ctx.eos.rho0();
    cell_mass_ = rho0_ * std::pow(dx_, D);  // a lattice particle's mass
  }

  /// After the energy kick (this model comes after EnergyEquation): bank the contact particles'
  /// deficit below the liquidus, hand full skins to the particle over them, and stop the particles
  /// whose banked share reached their own mass (SkinLedger.h).
  void kick(Context& ctx, double) override {
    auto& ps = ctx.particles;
    auto& u = ps.fields.values(f_.u);
    auto& anc = ps.fields.values(anchored_);
    const double ul = rule_.liquidusEnergy();
    const std::size_t nf = ps.fluidCount();
    bool any_full = false;
    stopping_.clear();
    columns_built_ = false;
    for (std::size_t i = 0; i < nf; ++i) {
      if (anc[i] != 0.0 && u[i] >= ul) anc[i] = 0.0;  // melted completely: free again
      const auto id = static_cast<std::size_t>(ps.id[i]);
      if (ps.frozen[i] || anc[i] != 0.0) {
        // Frozen by another rule (solid as wall, the quiescent freeze) with a share in the skins: it is
        // solid where it is, so it takes its share back. An ejected particle keeps its share (it does
        // not conduct, so it stays at the liquidus with the rest of its mass liquid).
        if (!ps.retired[i] && ledger_.banked(id) > 0.0) stopping_.push_back(i);
        continue;
      }
      if (u[i] >= ul) continue;
      const long c = contactCell(ps.x[i]);
      if (c < 0) continue;
      const double deficit = ps.m[i] * (ul - u[i]);
      double room = std::max(0.0, ps.m[i] * latent_ - ledger_.banked(id));  // its liquid's latent heat
      if (deficit > room && handOver(ctx, i)) room = std::max(0.0, ps.m[i] * latent_ - ledger_.banked(id));
      const double give = std::min(deficit, room);
      skin_[c] += give;
      ledger_.add(static_cast<std::size_t>(c), id, give);
      u[i] = ul - (deficit - give) / ps.m[i];
      f_.setState(ps, i, {rule_.temperature(ul), 1.0, Phase::Liquid});  // f = 1: its solid is the skin
      any_full = any_full || skin_[c] >= anchor_ * cell_mass_ * latent_;
      if (give < deficit || ledger_.banked(id) >= (1.0 - 1e-12) * ps.m[i] * latent_) stopping_.push_back(i);
    }
    if (any_full) anchorFullSkins(ps);
    for (std::size_t i : stopping_) stop(ps, i);
  }

  void beforeForces(Context& ctx) override { exportSkin(ctx.particles); }

  void saveState(StateArchive& a, const std::string& prefix) const override {
    a.putDoubles(prefix + "skin", skin_);
    a.putDoubles(prefix + "top", top_);
    ledger_.save(a, prefix);
  }
  void loadState(const StateArchive& a, const std::string& prefix) override {
    a.doublesInto(prefix + "skin", skin_.data(), skin_.size());
    a.doublesInto(prefix + "top", top_.data(), top_.size());
    ledger_.load(a, prefix);
  }

  void diagnostics(const Context&, Diagnostics& d) const override {
    double e = 0.0;
    for (double s : skin_) e += s;
    d.internal_energy -= e;  // the skin's solid is droplet material below the liquidus
    if (d.mass > 0) {
      const double solid = std::min(e / latent_ / d.mass, d.mushy_fraction + d.liquid_fraction);
      d.solid_fraction += solid;
      const double from_mushy = std::min(solid, d.mushy_fraction);
      d.mushy_fraction -= from_mushy;
      d.liquid_fraction -= solid - from_mushy;
    }
  }

 private:
  /// The surface cell under x (over the footprint), or -1.
  long cellOf(const Vec& x) const {
    long c = 0;
    for (int a = D - 2; a >= 0; --a) {
      const long k = static_cast<long>(std::floor((x[a] + half_[a]) / dx_));
      if (k < 0 || k >= n_[a]) return -1;
      c = c * n_[a] + k;
    }
    return c;
  }

  /// The cell of a fluid particle in contact with its frozen layer (centre less than dx above the
  /// layer's top: the substrate, or the particles anchored in that cell), or -1.
  long contactCell(const Vec& x) const {
    const long c = cellOf(x);
    return c >= 0 && x[D - 1] < top_[c] + dx_ ? c : -1;
  }

  /// Lateral centre of cell c, component a.
  double cellCentre(long c, int a) const {
    long k = c;
    for (int b = 0; b < a; ++b) k /= n_[b];
    return -half_[a] + (static_cast<double>(k % n_[a]) + 0.5) * dx_;
  }

  /// Each full skin (skin_anchor_fraction of a particle's solid) goes to the unfrozen contact particle
  /// nearest the centre of its cell's next row.
  void anchorFullSkins(ParticleSet<D>& ps) {
    auto& u = ps.fields.values(f_.u);
    auto& anc = ps.fields.values(anchored_);
    const std::size_t nf = ps.fluidCount();
    const double full = anchor_ * cell_mass_ * latent_;
    best_.assign(skin_.size(), std::numeric_limits<std::uint32_t>::max());
    dist_.assign(skin_.size(), std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < nf; ++i) {
      if (ps.frozen[i] || anc[i] != 0.0) continue;
      const long c = contactCell(ps.x[i]);
      if (c < 0 || skin_[c] < full) continue;
      const double dz = ps.x[i][D - 1] - (top_[c] + 0.5 * dx_);
      double r2 = dz * dz;
      for (int a = 0; a < D - 1; ++a) r2 += std::pow(ps.x[i][a] - cellCentre(c, a), 2);
      if (r2 < dist_[c]) dist_[c] = r2, best_[c] = static_cast<std::uint32_t>(i);
    }
    for (std::size_t c = 0; c < skin_.size(); ++c) {
      const std::uint32_t i = best_[c];
      if (i == std::numeric_limits<std::uint32_t>::max()) continue;
      u[i] -= skin_[c] / ps.m[i] - 0.5 * ps.v[i].squaredNorm();  // its kinetic energy stays as heat
      skin_[c] = 0.0;
      ledger_.clearCell(c);
      if (ledger_.banked(static_cast<std::size_t>(ps.id[i])) > 0.0)
        stopping_.push_back(i);  // its other shares
      ps.v[i].setZero();
      ps.frozen[i] = 1;
      anc[i] = 1.0;
      f_.setState(ps, i, rule_.state(u[i]));
      top_[c] = std::max(top_[c], ps.x[i][D - 1] + 0.5 * dx_);
    }
  }

  /// A contact particle that has banked (nearly) its own mass hands each of its shares to the unfrozen
  /// particle now over that share's cell with the most room, if one has room for it; true if it handed any.
  /// Why: at dx above the no-slip layer, a lamella's first row slides with the lamella, and its tip
  /// particles stay in contact for the whole spreading, while on the substrate the solid of a cell comes
  /// from the liquid over it (no slip: the contact line's liquid is laid down from the rim and freezes
  /// where it lies). Stopping the first row at its own mass's worth froze the 2D reference case's
  /// lamella tip at 2 us, and the lamella ramped off it. A film with no liquid to spare over its cells
  /// (the thin 3D net, a film one particle thick) stops where it is.
  bool handOver(Context& ctx, std::size_t i) {
    auto& ps = ctx.particles;
    const std::size_t id = static_cast<std::size_t>(ps.id[i]);
    if (ledger_.banked(id) <= 0.0) return false;
    if (!columns_built_) buildColumns(ps);
    bool any = false;
    for (std::uint32_t c : ledger_.cellsOf(id)) {
      const double e = ledger_.shareOf(c, id);
      double best_room = e;
      std::size_t best = ps.fluidCount();
      for (std::size_t k = column_start_[c]; k < column_start_[c + 1]; ++k) {
        const std::size_t j = column_[k];
        if (j == i) continue;
        const double room = ps.m[j] * latent_ - ledger_.banked(static_cast<std::size_t>(ps.id[j]));
        if (room >= best_room) best_room = room, best = j;
      }
      if (best == ps.fluidCount()) continue;
      ledger_.transferShare(c, id, static_cast<std::size_t>(ps.id[best]));
      any = true;
    }
    return any;
  }

  /// The unfrozen, unanchored fluid particles over each surface cell, at any height (counting sort): the
  /// column a cell's solid can come from.
  void buildColumns(const ParticleSet<D>& ps) {
    const auto& anc = ps.fields.values(anchored_);
    const std::size_t nf = ps.fluidCount();
    column_start_.assign(skin_.size() + 1, 0);
    column_of_.assign(nf, -1);
    for (std::size_t i = 0; i < nf; ++i) {
      if (ps.frozen[i] || ps.retired[i] || anc[i] != 0.0) continue;
      column_of_[i] = cellOf(ps.x[i]);
      if (column_of_[i] >= 0) ++column_start_[static_cast<std::size_t>(column_of_[i]) + 1];
    }
    for (std::size_t c = 0; c < skin_.size(); ++c) column_start_[c + 1] += column_start_[c];
    column_.resize(column_start_.back());
    std::vector<std::size_t> fill(column_start_.begin(), column_start_.end() - 1);
    for (std::size_t i = 0; i < nf; ++i)
      if (column_of_[i] >= 0) column_[fill[static_cast<std::size_t>(column_of_[i])]++] = i;
    columns_built_ = true;
  }

  /// Particle i is solid where it is: it takes back its shares of the skins (its kinetic energy to heat,
  /// as for any freezing) and, in wall contact, is anchored in its cell. Repeats are harmless.
  void stop(ParticleSet<D>& ps, std::size_t i) {
    auto& u = ps.fields.values(f_.u);
    auto& anc = ps.fields.values(anchored_);
    const double e = ledger_.withdraw(static_cast<std::size_t>(ps.id[i]),
                                      [&](std::size_t c, double share) { skin_[c] -= share; });
    u[i] -= e / ps.m[i];
    if (!ps.frozen[i]) {
      u[i] += 0.5 * ps.v[i].squaredNorm();
      ps.v[i].setZero();
      ps.frozen[i] = 1;
    }
    const long c = contactCell(ps.x[i]);
    if (c >= 0 && anc[i] == 0.0) {
      anc[i] = 1.0;
      top_[c] = std::max(top_[c], ps.x[i][D - 1] + 0.5 * dx_);
    }
    f_.setState(ps, i, rule_.state(u[i]));
  }

  /// The skin thickness on the top row of substrate particles (centres between -dx and 0).
  void exportSkin(ParticleSet<D>& ps) const {
    auto& out = ps.fields.values(skin_field_);
    const double per_energy = 1.0 / (rho0_ * latent_ * std::pow(dx_, D - 1));
    for (std::size_t j = ps.fluidCount(); j < ps.size(); ++j) {
      if (ps.x[j][D - 1] < -dx_) continue;
      const Vec& probe = ps.x[j];
      const long c = cellOf(probe);
      out[j] = c < 0 ? 0.0 : skin_[c] * per_energy;
    }
  }

  EnthalpyRule rule_;
  double latent_, dx_;
  double anchor_;  ///< solid fraction of a particle a skin reaches before a particle takes it
  std::array<double, 2> half_;
  int n_[2] = {1, 1};
  double rho0_ = 1.0, cell_mass_ = 1.0;
  ThermalFields f_;
  int skin_field_ = -1, anchored_ = -1;
  std::vector<double> skin_;  ///< deficit below the liquidus held by each surface cell, J (J/m in 2D)
  std::vector<double> top_;   ///< top of each cell's frozen layer (its highest anchored particle + dx/2), m
  SkinLedger ledger_;         ///< who banked each skin's solid
  std::vector<std::size_t> stopping_;               ///< particles to stop at the end of this kick
  bool columns_built_ = false;                      ///< column_ holds this kick's positions
  std::vector<std::size_t> column_start_, column_;  ///< the particles over each cell (CSR)
  std::vector<long> column_of_;
  std::vector<std::uint32_t> best_;
  std::vector<double> dist_;
};

}  // namespace splat
