// Downstream example (C++20): the controller (32)-(37) and the closed-loop simulation of the
// installed package (find_package(ppfxt), target ppfxt::control).
//   controller_example SCENARIO.toml [HORIZON]
// Loads a scenario (the installed PREFIX/share/ppfxt/scenarios/sim1.toml, say), takes its first
// run of the proposed law, evaluates one controller step at t = 0 from the initial state, then
// simulates the closed loop for HORIZON seconds (default kDefaultHorizon) and prints the step
// and the run's metrics. Exit 0 when the step is inside the funnel and the run reached its
// horizon without leaving it; 1 otherwise; 2 on a bad argument or scenario.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <variant>

#include "numeric/control/controller.hpp"
#include "numeric/control/scenario.hpp"
#include "numeric/control/simulation.hpp"

namespace {
// Two settling times of Sim I (Ts = 1.2 s) and a little more: long enough to pass Ts, short
// enough to run in a second.
constexpr double kDefaultHorizon = 3.0;
}  // namespace

int main(int argc, char** argv) {
  using namespace ppfxt::numeric;
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: controller_example SCENARIO.toml [HORIZON]\n");
    return 2;
  }
  try {
    Scenario sc = load_scenario(argv[1]);
    const RunSpec* run = nullptr;
    for (const auto& r : sc.runs) {
      if (r.kind == LawKind::proposed) {
        run = &r;
        break;
      }
    }
    if (!run) {
      std::fprintf(stderr, "controller_example: %s has no run of the proposed law\n", argv[1]);
      return 2;
    }
    const Law law = make_law(*run);
    const auto& controller = std::get<ProposedController>(law);

    // One step of the law at t = 0.
    const ProposedState s0 = controller.initial_state(sc.x1_0, sc.x2_0);
    ProposedEval step;
    const StepStatus status = controller.evaluate(0.0, sc.x1_0, sc.x2_0, s0, step);
    std::printf("run %s (%s)\n", run->name.c_str(), run->label.c_str());
    std::printf(
        "step t = 0: status %d, e1 = %.17g, z1 = %.17g, eta1 = %.17g, eta2 = %.17g, "
        "u1 = %.17g N\n",
        static_cast<int>(status), step.e1, step.z1, step.eta1, step.eta2, step.u1);

    // The closed loop over the horizon.
    sc.sim.horizon = argc == 3 ? std::stod(argv[2]) : kDefaultHorizon;
    const RunResult r = simulate(law, sc.plant, run->funnel, sc.x1_0, sc.x2_0, sc.sim);
    const RunMetrics& m = r.metrics;
    std::printf("simulated %.17g s: completed %s, funnel exit %s, steps %llu\n", m.t_end,
                m.completed ? "yes" : "no", m.funnel_exit ? m.funnel_exit->cause.c_str() : "none",
                static_cast<unsigned long long>(m.steps));
    std::printf("max |e1| after Ts = %.17g rad, peak |u1| = %.17g N\n", m.max_abs_e1_after_Ts,
                m.peak_abs_u1);
    return status == StepStatus::ok && m.completed && !m.funnel_exit ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "controller_example: %s\n", e.what());
    return 2;
  }
}
