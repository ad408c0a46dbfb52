#include "numeric/control/section4.hpp"

#include <chrono>

#include "numeric/engine/workers.hpp"

namespace ppfxt::numeric {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

ScenarioResult run_scenario(const Scenario& sc, unsigned threads, std::atomic<double>* time_reached,
                            LaneIsa lanes) {
  const auto t0 = std::chrono::steady_clock::now();
  ScenarioResult out;
  out.runs.resize(sc.runs.size());
  // Laws are built (and validated) up front so bad parameters throw before any thread starts.
  std::vector<Law> laws;
  laws.reserve(sc.runs.size());
  for (const auto& r : sc.runs) laws.push_back(make_law(r));
  // Each run writes only its own slot: the result does not depend on the thread count.
  run_tasks(worker_count(threads, sc.runs.size()), sc.runs.size(), [&](std::uint64_t i) {
    const auto t1 = std::chrono::steady_clock::now();
    out.runs[i].spec = &sc.runs[i];
    SimOptions options = sc.sim;
    if (time_reached) options.time_reached = &time_reached[i];
    out.runs[i].result =
        simulate_in_lane(laws[i], sc.plant, sc.runs[i].funnel, sc.x1_0, sc.x2_0, options, lanes);
    if (sc.runs[i].kind != LawKind::cfb) {
      out.runs[i].lyapunov =
          lyapunov_trace(sc.runs[i].proposed, sc.plant, out.runs[i].result, kLyapunovTraceTau);
    }
    out.runs[i].seconds = seconds_since(t1);
  });
  out.seconds = seconds_since(t0);
  return out;
}

}  // namespace ppfxt::numeric
