// The work of `ppfxt simulate` (docs/design.md section 4) as library functions: the scenario to
// simulate finished in one step (read, its model laws bound, every law built and its start
// checked; with a Monte Carlo run index, that run of the campaign, its model axioms checked at the
// drawn e1(0)), its runs simulated, and its output written into a folder: DIR/<run>.csv,
// DIR/summary.json and the figures (numeric/report/scenario_output.hpp). The result is typed
// (numeric::ScenarioResult, with the figures written); summary.json is simulation_summary_json.
// Errors: std::invalid_argument (bad input: the scenario file, a law, a drawn run that cannot run,
// numeric::DrawnRunError); std::runtime_error when a file cannot be written or gnuplot fails.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "numeric/control/montecarlo.hpp"
#include "numeric/control/scenario.hpp"
#include "numeric/control/section4.hpp"
#include "studies/model_scenario.hpp"

namespace ppfxt::studies {

/// Which scenario is simulated.
struct SimulationInput {
  std::string scenario;  ///< the scenario file
  KernelCache cache;
  /// None: the scenario itself; else run I of its campaign, drawn with `seed`.
  std::optional<std::uint64_t> montecarlo_run;
  std::uint64_t seed = numeric::MonteCarloOptions{}.seed;
};

/// The scenario `in` names, finished (see above). std::invalid_argument also when
/// `montecarlo_run` is given and the scenario has no [montecarlo] section.
numeric::Scenario simulation_scenario(const SimulationInput& in);

/// What the output folder holds besides the CSVs.
struct SimulationOutput {
  std::vector<std::filesystem::path> figures;  ///< final paths, in the order drawn
  bool figures_drawn = false;                  ///< false: gnuplot was not found at configure time
};

/// Writes DIR/<run>.csv of every run, the figures (when gnuplot is available) and
/// DIR/summary.json into `dir` (a staging folder); `final_path` maps a file written into `dir` to
/// where it will be once the folder is in place (summary.json names the figures there).
SimulationOutput write_simulation_output(
    const numeric::Scenario& sc, const numeric::ScenarioResult& res,
    const std::filesystem::path& dir,
    const std::function<std::filesystem::path(const std::filesystem::path&)>& final_path);

/// summary.json: numeric::scenario_summary_json with "figures" (the final paths).
nlohmann::json simulation_summary_json(const numeric::Scenario& sc,
                                       const numeric::ScenarioResult& res,
                                       const SimulationOutput& output);

}  // namespace ppfxt::studies
