// ppfxt simulate SCENARIO.toml --out DIR [--json] [--threads N] (DESIGN.md section 4): runs every
// [[run]] of the scenario (numeric/closed_loop.hpp) and writes DIR/<run>.csv, DIR/summary.json and
// the scenario's figures DIR/<figure>.png. A bad scenario (unknown key, out-of-range value: the
// message names file, line and key) is exit code 2 and writes nothing. --json prints the summary
// on stdout instead of the table.
#include <filesystem>
#include <fstream>
#include <memory>

#include <fmt/core.h>

#include "app/cli.hpp"
#include "numeric/closed_loop.hpp"
#include "numeric/gnuplot.hpp"
#include "numeric/scenario.hpp"

namespace ppfxt::app {

namespace {

struct SimulateOptions {
  std::string scenario;
  std::string out;
  unsigned threads = 0;
  bool json = false;
};

std::string opt_number(const nlohmann::json& j, const char* fmtstr) {
  return j.is_null() ? std::string("-") : fmt::format(fmt::runtime(fmtstr), j.get<double>());
}

int run_simulate(const SimulateOptions& o) {
  numeric::Scenario sc;
  try {
    sc = numeric::load_scenario(o.scenario);
    for (const auto& r : sc.runs) (void)numeric::make_law(r);  // validate every law first
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const numeric::ScenarioResult res = numeric::run_scenario(sc, o.threads);
  const std::filesystem::path dir(o.out);
  std::filesystem::create_directories(dir);
  for (const auto& r : res.runs) numeric::write_run_csv(dir / (r.spec->name + ".csv"), r.result);
  std::vector<std::filesystem::path> figures;
  if (numeric::gnuplot_available()) {
    figures = numeric::draw_scenario_figures(sc, res, dir);
  } else {
    fmt::print(stderr, "ppfxt simulate: gnuplot not available, figures skipped\n");
  }
  nlohmann::json summary = numeric::scenario_summary_json(sc, res);
  nlohmann::json files = nlohmann::json::array();
  for (const auto& f : figures) files.push_back(f.string());
  summary["figures"] = files;
  {
    std::ofstream out(dir / "summary.json");
    out << dump_json(summary) << "\n";
    if (!out) throw std::runtime_error("cannot write " + (dir / "summary.json").string());
  }
  if (o.json) {
    print_json(summary);
    return kDone;
  }
  fmt::print("{}: {}\n", sc.name, sc.description);
  fmt::print("{:<14} {:>6} {:>9} {:>12} {:>11} {:>13} {:>10} {:>10} {:>7}\n", "run", "left",
             "t_left", "max|e1|>=Ts", "overshoot", "int u1^2", "peak|u1|", "t_enter", "wall");
  for (const auto& r : summary["runs"]) {
    const auto& ex = r["funnel_exit"];
    fmt::print("{:<14} {:>6} {:>9} {:>12.4e} {:>11.4e} {:>13.6g} {:>10.5g} {:>10} {:>6.2f}s\n",
               r["name"].get<std::string>(), r["funnel_left"].get<bool>() ? "yes" : "no",
               ex.is_null() ? std::string("-") : fmt::format("{:.4f}", ex["t"].get<double>()),
               r["max_abs_e1_after_Ts"].get<double>(), r["overshoot"].get<double>(),
               r["integral_u1_sq"].get<double>(), r["peak_abs_u1"].get<double>(),
               opt_number(r["t_enter_residual"], "{:.4f}"), r["seconds"].get<double>());
  }
  fmt::print("summary: {}\n", (dir / "summary.json").string());
  for (const auto& f : figures) fmt::print("figure: {}\n", f.string());
  fmt::print("wall time: {:.2f} s\n", res.seconds);
  return kDone;
}

}  // namespace

Command add_simulate_command(CLI::App& root) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* app = root.add_subcommand(
      "simulate", "Run a Section IV scenario: per-run CSV, summary.json and figures");
  app->add_option("scenario", options->scenario, "scenario file (scenarios/*.toml)")->required();
  app->add_option("--out", options->out, "output directory")->required();
  app->add_option("--threads", options->threads, "worker threads (0 = all cores)")
      ->capture_default_str();
  app->add_flag("--json", options->json, "print the summary JSON on stdout");
  return {app, [options] { return run_simulate(*options); }};
}

}  // namespace ppfxt::app
