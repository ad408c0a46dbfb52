// Google Benchmark of Monte Carlo campaign throughput (numeric/control/montecarlo.hpp), Sim II
// with its [montecarlo] section, the three laws of its runs list, on one thread (runs per second
// per core; a run = every law once):
//   - BM_MonteCarloCampaignOneThread/lanes:0: run_montecarlo with the campaign's step in one lane
//     (--lanes off: no SIMD, no stored samples, e1 streamed into the envelopes), one run at a time;
//   - BM_MonteCarloCampaignOneThread/lanes:1: the same campaign with the runs of one law stepped
//     together in SIMD lanes (numeric/control/lane_simulation.hpp, the widest instruction set the
//     processor has), the campaign's default; the records are the same bits as lanes:0's;
//   - BM_MonteCarloOneRunAtATimeFullSimulation: the same runs one at a time through the scalar
//     simulate() (libm) with every stored sample and the envelope built from them afterwards.
// The horizon is cut to 2 s (a tenth of the scenario's 20 s: past Ts = 1.2 s and the no-PF law's
// funnel exit) so that one iteration stays near a second; the cost per run is linear in the
// horizon (fixed step h = 1e-4 s).
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <string>

#include "numeric/control/montecarlo.hpp"
#include "numeric/control/scenario.hpp"

namespace {

using namespace ppfxt::numeric;

/// Runs per benchmark iteration: one full group of 8 lanes (AVX-512) per law.
constexpr std::uint64_t kRuns = 8;
/// The cut horizon [s] (see the file comment).
constexpr const char* kHorizon = "horizon = 2.0";

Scenario sim2_short() {
  std::ifstream in(std::string(PPFXT_BENCH_SCENARIO_DIR) + "/sim2.toml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string t = ss.str();
  const std::string from = "horizon = 20.0";
  t.replace(t.find(from), from.size(), kHorizon);
  return parse_scenario(t, "sim2_short.toml");
}

void BM_MonteCarloCampaignOneThread(benchmark::State& state) {
  const Scenario sc = sim2_short();
  MonteCarloOptions o;
  o.runs = kRuns;
  o.threads = 1;
  o.lanes = state.range(0) ? LaneIsa::automatic : LaneIsa::off;
  state.SetLabel(std::string(lane_isa_name(resolve_lane_isa(o.lanes))));
  for (auto _ : state) {
    const MonteCarloResult r = run_montecarlo(sc, o);
    benchmark::DoNotOptimize(r.records.data());
  }
  state.counters["runs_per_s"] = benchmark::Counter(static_cast<double>(state.iterations() * kRuns),
                                                    benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MonteCarloCampaignOneThread)
    ->ArgName("lanes")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_MonteCarloOneRunAtATimeFullSimulation(benchmark::State& state) {
  const Scenario sc = sim2_short();
  const auto laws = campaign_laws(sc);
  const double dt_out = sc.sim.step * sc.sim.output_every;
  for (auto _ : state) {
    std::vector<Envelope> env(laws.size(), Envelope{dt_out, {}, {}});
    for (std::uint64_t i = 0; i < kRuns; ++i) {
      for (std::size_t l = 0; l < laws.size(); ++l) {
        const MonteCarloDraw d = draw_run(sc, MonteCarloOptions{}.seed, i);
        const RunSpec spec = run_spec_for(sc, *laws[l], d);
        SimOptions so = sc.sim;
        so.noise = d.noise;
        const RunResult r = simulate(make_law(spec), d.plant, spec.funnel, d.x1_0, d.x2_0, so);
        env[l].add(r);
        benchmark::DoNotOptimize(r.metrics.integral_u1_sq);
      }
    }
    benchmark::DoNotOptimize(env.data());
  }
  state.counters["runs_per_s"] = benchmark::Counter(static_cast<double>(state.iterations() * kRuns),
                                                    benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MonteCarloOneRunAtATimeFullSimulation)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
