// The benchmark body the closed-loop benchmarks share: one run of a scenario's first [[run]],
// simulated to a 2 s horizon per iteration, with its RK steps per second as a counter
// (controller_bench.cpp: Sim II's run; model_kernel_bench.cpp: the same with a model's law).
#pragma once

#include <benchmark/benchmark.h>

#include <cstdint>

#include "numeric/control/scenario.hpp"
#include "numeric/control/simulation.hpp"

namespace ppfxt::bench {

/// The horizon of one benchmarked run [s]: long enough to cover Ts and the settled funnel.
inline constexpr double kThroughputHorizon = 2.0;

inline void simulate_first_run(benchmark::State& state, const numeric::Scenario& sc) {
  numeric::SimOptions o = sc.sim;
  o.horizon = kThroughputHorizon;
  std::uint64_t steps = 0;
  for (auto _ : state) {
    const numeric::RunResult r = numeric::simulate(numeric::make_law(sc.runs.at(0)), sc.plant,
                                                   sc.runs.at(0).funnel, sc.x1_0, sc.x2_0, o);
    steps += r.metrics.steps;
    benchmark::DoNotOptimize(r.metrics.integral_u1_sq);
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

}  // namespace ppfxt::bench
