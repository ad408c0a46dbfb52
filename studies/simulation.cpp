#include "studies/simulation.hpp"

#include <fstream>
#include <stdexcept>
#include <utility>

#include "numeric/report/gnuplot.hpp"
#include "numeric/report/json_text.hpp"
#include "numeric/report/scenario_output.hpp"
#include "studies/drawn_axioms.hpp"

namespace ppfxt::studies {

numeric::Scenario simulation_scenario(const SimulationInput& in) {
  ModelScenario ms = load_scenario_with_models(in.scenario, in.cache);
  numeric::Scenario& sc = ms.scenario;
  for (const auto& r : sc.runs) (void)numeric::make_law(r);  // validate every law first
  numeric::check_law_start(sc);
  if (!in.montecarlo_run) return std::move(sc);
  if (!sc.montecarlo) {
    throw std::invalid_argument("--montecarlo-run: " + in.scenario +
                                " has no [montecarlo] section");
  }
  check_drawn_axioms(sc, ms.axioms, in.seed, *in.montecarlo_run);
  return numeric::montecarlo_scenario(sc, in.seed, *in.montecarlo_run);
}

SimulationOutput write_simulation_output(
    const numeric::Scenario& sc, const numeric::ScenarioResult& res,
    const std::filesystem::path& dir,
    const std::function<std::filesystem::path(const std::filesystem::path&)>& final_path) {
  for (const auto& r : res.runs) {
    numeric::write_run_csv(dir / (r.spec->name + ".csv"), r.result,
                           r.lyapunov ? &*r.lyapunov : nullptr);
  }
  SimulationOutput out;
  if (numeric::gnuplot_available()) {
    out.figures_drawn = true;
    out.figures = numeric::draw_scenario_figures(sc, res, dir);
    if (const auto f = numeric::draw_lyapunov_figure(sc, res, dir)) out.figures.push_back(*f);
    for (auto& f : out.figures) f = final_path(f);
  }
  std::ofstream json(dir / "summary.json");
  json << numeric::json_text(simulation_summary_json(sc, res, out)) << "\n";
  json.close();
  if (!json) throw std::runtime_error("cannot write summary.json (disk full?)");
  return out;
}

nlohmann::json simulation_summary_json(const numeric::Scenario& sc,
                                       const numeric::ScenarioResult& res,
                                       const SimulationOutput& output) {
  nlohmann::json summary = numeric::scenario_summary_json(sc, res);
  nlohmann::json files = nlohmann::json::array();
  for (const auto& f : output.figures) files.push_back(f.string());
  summary["figures"] = files;
  return summary;
}

}  // namespace ppfxt::studies
