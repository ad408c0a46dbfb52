// Benchmarks of the closed loop:
//   BM_ControllerStep/generated   one evaluation of (32)-(37) as the closed loop does per RHS call
//                                 (PFs, UBF, eta1, eta2 from the generated kernel; alpha1,
//                                 differentiator, compensators, adaptive law, u1)
//   BM_ControllerStep/by_hand     the same step typed by hand (bench/controller_by_hand.hpp)
//   BM_SimulationThroughput       RK4 steps per second of the proposed Sim II run
//   BM_Section4Reproduction       wall time of Sim I + Sim II (both scenario files, all runs)
// Run: build/bin/ppfxt_bench --benchmark_filter='Controller|Simulation|Section4'
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/controller_by_hand.hpp"
#include "bench/simulation_throughput.hpp"
#include "numeric/control/controller.hpp"
#include "numeric/control/scenario.hpp"
#include "numeric/control/section4.hpp"

namespace {

using namespace ppfxt;
using namespace ppfxt::numeric;

std::string scenario_path(const char* name) {
  const char* dir = std::getenv("PPFXT_SCENARIO_DIR");
  return std::string(dir ? dir : PPFXT_BENCH_SCENARIO_DIR) + "/" + name;
}

/// Inputs of the step along a real trajectory (the Sim II proposed run), so that branches and
/// magnitudes are those the closed loop sees.
struct StepInputs {
  ProposedLawParams law;
  std::vector<Sample> samples;
};

const StepInputs& inputs() {
  static const StepInputs in = [] {
    StepInputs s;
    const Scenario sc = load_scenario(scenario_path("sim2.toml"));
    s.law = sc.runs.at(0).proposed;
    SimOptions o = sc.sim;
    o.horizon = 3.0;
    o.output_every = 7;
    s.samples =
        simulate(make_law(sc.runs.at(0)), sc.plant, sc.runs.at(0).funnel, sc.x1_0, sc.x2_0, o)
            .samples;
    // The hand-written step must compute what the generated one computes. Tolerance: phi1 of
    // (34) has sqrt|sigma|, so a 1-ulp difference in alpha1 near sigma = 0 moves u1 by about
    // (J/L_a) k1f sqrt(1e-16) ~ 3e-7; 1e-5 (1 + |u1|) leaves room for that and nothing else.
    const ProposedController c(s.law);
    for (const auto& x : s.samples) {
      ProposedEval a, b;
      const ProposedState st{x.x1f, x.x2f, x.zeta1, x.zeta2, x.omega_hat};
      c.evaluate(x.t, x.x1, x.x2, st, a);
      bench_baseline::hand_step(s.law, x.t, x.x1, x.x2, st, b);
      if (!(std::fabs(a.u1 - b.u1) <= 1e-5 * (1 + std::fabs(a.u1)))) {
        std::fprintf(stderr, "hand-written step differs at t = %g: %.17g vs %.17g\n", x.t, a.u1,
                     b.u1);
        std::abort();
      }
    }
    return s;
  }();
  return in;
}

// Both steps are called through an opaque function pointer, as the closed loop calls its law
// through the simulation adapter: neither is inlined into the benchmark loop.
using StepPtr = StepStatus (*)(const ProposedController&, const ProposedLawParams&, double, double,
                               double, const ProposedState&, ProposedEval&) noexcept;

StepStatus generated_step(const ProposedController& c, const ProposedLawParams&, double t,
                          double x1, double x2, const ProposedState& s, ProposedEval& ev) noexcept {
  return c.evaluate(t, x1, x2, s, ev);
}
StepStatus hand_written_step(const ProposedController&, const ProposedLawParams& p, double t,
                             double x1, double x2, const ProposedState& s,
                             ProposedEval& ev) noexcept {
  return static_cast<StepStatus>(bench_baseline::hand_step(p, t, x1, x2, s, ev));
}

void run_step(benchmark::State& state, StepPtr step) {
  const StepInputs& in = inputs();
  const ProposedController c(in.law);
  benchmark::DoNotOptimize(step);
  std::size_t i = 0;
  ProposedEval ev;
  for (auto _ : state) {
    const Sample& x = in.samples[i];
    i = i + 1 == in.samples.size() ? 0 : i + 1;
    benchmark::DoNotOptimize(step(c, in.law, x.t, x.x1, x.x2,
                                  ProposedState{x.x1f, x.x2f, x.zeta1, x.zeta2, x.omega_hat}, ev));
    benchmark::DoNotOptimize(ev.u1);
  }
}

void BM_ControllerStep_generated(benchmark::State& state) { run_step(state, &generated_step); }
BENCHMARK(BM_ControllerStep_generated)->Name("BM_ControllerStep/generated");

void BM_ControllerStep_by_hand(benchmark::State& state) { run_step(state, &hand_written_step); }
BENCHMARK(BM_ControllerStep_by_hand)->Name("BM_ControllerStep/by_hand");

void BM_SimulationThroughput(benchmark::State& state) {
  bench::simulate_first_run(state, load_scenario(scenario_path("sim2.toml")));
}
BENCHMARK(BM_SimulationThroughput)->Unit(benchmark::kMillisecond);

void BM_Section4Reproduction(benchmark::State& state) {
  const Scenario s1 = load_scenario(scenario_path("sim1.toml"));
  const Scenario s2 = load_scenario(scenario_path("sim2.toml"));
  for (auto _ : state) {
    const ScenarioResult a = run_scenario(s1), b = run_scenario(s2);
    benchmark::DoNotOptimize(a.runs.size() + b.runs.size());
  }
}
BENCHMARK(BM_Section4Reproduction)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
