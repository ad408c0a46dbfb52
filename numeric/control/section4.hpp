// The reproduction of Section IV from a scenario file: every [[run]] simulated (in parallel
// threads, each run deterministic and independent of the thread count), the per-run metrics as
// JSON (summary.json of `ppfxt simulate`), one CSV per run, and the scenario's [[figure]]s as PNG
// through numeric/report/gnuplot.hpp:
//   kind "u1"        u1(t) of each run (Fig. 2(a)/(b));
//   kind "e1_funnel" e1(t) of each run inside the funnel K_l(t), K_u(t) of the first run (Fig. 3);
//   kind "adaptive"  Omega_hat, zeta1, zeta2 of each run.
// Throws what the scenario's laws throw (std::invalid_argument) and std::runtime_error when a
// file cannot be written or gnuplot fails.
#pragma once

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "numeric/control/scenario.hpp"
#include "numeric/control/simulation.hpp"

namespace ppfxt::numeric {

struct ScenarioRun {
  const RunSpec* spec = nullptr;
  RunResult result;
  double seconds = 0;  ///< wall time of this run
};

struct ScenarioResult {
  std::vector<ScenarioRun> runs;  ///< in the file's order
  double seconds = 0;             ///< wall time of the whole scenario
};

/// Simulates every run; threads = 0 uses the hardware concurrency. If `time_reached` is given
/// (an array of sc.runs.size() atomics), run i stores its simulated time in time_reached[i] as it
/// goes (SimOptions::time_reached), for a progress display.
ScenarioResult run_scenario(const Scenario& sc, unsigned threads = 0,
                            std::atomic<double>* time_reached = nullptr);

/// The metrics of one run (keys documented in README.md, "ppfxt simulate").
nlohmann::json run_summary_json(const RunSpec& spec, const RunResult& result, double seconds);
/// {"scenario", "source", "runs": [...], "seconds"}.
nlohmann::json scenario_summary_json(const Scenario& sc, const ScenarioResult& res);

/// The samples of one run as CSV (header = sample_columns(), 17 significant digits).
void write_run_csv(const std::filesystem::path& path, const RunResult& result);

/// Draws every [[figure]] of the scenario into dir/<name>.png; returns the files written.
std::vector<std::filesystem::path> draw_scenario_figures(const Scenario& sc,
                                                         const ScenarioResult& res,
                                                         const std::filesystem::path& dir);

}  // namespace ppfxt::numeric
