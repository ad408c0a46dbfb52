// What `ppfxt simulate` writes of a Section IV reproduction (numeric/control/section4.hpp): the
// per-run metrics as JSON (summary.json of `ppfxt simulate`), one CSV per run, and the scenario's
// [[figure]]s as PNG through numeric/report/gnuplot.hpp:
//   kind "u1"        u1(t) of each run (Fig. 2(a)/(b));
//   kind "e1_funnel" e1(t) of each run inside the funnel K_l(t), K_u(t) of the first run (Fig. 3);
//   kind "adaptive"  Omega_hat, zeta1, zeta2 of each run.
// and, for every scenario with a run of the proposed law (with or without PF), lyapunov_40.png:
// V of (38), dV/dt and the right side of (40) over t for those runs (draw_lyapunov_figure).
// CSV columns (write_run_csv), one row per recorded step: t [s], x1, x2 [rad, rad/s], x1d [rad]
// (42), e1 [rad], K_l, K_u [rad] (21)-(28), z1 (31), u1 [N] (36), Omega_hat [rad/s^2] (37), zeta1,
// zeta2 (35), x1f, x2f (33)-(34), alpha1 (36), w1, w2 (32), eta1, eta2 (31); for the runs of the
// proposed law also V (38), dVdt (dV/dt along (1), (32)-(37)) and rhs40 (the right side of (40)
// with mu3 the smallest that makes (40) hold at every recorded step after t1; summary.json,
// "lyapunov_40", states mu1, mu2, mu3 and t1; rows before t1 are outside what (40) claims) --
// numeric/control/lyapunov_trace.hpp.
// Throws std::runtime_error when a file cannot be written or gnuplot fails.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "numeric/control/section4.hpp"

namespace ppfxt::numeric {

/// The metrics of one run (keys documented in README.md, "ppfxt simulate"). null is a value
/// that is not there: a statistic after Ts of a run that ended before Ts, or a number beyond
/// double (JSON has no infinity), whose key is then listed in "non_finite".
/// "stopped_non_finite": the run stopped where its law had no finite value (RunMetrics).
nlohmann::json run_summary_json(const RunSpec& spec, const RunResult& result, double seconds);
/// {"scenario", "source", "runs": [...], "seconds"}.
nlohmann::json scenario_summary_json(const Scenario& sc, const ScenarioResult& res);

/// The samples of one run as CSV (header = sample_columns(), 17 significant digits); with
/// `lyapunov`, the columns lyapunov_columns() follow (rhs40 empty when the run has no recorded
/// step after t1, so that no mu3 is defined).
void write_run_csv(const std::filesystem::path& path, const RunResult& result,
                   const LyapunovTrace* lyapunov = nullptr);

/// The CSV columns of the Lyapunov trace: "V", "dVdt", "rhs40".
const std::vector<std::string>& lyapunov_columns();

/// The "lyapunov_40" object of a run's summary: columns, equations, mu1, mu2, the exponents, mu3
/// (null when there is no recorded step after t1), which mu3 that is, t1 and where mu3 is attained.
nlohmann::json lyapunov_summary_json(const LyapunovTrace& tr);

/// Draws dir/lyapunov_40.png (V, dV/dt, rhs40 of every run with a trace); returns the file, or
/// nothing when no run has a trace.
std::optional<std::filesystem::path> draw_lyapunov_figure(const Scenario& sc,
                                                          const ScenarioResult& res,
                                                          const std::filesystem::path& dir);

/// Draws every [[figure]] of the scenario into dir/<name>.png; returns the files written.
std::vector<std::filesystem::path> draw_scenario_figures(const Scenario& sc,
                                                         const ScenarioResult& res,
                                                         const std::filesystem::path& dir);

}  // namespace ppfxt::numeric
