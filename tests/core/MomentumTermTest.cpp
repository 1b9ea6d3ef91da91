// The momentum equation's term fold (physics/hydro/MomentumEquation.h): each term's contribution
// equals its brute-force pair sum, a term the case leaves off adds nothing, and a new term written
// outside the core joins the same single pass by its place in the term list.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>

#include "PhysicsScenes.h"
#include "case/CaseReader.h"
#include "kernel/WendlandC2.h"
#include "physics/PairLoop.h"
#include "physics/hydro/MomentumEquation.h"

namespace splat {
namespace {

using K = WendlandC2<2>;

/// A test-only term: a_i += c x_ij W_ij over fluid pairs (any law would do; this one is simple to sum by
/// hand).
template <int D, class Kern>
class LinearPairSpring : public MomentumTerm<D> {
 public:
  void configure(const Case&, const TaitEos&, const Kern& kernel) {
    this->on = true;
    kernel_ = kernel;
  }
  void prepare(const MomentumInputs<D>&) {}
  void pair(const MomentumPair<D>& p, double&, VecD<D>& acc) const {
    if (!p.wall) acc += (coefficient * kernel_.W(p.r)) * p.d;
  }
  static constexpr double coefficient = 3.0e4;

 private:
  Kern kernel_{1.0};
};

struct Cloud {
  Case c = testing::hydroCase(2, 1e-3, 1000.0, 1e-3);
  K kernel{1.3e-3};
  TaitEos eos{1000.0, 10.0, 7.0, 0.0};
  ParticleSet<2> ps;
  NeighbourSearch<2> search{kernel.support()};
  Cloud() {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> jitter(-0.2e-3, 0.2e-3), speed(-0.5, 0.5);
    for (int a = 0; a < 20; ++a)
      for (int b = 0; b < 20; ++b) {
        const VecD<2> x(a * 1e-3 + jitter(rng), b * 1e-3 + jitter(rng)), v(speed(rng), speed(rng));
        ps.add(ParticleKind::Fluid, x, v, 1e-3, 1000.0 + 20.0 * jitter(rng) / 1e-3, 1e-3);
      }
    for (std::size_t i = 0; i < ps.size(); ++i) ps.p[i] = eos.pressure(ps.rho[i]);
    search.update(ps);
  }
};

TEST(MomentumTerms, PressureAndArtificialViscosityEqualTheirBruteForceSums) {
  Cloud s;
  s.c.numerics.viscosity = ViscosityModel::None;
  s.c.numerics.artificial_viscosity_alpha = 0.1;
  MomentumEquation<2, K> momentum;
  momentum.configure(s.c, s.eos, s.kernel, VecD<2>::Zero());
  ASSERT_TRUE(momentum.isOn<SymmetricPressure>());
  ASSERT_TRUE(momentum.isOn<ArtificialViscosity>());
  ASSERT_FALSE(momentum.isOn<MorrisViscosity>());
  const PairLoop<2> loop(s.ps, s.search);
  momentum.evaluate(s.ps, loop, s.kernel, MomentumInputs<2>{s.ps, nullptr});
  const double h = s.kernel.h(), eta2 = 0.01 * h * h, c0 = s.eos.soundSpeed();
  double worst = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < s.ps.size(); ++i) {
    VecD<2> a = VecD<2>::Zero();
    for (std::size_t j = 0; j < s.ps.size(); ++j) {
      const VecD<2> d = s.ps.x[i] - s.ps.x[j];
      const double r = d.norm();
      if (j == i || r >= s.kernel.support()) continue;
      const VecD<2> gradW = s.kernel.gradFactor(r) * d;
      double pi = s.ps.p[i] / (s.ps.rho[i] * s.ps.rho[i]) + s.ps.p[j] / (s.ps.rho[j] * s.ps.rho[j]);
      const double vr = (s.ps.v[i] - s.ps.v[j]).dot(d);
      if (vr < 0) {
        const double mu = h * vr / (r * r + eta2);
        pi += -0.1 * c0 * mu / (0.5 * (s.ps.rho[i] + s.ps.rho[j]));
      }
      a -= s.ps.m[j] * pi * gradW;
    }
    worst = std::max(worst, (a - s.ps.a[i]).norm());
    scale = std::max(scale, a.norm());
  }
  EXPECT_GT(scale, 1.0);
  EXPECT_LT(worst, 1e-12 * scale);
}

// The Riemann pressure term (RiemannPressure.h) against its pair sum written from Zhang, Hu & Adams
// (2017): P* = (rho_j p_i + rho_i p_j)/(rho_i + rho_j) + rho_i rho_j/(rho_i + rho_j) c0 u beta, u the
// approach speed along the pair line, beta = min(3 max(u, 0)/c0, 1); a_i = -sum m_j 2 P*/(rho_i rho_j)
// grad W. The pair law is antisymmetric, so the total momentum is unchanged, and the jump only removes
// kinetic energy: sum m_i v_i . (a_riemann - a_symmetric) < 0 (a wrong sign of u or of the jump adds it).
TEST(MomentumTerms, RiemannPressureEqualsItsPairSumConservesMomentumAndDissipates) {
  Cloud s;
  s.c.numerics.viscosity = ViscosityModel::None;
  MomentumEquation<2, K> symmetric, riemann;
  symmetric.configure(s.c, s.eos, s.kernel, VecD<2>::Zero());
  s.c.numerics.pressure_term = PressureTerm::Riemann;
  riemann.configure(s.c, s.eos, s.kernel, VecD<2>::Zero());
  ASSERT_TRUE(riemann.isOn<RiemannPressure>());
  ASSERT_FALSE(riemann.isOn<SymmetricPressure>());
  const PairLoop<2> loop(s.ps, s.search);
  symmetric.evaluate(s.ps, loop, s.kernel, MomentumInputs<2>{s.ps, nullptr});
  const std::vector<VecD<2>> a_sym = s.ps.a;
  riemann.evaluate(s.ps, loop, s.kernel, MomentumInputs<2>{s.ps, nullptr});
  const double c0 = s.eos.soundSpeed();
  double worst = 0.0, scale = 0.0, work = 0.0, jumps = 0.0;
  VecD<2> momentum = VecD<2>::Zero();
  for (std::size_t i = 0; i < s.ps.size(); ++i) {
    VecD<2> a = VecD<2>::Zero();
    const double ri = s.ps.rho[i];
    for (std::size_t j = 0; j < s.ps.size(); ++j) {
      const VecD<2> d = s.ps.x[i] - s.ps.x[j];
      const double r = d.norm();
      if (j == i || r >= s.kernel.support()) continue;
      const double rj = s.ps.rho[j];
      const double u = (s.ps.v[i] - s.ps.v[j]).dot(-d / r);
      const double beta = std::min(3.0 * std::max(u, 0.0) / c0, 1.0);
      if (beta > 0) jumps += 1;
      const double pstar =
          (rj * s.ps.p[i] + ri * s.ps.p[j]) / (ri + rj) + ri * rj / (ri + rj) * c0 * u * beta;
      a -= s.ps.m[j] * 2.0 * pstar / (ri * rj) * s.kernel.gradFactor(r) * d;
    }
    worst = std::max(worst, (a - s.ps.a[i]).norm());
    scale = std::max(scale, a.norm());
    momentum += s.ps.m[i] * s.ps.a[i];
    work += s.ps.m[i] * s.ps.v[i].dot(s.ps.a[i] - a_sym[i]);
  }
  EXPECT_GT(scale, 1.0);
  EXPECT_GT(jumps, 100.0);  // the cloud has approaching pairs
  EXPECT_LT(worst, 1e-12 * scale);
  EXPECT_LT(momentum.norm(), 1e-12 * scale * s.ps.m[0] * s.ps.size());
  EXPECT_LT(work, 0.0);
}

TEST(MomentumTerms, ATermAddedToTheListJoinsThePassAndAddsExactlyItsSum) {
  Cloud s;
  MomentumEquation<2, K> base;
  MomentumEquationOf<2, K, SymmetricPressure, RiemannPressure, ArtificialViscosity, ArtificialStress,
                     WallRepulsion, NoSlipWallTraction, NewtonianStressViscosity, MorrisViscosity,
                     LinearPairSpring>
      extended;
  s.c.numerics.viscosity = ViscosityModel::Morris;
  base.configure(s.c, s.eos, s.kernel, VecD<2>::Zero());
  extended.configure(s.c, s.eos, s.kernel, VecD<2>::Zero());
  const PairLoop<2> loop(s.ps, s.search);
  base.evaluate(s.ps, loop, s.kernel, MomentumInputs<2>{s.ps, nullptr});
  const std::vector<VecD<2>> a0 = s.ps.a;
  extended.evaluate(s.ps, loop, s.kernel, MomentumInputs<2>{s.ps, nullptr});
  double worst = 0.0, scale = 0.0, total = 0.0;
  for (std::size_t i = 0; i < s.ps.size(); ++i) {
    VecD<2> spring = VecD<2>::Zero();
    for (std::size_t j = 0; j < s.ps.size(); ++j) {
      const VecD<2> d = s.ps.x[i] - s.ps.x[j];
      if (j != i && d.norm() < s.kernel.support())
        spring += LinearPairSpring<2, K>::coefficient * s.kernel.W(d.norm()) * d;
    }
    worst = std::max(worst, (s.ps.a[i] - a0[i] - spring).norm());
    scale = std::max(scale, spring.norm());
    total = std::max(total, a0[i].norm());
  }
  EXPECT_GT(scale, 1.0);
  EXPECT_LT(worst, 1e-12 * std::max(scale, total));  // the extra term re-associates the others' sums
}

// The term sets compiled without flags (CompiledTermSets) give the flagged pass's accelerations bit
// for bit: the same terms, summed in the same order.
TEST(MomentumTerms, TheCompiledTermSetsGiveTheFlaggedPassBitForBit) {
  struct Choice {
    const char* name;
    ViscosityModel viscosity;
    double alpha;
    WallCondition wall;
  };
  const Choice choices[] = {{"dam break", ViscosityModel::None, 0.1, WallCondition::FreeSlip},
                            {"coherent film", ViscosityModel::Morris, 0.0, WallCondition::NoSlip},
                            {"study numerics", ViscosityModel::NewtonianStress, 0.0, WallCondition::NoSlip}};
  for (const Choice& ch : choices) {
    Cloud s;
    s.c.numerics.viscosity = ch.viscosity;
    s.c.numerics.artificial_viscosity_alpha = ch.alpha;
    s.c.substrate.condition = ch.wall;
    MomentumEquation<2, K> momentum;
    momentum.configure(s.c, s.eos, s.kernel, VecD<2>(0.0, -9.81));
    EXPECT_TRUE(momentum.compiled()) << ch.name;
    const PairLoop<2> loop(s.ps, s.search);
    std::vector<MatD<2>> tau(s.ps.size());
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (auto& t : tau) t << u(rng), u(rng), u(rng), u(rng);
    const MomentumInputs<2> in{s.ps, &tau};
    momentum.evaluateFlagged(s.ps, loop, s.kernel, in);
    const std::vector<VecD<2>> flagged = s.ps.a;
    for (auto& a : s.ps.a) a.setZero();
    momentum.evaluate(s.ps, loop, s.kernel, in);
    double largest = 0.0;
    for (std::size_t i = 0; i < s.ps.size(); ++i) {
      EXPECT_EQ(s.ps.a[i], flagged[i]) << ch.name << ", particle " << i;
      largest = std::max(largest, flagged[i].norm());
    }
    EXPECT_GT(largest, 1.0) << ch.name << ": the cloud must have forces";
  }
  Cloud s;  // a combination no shipped case uses: the flagged pass
  s.c.numerics.artificial_stress = 0.2;
  MomentumEquation<2, K> other;
  other.configure(s.c, s.eos, s.kernel, VecD<2>::Zero());
  EXPECT_FALSE(other.compiled());
}

// Every shipped case runs a compiled term set (docs/performance.md, "A term that is off").
TEST(MomentumTerms, EveryShippedCaseRunsACompiledTermSet) {
  namespace fs = std::filesystem;
  int cases = 0;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(SPLAT_SOURCE_DIR) / "cases")) {
    const std::string dir = e.path().parent_path().filename().string();
    if (e.path().extension() != ".toml" || dir == "materials" || dir == "calibration") continue;  // not cases
    const Case c = readCase(e.path().string());
    MomentumEquation<2, K> momentum;
    momentum.configure(c, TaitEos(c.material.density, 100.0, 7.0, 0.0), K(c.smoothingLength()),
                       VecD<2>::Zero());
    EXPECT_TRUE(momentum.compiled()) << e.path().string();
    ++cases;
  }
  EXPECT_GE(cases, 10);
}

}  // namespace
}  // namespace splat
