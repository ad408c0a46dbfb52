// Google Benchmark of the settling-time claims: the Remark 1 (T1 < T2, printed formulas) sampling
// throughput on one thread (samples per second per core, the unit of the 1e7-sample default),
// and the cost of the ground truth T_exact (numeric/settling_truth) in double and at 50 digits.
#include <benchmark/benchmark.h>

#include <limits>

#include "numeric/claims/settling_lemma1.hpp"
#include "numeric/proof/settling_truth.hpp"

namespace {

using ppfxt::numeric::RunContext;
using ppfxt::numeric::settling::Params;

/// Remark 1 sampling on one thread: sample, printed (5) and (8), tally (and its rechecks).
void BM_Remark1SamplingOneThread(benchmark::State& state) {
  RunContext ctx;
  ctx.threads = 1;
  const auto n = static_cast<std::uint64_t>(state.range(0));
  for (auto _ : state) {
    auto acc = ppfxt::numeric::settling::check_t1_lt_t2(ctx.for_claim("remark1.t1_lt_t2"), n);
    benchmark::DoNotOptimize(acc.tally.samples());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * state.range(0));
}
BENCHMARK(BM_Remark1SamplingOneThread)->Arg(1 << 20)->Unit(benchmark::kMillisecond);

/// T_exact for a parameter set (V0 = infinity).
void run_truth(benchmark::State& state, const Params& s) {
  for (auto _ : state) benchmark::DoNotOptimize(ppfxt::numeric::settling_time_exact(s));
}
void BM_TExactTypical(benchmark::State& state) {
  run_truth(state, {0.6, 5.0 / 3.0, 1, 1, 0.5, 0.5});
}
void BM_TExactNearEquilibrium(benchmark::State& state) {
  run_truth(state, {0.5, 1.5, 1, 1, 0.5, 1e-9});  // tau -> 0: V_res next to the equilibrium
}
void BM_TExactSlowTail(benchmark::State& state) {
  run_truth(state, {0.5, 1 + 1e-6, 1, 1, 0.5, 0.5});  // q -> 1
}
void BM_TExactLargeQ(benchmark::State& state) { run_truth(state, {0.3, 500.0, 2, 0.1, 0.3, 0.4}); }
BENCHMARK(BM_TExactTypical)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TExactNearEquilibrium)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TExactSlowTail)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TExactLargeQ)->Unit(benchmark::kMicrosecond);

void BM_TExactTypicalMp50(benchmark::State& state) {
  const auto s = ppfxt::lemmas::convert<ppfxt::mp50>(Params{0.6, 5.0 / 3.0, 1, 1, 0.5, 0.5});
  const ppfxt::mp50 inf = std::numeric_limits<ppfxt::mp50>::infinity();
  for (auto _ : state) benchmark::DoNotOptimize(ppfxt::numeric::settling_time_exact(s, inf));
}
BENCHMARK(BM_TExactTypicalMp50)->Unit(benchmark::kMillisecond);

}  // namespace
