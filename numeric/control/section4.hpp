// The reproduction of Section IV from a scenario file: every [[run]] simulated in parallel
// threads, each run deterministic and independent of the thread count; for the runs of the
// proposed law (with or without PF) also V of (38), dV/dt and the right side of (40) along the
// run (numeric/control/lyapunov_trace.hpp). What `ppfxt simulate` writes of it (summary.json, one
// CSV per run, the figures) is numeric/report/scenario_output.hpp.
// Throws what the scenario's laws throw (std::invalid_argument).
#pragma once

#include <atomic>
#include <optional>
#include <vector>

#include "numeric/control/lane_simulation.hpp"
#include "numeric/control/lyapunov_trace.hpp"
#include "numeric/control/scenario.hpp"
#include "numeric/control/simulation.hpp"

namespace ppfxt::numeric {

struct ScenarioRun {
  const RunSpec* spec = nullptr;
  RunResult result;
  double seconds = 0;  ///< wall time of this run
  /// V (38), dV/dt and (40) along the run; set for the runs of the proposed law (with and without
  /// PF), empty for the comparison law (V of (38) is not defined for it).
  std::optional<LyapunovTrace> lyapunov;
};

struct ScenarioResult {
  std::vector<ScenarioRun> runs;  ///< in the file's order
  double seconds = 0;             ///< wall time of the whole scenario
};

/// Simulates every run; threads = 0 uses the hardware concurrency. If `time_reached` is given
/// (an array of sc.runs.size() atomics), run i stores its simulated time in time_reached[i] as it
/// goes (SimOptions::time_reached), for a progress display. `lanes` other than off simulates each
/// run by the campaigns' lane step (simulate_in_lane, numeric/control/lane_simulation.hpp): a run
/// of a campaign replayed (`simulate --montecarlo-run I`) is then that campaign's run bit for bit.
ScenarioResult run_scenario(const Scenario& sc, unsigned threads = 0,
                            std::atomic<double>* time_reached = nullptr,
                            LaneIsa lanes = LaneIsa::off);

/// tau of Lemma 1 for the traces: it enters neither mu1, mu2 nor rhs40 of (40); 1/2 as the
/// theorem1 claims (numeric/claims/closed_loop.cpp).
inline constexpr double kLyapunovTraceTau = 0.5;

}  // namespace ppfxt::numeric
