// Google Benchmark micro-benchmarks of the SPH core's hot parts on the validation dam breaks
// (cases/validation/dambreak-{2d,3d}.toml, ~3,600 and ~38,000 particles): kernel evaluation, the
// neighbour search, summation density, the momentum pair loop and a whole step. `splatsph bench`
// gives the headline particle-steps/s; these split a step into its parts. Results and the command
// are in docs/performance.md. Threads follow OMP_NUM_THREADS; rates are per wall second (UseRealTime:
// the CPU time Google Benchmark measures by default is the main thread's only).
//   build/bin/splat_core_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "case/CaseReader.h"
#include "kernel/CubicSpline.h"
#include "kernel/WendlandC2.h"
#include "kernel/WendlandC4.h"
#include "neighbour/NeighbourSearch.h"
#include "physics/PairLoop.h"
#include "physics/hydro/AdamiWalls.h"
#include "physics/hydro/MomentumEquation.h"
#include "physics/hydro/SummationDensity.h"
#include "scene/SceneBuilder.h"
#include "sim/Simulation.h"

namespace splat {
namespace {

std::string damBreakCase(int dim) {
  return std::string(SPLAT_SOURCE_DIR) + "/cases/validation/dambreak-" + (dim == 2 ? "2d" : "3d") + ".toml";
}

// Kernel gradient factor over r in [0, support): the innermost call of every pair loop.
template <class K>
void BM_KernelGradFactor(benchmark::State& state) {
  const K k(1.0);
  std::vector<double> r(4096);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, k.support());
  for (auto& x : r) x = u(rng);
  for (auto _ : state) {
    double s = 0.0;
    for (double x : r) s += k.gradFactor(x);
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(r.size()));
}
BENCHMARK_TEMPLATE(BM_KernelGradFactor, CubicSpline<2>);
BENCHMARK_TEMPLATE(BM_KernelGradFactor, WendlandC2<2>);
BENCHMARK_TEMPLATE(BM_KernelGradFactor, WendlandC4<2>);
BENCHMARK_TEMPLATE(BM_KernelGradFactor, WendlandC2<3>);

// The dam break's particles and a search that has seen them once.
template <int D>
struct DamBreakParts {
  Case c;
  WendlandC2<D> kernel;
  ParticleSet<D> ps;
  NeighbourSearch<D> search;
  DamBreakParts() : c(readCase(damBreakCase(D))), kernel(c.smoothingLength()), search(kernel.support()) {
    const WendlandC2<D> k = kernel;
    ps = buildScene<D>(
             c, [k](double r) { return k.W(r); }, kernel.support())
             .particles;
    search.update(ps);
    ps.permute(
        search.reorderPermutation(ps));  // cell order, as the solver keeps it (numerics.reorder_interval)
    search.update(ps);
  }
  void counters(benchmark::State& state) const {
    state.SetItemsProcessed(state.iterations() * static_cast<long>(ps.size()));
    state.counters["particles"] = static_cast<double>(ps.size());
    state.counters["pairs/s"] =
        benchmark::Counter(static_cast<double>(state.iterations()) * search.pairCount(0, ps.fluidCount()),
                           benchmark::Counter::kIsRate);
  }
};

// Cell-list counting sort + neighbour lists (rebuilt every step in a run), with cells of
// 1/range(0) of a support (numerics.cells_per_support: the lists are the same, only the cost differs).
template <int D>
void BM_NeighbourSearch(benchmark::State& state) {
  DamBreakParts<D> d;
  d.search.grid().setCellsPerSupport(static_cast<int>(state.range(0)));
  d.search.update(d.ps);
  for (auto _ : state) d.search.update(d.ps);
  d.counters(state);
}
BENCHMARK_TEMPLATE(BM_NeighbourSearch, 2)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK_TEMPLATE(BM_NeighbourSearch, 3)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Eq. 1 over the lists.
template <int D>
void BM_SummationDensity(benchmark::State& state) {
  DamBreakParts<D> d;
  SummationDensity<D, WendlandC2<D>> density;
  const PairLoop<D> loop(d.ps, d.search);
  for (auto _ : state) density.afterSearch(d.ps, loop, d.kernel, 0.0);
  d.counters(state);
}
BENCHMARK_TEMPLATE(BM_SummationDensity, 2)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK_TEMPLATE(BM_SummationDensity, 3)->Unit(benchmark::kMillisecond)->UseRealTime();

// The dam break's momentum equation as its case configures it, with the Adami walls and gravity.
template <int D>
struct DamBreakMomentum : DamBreakParts<D> {
  TaitEos eos;
  VecD<D> gravity = VecD<D>::Zero();
  AdamiWalls<D, WendlandC2<D>> walls;
  MomentumEquation<D, WendlandC2<D>> momentum;
  DamBreakMomentum()
      : eos(this->c.material.density, this->c.numerics.sound_speed, 7.0, 0.0),
        gravity(downwards()),
        walls(this->c, gravity) {
    momentum.configure(this->c, eos, this->kernel, gravity);
  }
  static VecD<D> downwards() {
    VecD<D> g = VecD<D>::Zero();
    g[D - 1] = -9.81;
    return g;
  }
};

// Eq. 2 pair loop (pressure, artificial viscosity as the case sets) with the Adami walls before it.
template <int D>
void BM_Momentum(benchmark::State& state) {
  DamBreakMomentum<D> d;
  const PairLoop<D> loop(d.ps, d.search);
  std::vector<MatD<D>> tau(d.ps.fluidCount(), MatD<D>::Zero());
  for (auto _ : state) {
    d.walls.extrapolate(d.ps, loop, d.kernel, d.eos);
    d.momentum.evaluate(d.ps, loop, d.kernel, MomentumInputs<D>{d.ps, &tau});
  }
  d.counters(state);
}
BENCHMARK_TEMPLATE(BM_Momentum, 2)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK_TEMPLATE(BM_Momentum, 3)->Unit(benchmark::kMillisecond)->UseRealTime();

// A switched-off momentum term costs nothing: the dam break turns on the pressure, the artificial
// viscosity and the always-on wall repulsion, a set compiled on its own (CompiledTermSets); range(0)
// = 0 runs the flagged pass instead, which reads the five other terms' flags per pair. Both give the
// same accelerations bit for bit (MomentumTermTest.cpp).
template <int D>
void BM_MomentumTerms(benchmark::State& state) {
  DamBreakMomentum<D> d;
  if (!d.momentum.compiled()) {
    state.SkipWithError("the dam break's momentum terms are not a compiled set");
    return;
  }
  const PairLoop<D> loop(d.ps, d.search);
  d.walls.extrapolate(d.ps, loop, d.kernel, d.eos);
  const MomentumInputs<D> in{d.ps, nullptr};
  for (auto _ : state) {
    if (state.range(0) == 0)
      d.momentum.evaluateFlagged(d.ps, loop, d.kernel, in);
    else
      d.momentum.evaluate(d.ps, loop, d.kernel, in);
  }
  d.counters(state);
}
BENCHMARK_TEMPLATE(BM_MomentumTerms, 2)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK_TEMPLATE(BM_MomentumTerms, 3)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// A whole kick-drift-kick step as `splatsph run` takes it (continuity + delta-SPH, walls, checks).
template <int D>
void BM_Step(benchmark::State& state) {
  Case c = readCase(damBreakCase(D));
  c.numerics.cells_per_support = static_cast<int>(state.range(0));
  auto sim = makeSimulation(c);
  for (int s = 0; s < 20; ++s) sim->step();  // past the first list-stride growth and re-sort
  const RunEstimate est = sim->estimate();
  for (auto _ : state) sim->step();
  const long n = est.fluid_particles + est.wall_particles;
  state.SetItemsProcessed(state.iterations() * n);  // items/s = particle-steps/s
  state.counters["particles"] = static_cast<double>(n);
}
BENCHMARK_TEMPLATE(BM_Step, 2)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK_TEMPLATE(BM_Step, 3)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace splat

BENCHMARK_MAIN();
