// Benchmarks of a model file's law against the built-in one (law.model,
// studies/model_scenario.hpp):
//   BM_ModelStep/builtin      one controller step of Sim II's proposed run, exp x ubf29 from the
//                             generated kernel inlined into the step (as BM_ControllerStep)
//   BM_ModelStep/model        the same step with models/exp_ubf29.toml compiled at run time
//                             (cc -O2, symbolic/model_runtime.hpp) and called through a pointer
//   BM_ModelSimulation/builtin, /model   one Sim II proposed run, 2 s of RK4 at h = 1e-4 s
// Run: build/bin/ppfxt_bench --benchmark_filter='Model' --benchmark_enable_random_interleaving=true
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/simulation_throughput.hpp"
#include "numeric/control/controller.hpp"
#include "numeric/control/scenario.hpp"
#include "studies/model_scenario.hpp"

namespace {

using namespace ppfxt;
using namespace ppfxt::numeric;

std::string scenario_dir() {
  const char* dir = std::getenv("PPFXT_SCENARIO_DIR");
  return dir ? dir : PPFXT_BENCH_SCENARIO_DIR;
}

std::string replaced(std::string t, const std::string& from, const std::string& to) {
  const auto p = t.find(from);
  if (p == std::string::npos) throw std::logic_error("sim2.toml has no '" + from + "'");
  return t.replace(p, from.size(), to);
}

/// Sim II as shipped, and with its law replaced by models/exp_ubf29.toml.
struct Scenarios {
  Scenario builtin, model;
};

const Scenarios& scenarios() {
  static const Scenarios s = [] {
    const std::string path = scenario_dir() + "/sim2.toml";
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    Scenarios out;
    out.builtin = parse_scenario(ss.str(), path);
    std::string t = replaced(ss.str(), "ubf = \"ubf29\"", "model = \"../models/exp_ubf29.toml\"");
    out.model = parse_scenario(replaced(t, "pf = \"exp\"", "# pf: the model's"), path);
    studies::bind_model_laws(out.model);
    return out;
  }();
  return s;
}

/// The states of the built-in proposed run, 3 s (the inputs of both step benchmarks).
const std::vector<Sample>& samples() {
  static const std::vector<Sample> v = [] {
    const Scenario& sc = scenarios().builtin;
    SimOptions o = sc.sim;
    o.horizon = 3.0;
    o.output_every = 7;
    return simulate(make_law(sc.runs.at(0)), sc.plant, sc.runs.at(0).funnel, sc.x1_0, sc.x2_0, o)
        .samples;
  }();
  return v;
}

void run_step(benchmark::State& state, const Scenario& sc) {
  const ProposedController c(sc.runs.at(0).proposed);
  const std::vector<Sample>& in = samples();
  std::size_t i = 0;
  ProposedEval ev;
  std::size_t failed = 0;
  for (auto _ : state) {
    const Sample& x = in[i];
    i = i + 1 == in.size() ? 0 : i + 1;
    failed +=
        c.evaluate(x.t, x.x1, x.x2, ProposedState{x.x1f, x.x2f, x.zeta1, x.zeta2, x.omega_hat},
                   ev) != StepStatus::ok;
    benchmark::DoNotOptimize(ev.u1);
  }
  if (failed != 0) state.SkipWithError("a step left the funnel: the inputs are not the run's");
}

void BM_ModelStep_builtin(benchmark::State& state) { run_step(state, scenarios().builtin); }
BENCHMARK(BM_ModelStep_builtin)->Name("BM_ModelStep/builtin");
void BM_ModelStep_model(benchmark::State& state) { run_step(state, scenarios().model); }
BENCHMARK(BM_ModelStep_model)->Name("BM_ModelStep/model");

void BM_ModelSimulation_builtin(benchmark::State& state) {
  bench::simulate_first_run(state, scenarios().builtin);
}
BENCHMARK(BM_ModelSimulation_builtin)
    ->Name("BM_ModelSimulation/builtin")
    ->Unit(benchmark::kMillisecond);
void BM_ModelSimulation_model(benchmark::State& state) {
  bench::simulate_first_run(state, scenarios().model);
}
BENCHMARK(BM_ModelSimulation_model)
    ->Name("BM_ModelSimulation/model")
    ->Unit(benchmark::kMillisecond);

}  // namespace
